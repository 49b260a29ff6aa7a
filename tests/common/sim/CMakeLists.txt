# tests for common/sim
mact_add_test(NAME sim_scenario_config_test SOURCES scenario_config_test.cpp
  LIBS mact::sim LABEL unit TIMEOUT 60)
mact_add_test(NAME sim_observation_test SOURCES observation_test.cpp
  LIBS mact::sim LABEL unit TIMEOUT 60)
mact_add_test(NAME sim_reward_test SOURCES reward_test.cpp
  LIBS mact::sim LABEL unit TIMEOUT 60)
mact_add_test(NAME sim_metrics_test SOURCES metrics_test.cpp
  LIBS mact::sim LABEL unit TIMEOUT 60)
mact_add_test(NAME sim_arena_test SOURCES arena_test.cpp
  LIBS mact::sim LABEL unit TIMEOUT 120)
mact_add_test(NAME sim_layout_test SOURCES layout_test.cpp
  LIBS mact::sim LABEL unit TIMEOUT 60)
# APF on 20 held-out random-arena episodes through mact_evaluate (its own temp folder).
add_test(NAME sim_heldout_layouts_evaluate
  COMMAND sh -c "set -e; out=$(mktemp -d); trap 'rm -rf \"$out\"' EXIT; \"$1\" --policy apf --scenario deploy/configs/heldout_layouts.yaml --episodes 20 --parallel 2 --out \"$out\"; grep -q '^heldout_layouts,apf,10,20,' \"$out/results.csv\""
    sh $<TARGET_FILE:mact_evaluate>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(sim_heldout_layouts_evaluate PROPERTIES LABELS integration TIMEOUT 60)
mact_add_test(NAME sim_safety_filter_test SOURCES safety_filter_test.cpp
  LIBS mact::sim LABEL unit TIMEOUT 60)
