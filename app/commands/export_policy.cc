// hmloco export-policy --checkpoint FILE --out FILE: the deployable part of a training
// checkpoint. Keeps the actor-critic (networks, log-std, normalizers), the policy contract, the
// resolved config and the iteration / env-step counters; drops the optimizer state (two thirds of
// the file), so the result runs with eval and render but cannot be resumed. --format onnx writes
// the actor as an ONNX model instead (policy/onnx/actor_onnx.h), the normalizer in the graph and
// the policy contract in its metadata_props ("contract.<key>").
// The contract is written anew from a one-env instance of the checkpoint's own config (after
// checking that the stored one fits it), so an export made with this code carries every key the
// current contract has (docs/policy-format.md); --keep-contract copies the stored one instead.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <cstdio>
#include <sstream>
#include <variant>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "app/atomic_file.h"
#include "app/checkpoint_config.h"
#include "app/commands/command.h"
#include "app/env_factory.h"
#include "app/policy_contract.h"
#include "app/output_guard.h"
#include "app/version.h"
#include "policy/onnx/actor_onnx.h"
#include "rl/checkpoint.h"

namespace hmloco::app {
namespace {

// A contract value as text: strings as they are, numbers with every digit, lists as JSON arrays
// (term definitions contain commas, so a list must be parseable: json.loads in Python).
std::string ContractText(const rl::CheckpointContract::Value& value) {
  auto number = [](double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return std::string(buffer);
  };
  if (const auto* s = std::get_if<std::string>(&value)) return *s;
  if (const auto* d = std::get_if<double>(&value)) return number(*d);
  if (const auto* v = std::get_if<std::vector<double>>(&value)) {
    std::string out = "[";
    for (size_t i = 0; i < v->size(); ++i) out += (i ? ", " : "") + number((*v)[i]);
    return out + "]";
  }
  return nlohmann::json(std::get<std::vector<std::string>>(value)).dump();
}

void WriteOnnx(const std::string& out, const ActorCritic& policy, const rl::CheckpointInfo& info,
               const std::string& checkpoint) {
  std::vector<std::pair<std::string, std::string>> metadata = {
      {"hmloco.checkpoint", checkpoint},
      {"hmloco.code_version", info.code_version.empty() ? std::string(CodeVersion()) : info.code_version},
      {"hmloco.iteration", std::to_string(info.iteration)},
      {"hmloco.env_steps_trained", std::to_string(info.total_env_steps)}};
  for (const auto& [key, value] : info.contract.values()) {
    metadata.emplace_back("contract." + key, ContractText(value));
  }
  WriteTextAtomically(out, onnx::ActorToOnnx(policy, metadata));
}

// The contract as the current code writes it for the checkpoint's config; the stored contract
// must fit that env (same observation layout, action scale, timing, grid, model), so refreshing
// adds keys and never changes what the policy means. Keys only the stored contract has (e.g.
// init_from) are kept.
rl::CheckpointContract RefreshedContract(const ActorCritic& policy, const rl::CheckpointInfo& info,
                                         const std::string& checkpoint) {
  const AppConfig config = LoadCheckpointConfig(checkpoint, "", {"env.num_envs=1"});
  const auto env = MakeVecEnv(config);
  try {
    RequirePolicyFitsEnv(policy, info.contract, checkpoint, *env);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) +
                             "\n(export-policy --keep-contract copies the stored contract as it is)");
  }
  rl::CheckpointContract contract = info.contract;
  const rl::CheckpointContract current = MakePolicyContract(*env);
  std::vector<std::string> added;
  for (const auto& [key, value] : current.values()) {
    if (!contract.Has(key)) added.push_back(key);
    if (const auto* v = std::get_if<std::string>(&value)) contract.SetString(key, *v);
    if (const auto* v = std::get_if<double>(&value)) contract.SetDouble(key, *v);
    if (const auto* v = std::get_if<std::vector<double>>(&value)) contract.SetVector(key, *v);
    if (const auto* v = std::get_if<std::vector<std::string>>(&value)) contract.SetStrings(key, *v);
  }
  // Keys the stored contract lacked (e.g. model_checksum, torque_limit of an older file) are
  // taken from this code's env, unchecked: say so, in the log and in the file.
  if (!added.empty()) {
    std::string keys;
    for (const std::string& k : added) keys += (keys.empty() ? "" : ", ") + k;
    spdlog::info("{}: contract keys added from the current code and config: {}", checkpoint, keys);
  }
  contract.SetString("contract_written_by", CodeVersion());
  return contract;
}

}  // namespace

void AddExportPolicyCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "export-policy", "a training checkpoint without its optimizer state (for eval / render)");
  auto checkpoint = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>("h5");
  cmd->add_option("--checkpoint", *checkpoint, "training checkpoint (.h5)")->required();
  cmd->add_option("--out", *out, "policy file to write (.h5, or .onnx with --format onnx)")
      ->required();
  cmd->add_option("--format", *format, "h5: hmloco's policy file; onnx: the actor as an ONNX "
                                       "model (normalizer included, contract in its metadata)")
      ->capture_default_str()
      ->check(CLI::IsMember({"h5", "onnx"}));
  auto keep_contract = std::make_shared<bool>(false);
  cmd->add_flag("--keep-contract", *keep_contract,
                "copy the stored contract as it is instead of writing it anew from the "
                "checkpoint's config");
  cmd->callback([checkpoint, out, format, keep_contract]() {
    RequireDistinctFiles({"--out", *out}, {{"--checkpoint", *checkpoint}});
    rl::CheckpointInfo info;
    std::unique_ptr<ActorCritic> policy = rl::LoadPolicy(*checkpoint, &info);
    if (!*keep_contract) info.contract = RefreshedContract(*policy, info, *checkpoint);
    if (*format == "onnx") {
      WriteOnnx(*out, *policy, info, *checkpoint);
      std::cout << *out << " (ONNX, " << std::filesystem::file_size(*out) << " bytes, iteration "
                << info.iteration << ")\n";
      return;
    }
    info.rng_state.clear();  // only a resumed run would use these
    info.curriculum_levels.clear();
    rl::SaveCheckpoint(*out, *policy, /*ppo=*/nullptr, info);
    std::cout << *out << " (" << std::filesystem::file_size(*out) << " bytes, iteration "
              << info.iteration << ", " << info.total_env_steps << " env steps)\n";
  });
}

}  // namespace hmloco::app
