// hmloco export-policy --checkpoint FILE --out FILE: the deployable part of a training
// checkpoint. Keeps the actor-critic (networks, log-std, normalizers), the policy contract, the
// resolved config and the iteration / env-step counters; drops the optimizer state (two thirds of
// the file), so the result runs with eval and render but cannot be resumed.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "app/commands/command.h"
#include "app/output_guard.h"
#include "rl/checkpoint.h"

namespace hmloco::app {

void AddExportPolicyCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "export-policy", "a training checkpoint without its optimizer state (for eval / render)");
  auto checkpoint = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--checkpoint", *checkpoint, "training checkpoint (.h5)")->required();
  cmd->add_option("--out", *out, "policy file to write (.h5)")->required();
  cmd->callback([checkpoint, out]() {
    RequireDistinctFiles({"--out", *out}, {{"--checkpoint", *checkpoint}});
    rl::CheckpointInfo info;
    std::unique_ptr<ActorCritic> policy = rl::LoadPolicy(*checkpoint, &info);
    info.rng_state.clear();  // only a resumed run would use these
    info.curriculum_levels.clear();
    rl::SaveCheckpoint(*out, *policy, /*ppo=*/nullptr, info);
    std::cout << *out << " (" << std::filesystem::file_size(*out) << " bytes, iteration "
              << info.iteration << ", " << info.total_env_steps << " env steps)\n";
  });
}

}  // namespace hmloco::app
