# tests for common/sim
