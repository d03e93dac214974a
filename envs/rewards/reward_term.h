// A reward term is a small pure function of one env's RobotState returning a non-negative
// magnitude; its sign and scale come from the YAML weight, applied by RewardManager with dt.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "envs/env_config.h"
#include "envs/robot_state.h"

namespace hmloco {

class TerrainMap;

// What a term may resolve at construction (never on the step path).
struct RewardSetup {
  std::vector<std::string> joint_names;  // action order
  Eigen::VectorXd default_pos;           // (num_joints)
  Eigen::VectorXd torque_limit;          // (num_joints)
  // The env's terrain, for terms that look at the ground around the robot (it outlives the
  // terms); null where there is none (unit tests of other terms).
  const TerrainMap* terrain = nullptr;
};

class RewardTerm {
 public:
  virtual ~RewardTerm() = default;
  virtual double Compute(const RobotState& state) const = 0;
};

// A factory reads its parameters from config.params (every key it does not know is an error:
// throw ConfigError("rewards.<name>.<param>", ...)).
using RewardFactory = std::function<std::unique_ptr<RewardTerm>(const RewardTermConfig& config,
                                                                const RewardSetup& setup)>;

// The explicit name -> factory map of every term.
const std::map<std::string, RewardFactory>& RewardRegistry();

}  // namespace hmloco
