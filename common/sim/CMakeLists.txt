# owned by the sim part; see common/sim/
