# owned by the dds part; see common/dds/
