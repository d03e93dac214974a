// hmloco average-policies --out FILE IN.h5 IN.h5 ...: one policy whose every network tensor
// (actor, critic, log-std) is the mean of the inputs' (uniform weight averaging of snapshots, as
// stochastic weight averaging does). Snapshots of one PPO run at a small learning rate lie close
// together in weight space, and a policy's fall rate swings between neighbouring snapshots;
// their mean is a candidate that no single snapshot is. The inputs must be the same policy shape
// on the same contract (observation terms, actions, timing, model), and are refused with an
// error naming the file and the tensor or contract key that differ. Observation normalizers are
// refused too: a mean of two normalizers' statistics is not the statistics of either's data.
// The output is an export (no optimizer state): its iteration and env steps are the latest
// input's (the largest iteration), and its contract lists the inputs under `averaged_from`.
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "app/commands/command.h"
#include "app/output_guard.h"
#include "rl/checkpoint.h"

namespace hmloco::app {
namespace {

// Contract keys that say where a file came from, not what the policy means.
const std::set<std::string> kProvenanceKeys = {"init_from", "contract_written_by",
                                               "averaged_from"};

void RequireSameContract(const rl::CheckpointContract& first, const std::string& first_path,
                         const rl::CheckpointContract& other, const std::string& other_path) {
  for (const auto& [key, value] : first.values()) {
    if (kProvenanceKeys.count(key)) continue;
    const auto it = other.values().find(key);
    if (it == other.values().end() || it->second != value) {
      throw std::runtime_error(other_path + ": contract key '" + key + "' differs from " +
                               first_path + "'s (" +
                               (it == other.values().end() ? "absent" : "another value") +
                               "); only snapshots of one policy can be averaged");
    }
  }
  for (const auto& [key, value] : other.values()) {
    if (!kProvenanceKeys.count(key) && !first.Has(key)) {
      throw std::runtime_error(other_path + ": contract key '" + key + "' is absent from " +
                               first_path + "; only snapshots of one policy can be averaged");
    }
  }
}

void AverageSnapshots(const std::vector<std::string>& inputs, const std::string& out) {
  if (inputs.size() < 2) throw std::runtime_error("average-policies: give two or more policies");
  std::vector<NamedPath> named;
  for (const std::string& in : inputs) named.push_back({"an input", in});
  RequireDistinctFiles({"--out", out}, named);

  // Normalizers are not tensors of Parameters(): a policy with one is refused, not half-averaged.
  auto require_no_normalizer = [](const ActorCritic& policy, const std::string& path) {
    const ActorCriticConfig& config = policy.config();
    if (config.actor_obs_normalization || config.critic_obs_normalization) {
      throw std::runtime_error(path + ": policy.actor/critic_obs_normalization is on; averaging "
                                      "normalizer statistics is not supported");
    }
  };
  rl::CheckpointInfo info;
  std::unique_ptr<ActorCritic> mean = rl::LoadPolicy(inputs[0], &info);
  require_no_normalizer(*mean, inputs[0]);
  std::vector<nn::Param> sum = mean->Parameters();
  for (size_t f = 1; f < inputs.size(); ++f) {
    rl::CheckpointInfo other_info;
    std::unique_ptr<ActorCritic> other;
    try {
      other = rl::LoadPolicy(inputs[f], &other_info);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(std::string(e.what()) + " (average-policies input " +
                               std::to_string(f + 1) + ")");
    }
    require_no_normalizer(*other, inputs[f]);
    RequireSameContract(info.contract, inputs[0], other_info.contract, inputs[f]);
    const std::vector<nn::Param> add = other->Parameters();
    if (add.size() != sum.size()) {
      throw std::runtime_error(inputs[f] + ": " + std::to_string(add.size()) + " tensors, " +
                               inputs[0] + " has " + std::to_string(sum.size()));
    }
    for (size_t i = 0; i < sum.size(); ++i) {
      if (add[i].name != sum[i].name || add[i].value->rows() != sum[i].value->rows() ||
          add[i].value->cols() != sum[i].value->cols()) {
        throw std::runtime_error(inputs[f] + ": tensor '" + add[i].name + "' (" +
                                 std::to_string(add[i].value->rows()) + " x " +
                                 std::to_string(add[i].value->cols()) + ") does not match " +
                                 inputs[0] + "'s '" + sum[i].name + "' (" +
                                 std::to_string(sum[i].value->rows()) + " x " +
                                 std::to_string(sum[i].value->cols()) + ")");
      }
      *sum[i].value += *add[i].value;
    }
    if (other_info.iteration >= info.iteration) {
      info.iteration = other_info.iteration;
      info.total_env_steps = other_info.total_env_steps;
    }
  }
  const float scale = 1.0f / static_cast<float>(inputs.size());
  for (nn::Param& p : sum) *p.value *= scale;

  info.contract.SetStrings("averaged_from", inputs);
  info.rng_state.clear();  // only a resumed run would use these
  info.curriculum_levels.clear();
  rl::SaveCheckpoint(out, *mean, /*ppo=*/nullptr, info);
}

}  // namespace

void AddAveragePoliciesCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "average-policies",
      "one policy whose weights are the mean of snapshots of the same policy (for eval / render)");
  auto out = std::make_shared<std::string>();
  auto inputs = std::make_shared<std::vector<std::string>>();
  cmd->add_option("--out", *out, "policy file to write (.h5)")->required();
  cmd->add_option("inputs", *inputs, "two or more checkpoints or exports of one policy")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->callback([out, inputs]() {
    AverageSnapshots(*inputs, *out);
    std::cout << *out << " (the mean of " << inputs->size() << " policies, "
              << std::filesystem::file_size(*out) << " bytes)\n";
  });
}

}  // namespace hmloco::app
