# mact_add_test(NAME name SOURCES a.cpp... LIBS lib... LABEL unit|integration|learning TIMEOUT seconds)
# Every ctest has a label and a timeout (house style).
function(mact_add_test)
  cmake_parse_arguments(T "" "NAME;LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT T_LABEL OR NOT T_TIMEOUT)
    message(FATAL_ERROR "mact_add_test(${T_NAME}): LABEL and TIMEOUT are required")
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main mact_warnings)
  add_test(NAME ${T_NAME} COMMAND ${T_NAME})
  set_tests_properties(${T_NAME} PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

# mact_add_benchmark(NAME name SOURCES ... LIBS ...): a Google Benchmark program,
# built by default, never run by the default test set (label bench).
function(mact_add_benchmark)
  cmake_parse_arguments(B "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${B_NAME} ${B_SOURCES})
  target_link_libraries(${B_NAME} PRIVATE ${B_LIBS} benchmark::benchmark mact_warnings)
endfunction()

add_subdirectory(common)
add_subdirectory(learner)
add_subdirectory(actor)
add_subdirectory(gateway)
add_subdirectory(bench)
add_subdirectory(interop)
add_subdirectory(deploy)
add_subdirectory(discriminator)
add_subdirectory(integration)
add_subdirectory(layering)
