// Velocity commands: vx, vy, wz drawn from the configured ranges, resampled every resample_s,
// a configurable share standing still; in heading mode wz tracks a sampled heading target.
#pragma once

#include "envs/env_config.h"
#include "envs/random.h"
#include "envs/robot_state.h"

namespace hmloco {

class CommandSampler {
 public:
  // Throws ConfigError("commands.<field>", ...) for inverted ranges or bad shares.
  explicit CommandSampler(const CommandConfig& config);

  void Sample(Rng* rng, VelocityCommand* command) const;
  // Heading mode: sets wz from the heading error; otherwise a no-op.
  void UpdateHeading(double base_yaw, VelocityCommand* command) const;
  int resample_steps(double step_dt) const;

 private:
  CommandConfig config_;
};

}  // namespace hmloco
