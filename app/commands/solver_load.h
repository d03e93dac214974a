// The MuJoCo solver's load in a VecEnv, sampled at each env's last mj_step: contacts, constraint
// rows and solver iterations per env, what makes one floor's physics cost more than another's
// (bench env, bench iteration).
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <nlohmann/json.hpp>

#include "envs/vec_env.h"

namespace hmloco::app {

struct SolverLoad {
  double contacts = 0, rows = 0, iterations = 0;  // sums over samples
  int64_t samples = 0;                            // env states sampled

  void Sample(const VecEnv& env) {
    for (int i = 0; i < env.num_envs(); ++i) {
      const mjData* d = env.data(i);
      contacts += d->ncon;
      rows += d->nefc;
      iterations += d->solver_iter;
    }
    samples += env.num_envs();
  }

  // Means per sampled env state (0 before any sample).
  nlohmann::json Json() const {
    const double n = samples > 0 ? static_cast<double>(samples) : 1.0;
    return {{"contacts_per_env", contacts / n},
            {"constraint_rows_per_env", rows / n},
            {"solver_iterations_per_mj_step", iterations / n}};
  }
};

}  // namespace hmloco::app
