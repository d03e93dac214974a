#include "app/cli.h"

#include <Eigen/Core>
#include <H5Cpp.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "app/commands/command.h"
#include "app/job.h"
#include "app/run_directory.h"
#include "app/version.h"
#include "envs/env_config.h"
#include "policy/nn/hdf5_error.h"

namespace hmloco::app {
namespace {

// OpenMP's default spin-waiting collapses a synchronous step loop when the host gives fewer
// cores than threads (docs/design.md: 31k -> 1k steps/s). libgomp reads OMP_WAIT_POLICY when it is
// loaded, before main, so set it and re-execute once if the user did not choose a policy.
void EnsurePassiveOpenMpWait(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  setenv("OMP_WAIT_POLICY", "passive", 1);
  execv("/proc/self/exe", argv);  // returns only on failure: then run with the default policy
}

// Only `train`, `train-eds` (and the worker of `bench mpi`) run as one rank of several; any
// other command would run the same work K times and race on its outputs.
bool RunsDataParallel(int argc, char** argv) {
  std::vector<std::string> commands;  // the leading words that are not options
  for (int i = 1; i < argc && commands.size() < 2; ++i) {
    if (argv[i][0] == '-') break;
    commands.emplace_back(argv[i]);
  }
  return (!commands.empty() && (commands[0] == "train" || commands[0] == "train-eds")) ||
         (commands.size() == 2 && commands[0] == "bench" && commands[1] == "mpi-worker");
}

int RunCommands(int argc, char** argv);

}  // namespace

int RunCli(int argc, char** argv) {
  EnsurePassiveOpenMpWait(argv);
  JobScope job(&argc, &argv);
  if (Job().distributed() && !RunsDataParallel(argc, argv)) {
    spdlog::error("started as {} ({}): only `hmloco train` and `train-eds` run data-parallel; run this command "
                  "without mpirun/srun", Job().Describe(), argc > 1 ? argv[1] : "no command");
    return EndJobAfterError(2);
  }
  const int code = RunCommands(argc, argv);
  return code == 0 ? 0 : EndJobAfterError(code);
}

namespace {

int RunCommands(int argc, char** argv) {
  SetCommandLine(argc, argv);
  // Errors before any run directory exists go to stderr too. Once per process: a caller that
  // installed its own logger (a test's ring buffer) keeps it for later commands.
  static const bool console_installed = (InstallConsoleLogger(), true);
  (void)console_installed;
  // The networks' GEMMs run on one thread: Eigen's OpenMP-threaded GEMM contends with the env's
  // OpenMP workers on a shared host (a PPO update measured 15x slower with 2 Eigen threads).
  Eigen::setNbThreads(1);
  CLI::App app{"hmloco: terrain-aware humanoid locomotion on MuJoCo"};
  app.set_version_flag("--version", CodeVersion());
  app.require_subcommand(1);
  AddEnvInfoCommand(app);
  AddTrainCommand(app);
  AddEvalCommand(app);
  AddRobustnessCommand(app);
  AddSweepCommand(app);
  AddPlotCommand(app);
  AddReportCommand(app);
  AddExportPolicyCommand(app);
  AddAveragePoliciesCommand(app);
  AddRenderCommand(app);
  AddDatasetCommand(app);
  AddPretrainAeCommand(app);
  AddTrainEdsCommand(app);
  AddEvalEdsCommand(app);
  AddBenchCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const ConfigFileError& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const ConfigError& e) {
    spdlog::error("config: {}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  } catch (const H5::Exception& e) {
    // HDF5's C++ exceptions are not std::exceptions; a command that lets one through still
    // gets a message instead of std::terminate.
    spdlog::error("HDF5: {} ({})", nn::Hdf5FailureText(e), e.getFuncName());
    return 1;
  } catch (...) {
    spdlog::error("unexpected error of unknown type (a bug: please report the command line)");
    return 1;
  }
  return 0;
}

}  // namespace

}  // namespace hmloco::app
