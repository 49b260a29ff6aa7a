# owned by the nn part; see common/nn/
