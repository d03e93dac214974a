// The field tables of a whole app config: the env sections, the learning sections (policy, ppo,
// runner, symmetry) and the perception sections (sensors, dataset). The EDS training settings
// (configs/perception/eds_train.yaml) are a document of their own: Fields(v, EdsTrainSettings).
#pragma once

#include "app/config/app_config.h"
#include "app/config/env_config_fields.h"
#include "app/config/eds_train_config_loader.h"
#include "app/config/perception_config_fields.h"
#include "app/config/rl_config_fields.h"

namespace hmloco::app {

template <typename V>
void Fields(V& v, AppConfig& c) {
  Fields(v, c.env);
  v.Section("policy", [&c](auto& f) { Fields(f, c.policy); });
  v.Section("ppo", [&c](auto& f) { Fields(f, c.ppo); });
  v.Section("runner", [&c](auto& f) { Fields(f, c.runner); });
  v.Section("symmetry", [&c](auto& f) { Fields(f, c.symmetry); });
  v.Section("sensors", [&c](auto& f) { Fields(f, c.sensors); });
  v.Section("dataset", [&c](auto& f) { Fields(f, c.dataset); });
}

template <typename V>
void Fields(V& v, EdsTrainSettings& s) {
  v.Section("autoencoder", [&s](auto& f) { Fields(f, s.autoencoder); });
  v.Section("eds", [&s](auto& f) { Fields(f, s.eds); });
}

}  // namespace hmloco::app
