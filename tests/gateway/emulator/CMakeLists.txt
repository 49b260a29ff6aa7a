# tests for gateway/emulator (filled in next)
