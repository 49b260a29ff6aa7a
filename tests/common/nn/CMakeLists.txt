# tests for common/nn
