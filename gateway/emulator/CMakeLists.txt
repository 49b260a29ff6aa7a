# mact_lab_emulator: simulated E-puck2 robots behind the real robots' interfaces (filled in next)
