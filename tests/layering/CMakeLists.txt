# tests/layering: actor/, learner/, discriminator/ and gateway/ use common/,
# never each other (includes and linked libraries), and the check can fail.
add_test(NAME layering_test COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.sh ${PROJECT_SOURCE_DIR})
add_test(NAME layering_check_refuses_test
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_layering_refuses.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layering_test layering_check_refuses_test PROPERTIES
  LABELS unit TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
