# common/nn: MLPs on Eigen (flat parameters), Adam, Polyak averaging, network
# files, and the SAC Gaussian policy used by learner, actors and gateway.
add_library(mact_nn
  mlp.cpp
  optimizer.cpp
  serialization.cpp
  gaussian_policy.cpp
)
add_library(mact::nn ALIAS mact_nn)
target_include_directories(mact_nn PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mact_nn PUBLIC Eigen3::Eigen mact::util PRIVATE mact_warnings)
# Eigen's GEMM takes its packing buffers from the stack up to this size and from
# the heap above it (default 128 KiB). A 256x256 float block is 256 KiB, so the
# default would malloc twice per product of the SAC update; 512 KiB keeps the
# hot path allocation-free (at most ~1 MiB of stack per product). PUBLIC so
# that every translation unit instantiating Eigen products agrees.
target_compile_definitions(mact_nn PUBLIC EIGEN_STACK_ALLOCATION_LIMIT=524288)
# GCC 12 with -march=native on AVX-512 hosts reports false -Wmaybe-uninitialized
# inside Eigen's packet code (GEMM kernels, exp/tanh: the *_undefined_ps()
# intrinsics), in every translation unit that instantiates them. PUBLIC, so
# every user of mact::nn (i.e. of Eigen maths) builds with -Werror.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(mact_nn PUBLIC -Wno-maybe-uninitialized)
endif()
