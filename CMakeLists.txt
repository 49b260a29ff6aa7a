cmake_minimum_required(VERSION 3.22)
project(mact VERSION 0.1.0 LANGUAGES CXX)

# ---- options -----------------------------------------------------------------
option(MACT_NATIVE "Optimise Release builds for the building machine (-march=native)" ON)
option(MACT_WERROR "Treat warnings as errors (CI)" OFF)
option(MACT_ASAN "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(MACT_TSAN "Build with ThreadSanitizer" OFF)
option(MACT_BUILD_TESTS "Build tests and benchmarks" ON)

if(MACT_ASAN AND MACT_TSAN)
  message(FATAL_ERROR "MACT_ASAN and MACT_TSAN cannot be combined")
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
if(MACT_NATIVE)
  # Eigen's GEMM is 4-8x faster with the host's FMA/AVX units than with baseline x86-64.
  string(APPEND CMAKE_CXX_FLAGS_RELEASE " -march=native")
endif()

if(MACT_ASAN)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MACT_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# ---- dependencies (all from Debian packages, see deploy/setup.sh) -------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(box2d 2.4 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)

# Warnings for our own code (generated IDL code gets only the defaults).
add_library(mact_warnings INTERFACE)
target_compile_options(mact_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wold-style-cast)
if(MACT_WERROR)
  target_compile_options(mact_warnings INTERFACE -Werror)
endif()

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(learner)
add_subdirectory(discriminator)
add_subdirectory(actor)
add_subdirectory(gateway)
add_subdirectory(deploy/tools)

if(MACT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
  # Cyclone DDS (Debian's 0.10, installed by deploy/setup.sh) is a second DDS
  # vendor for the interop tests (tests/interop/) only: no MACT process links
  # it. REQUIRED so that the interop tests are never skipped silently; build
  # with -DMACT_BUILD_TESTS=OFF where it is not installed.
  find_package(CycloneDDS 0.10 REQUIRED)
  add_subdirectory(tests)
endif()
