// The field tables of a whole app config: the env sections and the learning sections (policy, ppo,
// runner, symmetry). The sensors, dataset and EDS-training sections are read by their own readers
// (app/config/perception_config_loader.cc, eds_train_config_loader.cc), not tables yet.
#pragma once

#include "app/config/app_config.h"
#include "app/config/env_config_fields.h"
#include "app/config/rl_config_fields.h"

namespace hmloco::app {

template <typename V>
void Fields(V& v, AppConfig& c) {
  Fields(v, c.env);
  v.Section("policy", [&c](auto& f) { Fields(f, c.policy); });
  v.Section("ppo", [&c](auto& f) { Fields(f, c.ppo); });
  v.Section("runner", [&c](auto& f) { Fields(f, c.runner); });
  v.Section("symmetry", [&c](auto& f) { Fields(f, c.symmetry); });
}

}  // namespace hmloco::app
