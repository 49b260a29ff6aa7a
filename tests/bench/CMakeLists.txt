# tests for bench
mact_add_benchmark(NAME sim_bench SOURCES sim_bench.cpp LIBS mact::sim)
# learning core (common/nn, learner/sac)
mact_add_benchmark(NAME nn_bench SOURCES nn_bench.cpp LIBS mact::nn mact::sim)
mact_add_benchmark(NAME sac_bench SOURCES sac_bench.cpp LIBS mact::learner mact::replay)
# continuous-transition buffer + mixup
mact_add_benchmark(NAME buffer_bench SOURCES buffer_bench.cpp LIBS mact::learner mact::replay)
