# tests for common/dds
