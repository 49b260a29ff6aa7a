#include "common/baselines/observation_policy.h"

#include "common/check.h"

namespace mact::common {

void ObservationPolicy::act(const RowMatrix& obs, RowMatrix& actions) {
  MACT_CHECK(obs.cols() == spec_.dim())
      << name() << ": observation has " << obs.cols() << " columns, spec dim " << spec_.dim();
  actions.resize(obs.rows(), 2);
  for (Eigen::Index r = 0; r < obs.rows(); ++r) {
    const std::array<float, 2> a = act_one(ObservationView(spec_, obs.data() + r * obs.cols()));
    actions(r, 0) = a[0];
    actions(r, 1) = a[1];
  }
}

std::array<float, 2> GoToGoalPolicy::act_one(const ObservationView& observation) {
  // go_to_goal is frame-invariant: the robot at the origin facing +x, the goal
  // in the robot frame.
  const AgentKinematics self{};
  return go_to_goal(self, observation.goal(), params_);
}

}  // namespace mact::common
