#include "envs/mdp/command_sampler.h"

#include <algorithm>
#include <cmath>

namespace hmloco {
namespace {

void CheckRange(const char* name, double lo, double hi) {
  if (!(lo <= hi)) {
    throw ConfigError(std::string("commands.") + name + "_min",
                      "min " + std::to_string(lo) + " exceeds max " + std::to_string(hi));
  }
}

}  // namespace

CommandSampler::CommandSampler(const CommandConfig& config) : config_(config) {
  CheckRange("vx", config.vx_min, config.vx_max);
  CheckRange("vy", config.vy_min, config.vy_max);
  CheckRange("wz", config.wz_min, config.wz_max);
  if (config.standing_share < 0 || config.standing_share > 1) {
    throw ConfigError("commands.standing_share",
                      "must be in [0, 1], got " + std::to_string(config.standing_share));
  }
  if (config.resample_s <= 0) {
    throw ConfigError("commands.resample_s", "must be positive, got " +
                                                 std::to_string(config.resample_s));
  }
}

void CommandSampler::Sample(Rng* rng, VelocityCommand* command) const {
  command->vx = rng->Uniform(config_.vx_min, config_.vx_max);
  command->vy = rng->Uniform(config_.vy_min, config_.vy_max);
  command->wz = rng->Uniform(config_.wz_min, config_.wz_max);
  command->heading = rng->Uniform(-M_PI, M_PI);
  command->standing = rng->Bernoulli(config_.standing_share);
  if (command->standing) command->vx = command->vy = command->wz = 0.0;
}

void CommandSampler::UpdateHeading(double base_yaw, VelocityCommand* command) const {
  if (!config_.heading_mode || command->standing) return;
  const double error = std::remainder(command->heading - base_yaw, 2.0 * M_PI);
  command->wz = std::clamp(config_.heading_stiffness * error, config_.wz_min, config_.wz_max);
}

int CommandSampler::resample_steps(double step_dt) const {
  return std::max(1, static_cast<int>(std::lround(config_.resample_s / step_dt)));
}

}  // namespace hmloco
