// hmloco train: PPO on the configured env, with a run directory holding the resolved config,
// log.txt, metrics.csv and checkpoints (checkpoint.h5 = latest, model_<iteration>.h5 every
// runner.save_interval iterations). --resume DIR continues a run: same iteration counter,
// learning rate, optimizer state and budget. --init-from FILE starts a new run from another
// policy's weights, mapped through the two observation contracts (rl/warm_start.h), with a fresh
// optimizer and counters. Ctrl-C saves a checkpoint and exits cleanly.
//
// Under mpirun / srun (app/job.h) it is one rank of a data-parallel job: the config describes
// the job, env.num_envs is split evenly over the ranks, and rank 0 alone writes the run
// directory (policy/communicator.h says what the ranks share).
#include <spdlog/spdlog.h>

#include <filesystem>
#include <optional>

#include "app/atomic_file.h"
#include "app/commands/command.h"
#include "app/env_factory.h"
#include "app/format.h"
#include "app/interrupt.h"
#include "app/job.h"
#include "app/metrics_log.h"
#include "app/policy_contract.h"
#include "app/run_directory.h"
#include "app/version.h"
#include "rl/checkpoint.h"
#include "rl/distributed.h"
#include "rl/runner.h"
#include "rl/symmetry.h"
#include "rl/warm_start.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

struct TrainOptions {
  ConfigOptions config;
  std::string run_dir;
  std::string resume;
  std::string init_from;
  std::vector<std::string> init_zero;  // terms whose columns start at zero anyway
  bool init_widen = false;             // hidden layers may be wider than the file's
  bool overwrite = false;
};

// --resume takes a run directory or one of its model_<iteration>.h5 snapshots.
struct ResumePoint {
  std::string dir;
  std::string checkpoint;
};

ResumePoint FindResumePoint(const std::string& resume) {
  if (fs::is_directory(resume)) return {resume, (fs::path(resume) / "checkpoint.h5").string()};
  const fs::path file(resume);
  if (fs::is_regular_file(file) && file.extension() == ".h5") {
    const std::string dir = file.has_parent_path() ? file.parent_path().string() : ".";
    return {dir, file.string()};
  }
  throw ConfigFileError(resume + ": --resume needs a run directory or a checkpoint .h5 in one");
}

// A resumed run keeps its env and networks: only these may change with --set.
void RequireResumableOverrides(const std::vector<std::string>& overrides,
                               const std::string& dir) {
  for (const std::string& kv : overrides) {
    const std::string key = kv.substr(0, kv.find('='));
    const bool allowed = key.rfind("ppo.", 0) == 0 || key.rfind("runner.", 0) == 0 ||
                         key.rfind("symmetry.", 0) == 0 || key == "env.threads";
    if (!allowed) {
      throw std::runtime_error(
          "--set " + kv + ": a resumed run keeps its env and networks (only ppo.*, runner.*, "
          "symmetry.* and env.threads may change); start a new run from it with --init-from " +
          dir + "/checkpoint.h5");
    }
  }
}

void RunTrain(const TrainOptions& o) {
  if (!o.resume.empty() && !o.init_from.empty()) {
    throw std::runtime_error("--resume continues a run and --init-from starts a new one: give one");
  }
  if (!o.init_zero.empty() && o.init_from.empty()) {
    throw std::runtime_error("--init-zero applies to --init-from: give the policy to start from");
  }
  if (o.init_widen && o.init_from.empty()) {
    throw std::runtime_error("--init-widen applies to --init-from: give the policy to start from");
  }
  if (!o.resume.empty() && (!o.run_dir.empty() || o.overwrite)) {
    throw std::runtime_error("--resume names its run directory: --run-dir and --overwrite do not "
                             "apply");
  }
  const ResumePoint resume = o.resume.empty() ? ResumePoint{} : FindResumePoint(o.resume);
  // Configuration: a resumed run starts from its own resolved config, then --set.
  AppConfig config = [&] {
    if (o.resume.empty()) return o.config.Load();
    const std::string resolved = resume.dir + "/config.yaml";
    if (!fs::exists(resolved)) throw ConfigFileError(resolved + ": no such file (not a run dir?)");
    RequireResumableOverrides(o.config.overrides, resume.dir);
    return LoadAppConfig(resolved, o.config.overrides);
  }();
  // Every rank of a job must train the same thing: compared before the first collective that
  // depends on the networks' shapes.
  Communicator& comm = Job();
  rl::RequireSameOnEveryRank(
      comm, rl::Fingerprint(config.doc.Dump() + "\n" + CodeVersion() + "\n" + o.resume + "\n" +
                            o.init_from + (o.init_widen ? " --init-widen" : "")),
      "configuration (resolved config, code version, --resume, --init-from, --init-widen)");
  // Everything that can fail on the inputs (env, networks, the warm start, the checkpoint to
  // resume) runs before anything in the run directory is written, so a bad input touches no file.
  const EnvConfig rank_env = RankEnvConfig(config.env, comm);
  auto env = MakeVecEnv(config, rank_env, rl::FirstEnvIndex(comm, rank_env.num_envs));
  rl::OnPolicyRunner runner(env.get(), config.policy, config.ppo, config.runner.seed, &comm);
  rl::CheckpointContract contract = MakePolicyContract(*env);
  std::unique_ptr<rl::SymmetryExtension> symmetry;
  if (config.symmetry.enabled()) {
    try {
      const EnvMirrors mirrors = env->Mirrors();
      symmetry = std::make_unique<rl::SymmetryExtension>(config.symmetry, mirrors.policy_obs,
                                                         mirrors.critic_obs, mirrors.actions,
                                                         runner.actor_critic());
    } catch (const ConfigError& e) {
      RethrowWithFile(config.doc, e);
    }
    runner.ppo().set_extension(symmetry.get());
  }
  std::string warm_start_summary;
  if (!o.init_from.empty()) {
    if (!fs::exists(o.init_from)) throw std::runtime_error(o.init_from + ": no such file");
    const std::string target = o.config.config.empty() ? "the train config" : o.config.config;
    const std::vector<std::string> mismatches =
        ActionMismatches(rl::ReadCheckpointInfo(o.init_from).contract, contract);
    if (!mismatches.empty()) {
      std::string text;
      for (const std::string& m : mismatches) text += "\n  " + m;
      throw std::runtime_error(o.init_from + ": --init-from copies a policy whose actions mean "
                               "something else in " + target + ":" + text);
    }
    rl::WarmStartOptions warm_start;
    warm_start.reset_terms = o.init_zero;
    warm_start.widen_hidden = o.init_widen;
    warm_start_summary = rl::InitFromPolicy(o.init_from, contract, target,
                                            &runner.actor_critic(), warm_start).Summary();
    contract.SetString("init_from", o.init_from);
    if (o.init_widen) contract.SetString("init_widen", "true");
    if (!o.init_zero.empty()) contract.SetStrings("init_zero", o.init_zero);
  }
  // The directory's lock first: a second process on it fails here, before reading or writing.
  // Rank 0 owns the run directory; the other ranks read the checkpoint to resume from it.
  std::optional<RunDirectory> run_dir;
  if (comm.is_root()) {
    run_dir.emplace(
        RunDirectory::Open(config.runner.name, !o.resume.empty() ? resume.dir : o.run_dir));
  }
  const std::string latest = run_dir ? run_dir->File("checkpoint.h5") : resume.checkpoint;
  if (comm.is_root() && o.resume.empty() && run_dir->HoldsRun()) {
    const RunDirectory& run = *run_dir;
    if (!o.overwrite) {
      throw std::runtime_error(run.path() + ": the directory holds a run (checkpoint.h5, "
                               "metrics.csv); continue it with --resume " + run.path() +
                               ", or pass --overwrite to start a new run in its place");
    }
    run.RemoveRunFiles();
  }
  // Rank 0 checked the run directory before any rank reads from it.
  comm.Barrier();
  if (!o.resume.empty()) {
    if (!fs::exists(resume.checkpoint)) {
      throw std::runtime_error(resume.checkpoint + ": no checkpoint to resume from");
    }
    // The checkpoint must belong to this run's robot and env (a file copied in from another run
    // could have the same sizes and other joints, gains or timing).
    const std::vector<std::string> mismatches =
        ContractMismatches(rl::ReadCheckpointInfo(resume.checkpoint).contract, contract);
    if (!mismatches.empty()) {
      std::string list;
      for (const std::string& m : mismatches) list += "\n  " + m;
      throw std::runtime_error(resume.checkpoint + ": written for another robot or env than " +
                               resume.dir + "/config.yaml describes:" + list);
    }
    const rl::CheckpointInfo resumed = rl::LoadRunnerCheckpoint(resume.checkpoint, &runner);
    if (config.ppo.max_iterations <= runner.iteration()) {
      throw ConfigError("ppo.max_iterations",
                        std::to_string(config.ppo.max_iterations) + " is not above the iteration " +
                            std::to_string(runner.iteration()) + " of " + resume.checkpoint +
                            ": raise it with --set ppo.max_iterations=N to train further");
    }
    // Resuming from an older snapshot: the newer latest checkpoint is kept as its own snapshot
    // before the next save replaces it.
    std::error_code no_latest;
    if (run_dir && fs::exists(latest) && !fs::equivalent(resume.checkpoint, latest, no_latest)) {
      const int newer = rl::ReadCheckpointInfo(latest).iteration;
      const std::string keep = run_dir->File("model_" + std::to_string(newer) + ".h5");
      if (newer > runner.iteration() && !fs::exists(keep)) CopyFileAtomically(latest, keep);
    }
    // A run started with --init-from keeps saying so.
    if (resumed.contract.Has("init_from")) {
      contract.SetString("init_from", resumed.contract.GetString("init_from"));
    }
    if (resumed.contract.Has("init_zero")) {
      contract.SetStrings("init_zero", resumed.contract.GetStrings("init_zero"));
    }
    if (resumed.contract.Has("init_widen")) {
      contract.SetString("init_widen", resumed.contract.GetString("init_widen"));
    }
    runner.set_max_iterations(config.ppo.max_iterations);
  }
  // Rank 0's weights (initialised, warm-started or resumed) on every rank.
  rl::BroadcastParameters(comm, &runner.actor_critic());
  if (run_dir) {
    run_dir->WriteConfig(config.doc);
    run_dir->InstallLogger();
    run_dir->RecordInvocation();
  }
  const std::string config_text = config.doc.Dump();
  if (!warm_start_summary.empty()) {
    spdlog::info("initialised from {}:\n{}", o.init_from, warm_start_summary);
  }
  if (!o.resume.empty()) {
    spdlog::info("resumed {} at iteration {} ({} env steps), lr {:.2e}", resume.checkpoint,
                 runner.iteration(), runner.total_env_steps(), runner.ppo().learning_rate());
  }
  spdlog::info("training: {} envs x {} steps per iteration, {} iterations, policy obs {}, "
               "critic obs {}, actions {}",
               config.env.num_envs, config.ppo.num_steps_per_env, runner.max_iterations(),
               env->policy_obs_dim(), env->critic_obs_dim(), env->action_dim());
  if (comm.distributed()) {
    spdlog::info("data-parallel: {}, {} envs per rank, {} threads per rank", comm.Describe(),
                 env->num_envs(), env->threads());
  }

  std::optional<MetricsLog> metrics;
  if (run_dir) {
    metrics.emplace(run_dir->File("metrics.csv"), env->episode_stats().names, env->gauge_names(),
                    runner.iteration());
  }
  // Collective (every rank gathers its curriculum levels); rank 0 writes.
  auto save = [&](const char* why) {
    rl::SaveRunnerCheckpoint(latest, runner, config_text, CodeVersion(), contract);
    spdlog::info("checkpoint ({}): {} at iteration {}", why, latest, runner.iteration());
  };
  const int error_index = env->episode_stats().Index(kLinVelErrorStat);

  // Ctrl-C ends the run after the current iteration and saves the checkpoint.
  InterruptScope interrupt;
  runner.Learn([&](const rl::IterationLog& log) {
    if (metrics) metrics->Write(log);
    const double lin_err =
        error_index >= 0 && !log.episode_means.empty() ? log.episode_means[error_index] : 0.0;
    spdlog::info("it {}/{} | steps {} | {}/s | reward {:.2f} | ep {:.1f} s | fall {:.0f}% | "
                 "v_err {:.2f} | level {:.2f} | std {:.2f} | ETA {}",
                 log.iteration, log.max_iterations, FormatCount(log.total_env_steps),
                 FormatCount(log.steps_per_s), log.mean_reward, log.mean_episode_length_s,
                 100 * log.termination_rate, lin_err, log.terrain_level, log.ppo.action_std,
                 FormatDuration(log.eta_s));
    if (log.iteration % config.runner.save_interval == 0) {
      save("interval");
      if (run_dir) {
        CopyFileAtomically(latest,
                           run_dir->File("model_" + std::to_string(log.iteration) + ".h5"));
      }
    }
    if (config.runner.max_wall_clock_s > 0 && log.elapsed_s >= config.runner.max_wall_clock_s) {
      spdlog::info("runner.max_wall_clock_s = {} s reached", config.runner.max_wall_clock_s);
      return false;
    }
    return !interrupt.requested();
  });
  save(interrupt.requested() ? "interrupted" : "final");
  if (run_dir) {
    spdlog::info("run directory: {} (metrics.csv, log.txt, config.yaml, checkpoint.h5)",
                 run_dir->path());
  }
}

}  // namespace

void AddTrainCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("train", "train a policy with PPO");
  auto o = std::make_shared<TrainOptions>();
  AddConfigOptions(cmd, &o->config, ResolveTrainConfigPath());
  cmd->add_option("--run-dir", o->run_dir, "run directory (default runs/<name>-<timestamp>)");
  cmd->add_option("--resume", o->resume,
                  "continue the run in this directory (or from one of its model_N.h5)");
  cmd->add_flag("--overwrite", o->overwrite,
                "start a new run in a --run-dir that holds one (its run files are removed)");
  cmd->add_option("--init-from", o->init_from,
                  "start from this policy's weights (checkpoint or export); observation terms "
                  "it lacks start at zero");
  cmd->add_option("--init-zero", o->init_zero,
                  "with --init-from: these observation terms start at zero too (e.g. "
                  "heightmap,heightmap_gt, so a grid study starts every variant alike)")
      ->delimiter(',');
  cmd->add_flag("--init-widen", o->init_widen,
                "with --init-from: policy.*_hidden_dims may be wider than the file's (new units "
                "start with zero outgoing weights: the policy acts as the file's at iteration 0)");
  cmd->callback([o]() { RunTrain(*o); });
}

}  // namespace hmloco::app
