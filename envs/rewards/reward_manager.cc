#include "envs/rewards/reward_manager.h"

#include <cmath>
#include <sstream>

namespace hmloco {
namespace {

std::string KnownTerms() {
  std::string known;
  for (const auto& [name, factory] : RewardRegistry()) known += (known.empty() ? "" : ", ") + name;
  return known;
}

}  // namespace

RewardManager::RewardManager(const std::vector<RewardTermConfig>& configs,
                             const RewardSetup& setup) {
  const auto& registry = RewardRegistry();
  for (size_t i = 0; i < configs.size(); ++i) {
    const RewardTermConfig& config = configs[i];
    const std::string path = "rewards." + config.name;
    // Names are checked even for zero weights: a misspelt term must never pass silently.
    // `term` names the registry entry when one term is configured twice under two names.
    const std::string& entry = config.term.empty() ? config.name : config.term;
    auto it = registry.find(entry);
    if (it == registry.end()) {
      throw ConfigError(config.term.empty() ? path : path + ".term",
                        "unknown reward term '" + entry + "'; known: " + KnownTerms());
    }
    for (size_t j = 0; j < i; ++j) {
      if (configs[j].name == config.name) throw ConfigError(path, "duplicate reward term");
    }
    if (!std::isfinite(config.weight)) {
      std::ostringstream value;
      value << config.weight;
      throw ConfigError(path + ".weight", "weight must be finite, got " + value.str());
    }
    if (config.weight == 0.0) continue;  // disabled: not even constructed
    names_.push_back(config.name);
    weights_.push_back(config.weight);
    terms_.push_back(it->second(config, setup));
  }
}

void RewardManager::Allocate(int num_envs) { episode_sums_.setZero(num_terms(), num_envs); }

double RewardManager::Compute(int env, const RobotState& state, double dt) {
  double total = 0.0;
  for (size_t i = 0; i < terms_.size(); ++i) {
    const double r = weights_[i] * terms_[i]->Compute(state) * dt;
    episode_sums_(static_cast<Eigen::Index>(i), env) += r;
    total += r;
  }
  return total;
}

void RewardManager::ResetEpisode(int env) { episode_sums_.col(env).setZero(); }

}  // namespace hmloco
