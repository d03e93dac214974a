// hmloco export-policy --checkpoint FILE --out FILE: the deployable part of a training
// checkpoint. Keeps the actor-critic (networks, log-std, normalizers), the policy contract, the
// resolved config and the iteration / env-step counters; drops the optimizer state (two thirds of
// the file), so the result runs with eval and render but cannot be resumed. --format onnx writes
// the actor as an ONNX model instead (policy/onnx/actor_onnx.h), the normalizer in the graph and
// the policy contract in its metadata_props ("contract.<key>").
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <cstdio>
#include <sstream>

#include "app/atomic_file.h"
#include "app/commands/command.h"
#include "app/output_guard.h"
#include "app/version.h"
#include "policy/onnx/actor_onnx.h"
#include "rl/checkpoint.h"

namespace hmloco::app {
namespace {

// A contract value as text: numbers with every digit, lists comma-separated.
std::string ContractText(const rl::CheckpointContract::Value& value) {
  auto number = [](double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return std::string(buffer);
  };
  if (const auto* s = std::get_if<std::string>(&value)) return *s;
  if (const auto* d = std::get_if<double>(&value)) return number(*d);
  std::ostringstream out;
  if (const auto* v = std::get_if<std::vector<double>>(&value)) {
    for (size_t i = 0; i < v->size(); ++i) out << (i ? "," : "") << number((*v)[i]);
  } else if (const auto* v = std::get_if<std::vector<std::string>>(&value)) {
    for (size_t i = 0; i < v->size(); ++i) out << (i ? "," : "") << (*v)[i];
  }
  return out.str();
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
  cmd->callback([checkpoint, out, format]() {
    RequireDistinctFiles({"--out", *out}, {{"--checkpoint", *checkpoint}});
    rl::CheckpointInfo info;
    std::unique_ptr<ActorCritic> policy = rl::LoadPolicy(*checkpoint, &info);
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
