# mact::sim: the E-puck2 arena simulator (Box2D 2.4), observation builder,
# reward, per-episode metrics and scenario config. Box2D is a PRIVATE
# dependency: no public header includes it.
add_library(mact_sim
  scenario_config.cpp
  layout.cpp
  observation.cpp
  reward.cpp
  metrics.cpp
  arena.cpp
  arena_batch.cpp
  go_to_goal.cpp
  safety_filter.cpp
)
add_library(mact::sim ALIAS mact_sim)
target_include_directories(mact_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mact_sim PUBLIC mact::util PRIVATE box2d::box2d mact_warnings)
