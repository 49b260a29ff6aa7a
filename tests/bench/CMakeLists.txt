# tests for bench
mact_add_benchmark(NAME sim_bench SOURCES sim_bench.cpp LIBS mact::sim)
