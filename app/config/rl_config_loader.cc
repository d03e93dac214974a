#include "app/config/rl_config_loader.h"

#include "app/config/rl_config_fields.h"

namespace hmloco::app {
namespace {

template <typename T>
void ReadSection(ConfigReader r, T* config) {
  ReadFields fields(r);
  Fields(fields, *config);
  r.Finish();
}

}  // namespace

void ReadPolicyConfig(ConfigReader r, ActorCriticConfig* c) { ReadSection(r, c); }
void ReadPpoConfig(ConfigReader r, rl::PpoConfig* c) { ReadSection(r, c); }
void ReadRunnerConfig(ConfigReader r, RunnerConfig* c) { ReadSection(r, c); }
void ReadSymmetryConfig(ConfigReader r, rl::SymmetryConfig* c) { ReadSection(r, c); }

}  // namespace hmloco::app
