// What every subcommand shares: registration into the CLI, and the --config/--set options.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "app/config/app_config.h"

namespace hmloco::app {

struct ConfigOptions {
  std::string config;
  std::vector<std::string> overrides;  // --set dotted.key=value
  // Loads the config (defaults when --config is absent).
  AppConfig Load() const;
};

// The default config of `train`.
std::string ResolveTrainConfigPath();

// Adds --config FILE and --set KEY=VALUE (repeatable) to a subcommand.
void AddConfigOptions(CLI::App* command, ConfigOptions* options, const std::string& default_path);

// Each subcommand file defines one of these; cli.cc lists them.
void AddEnvInfoCommand(CLI::App& app);
void AddTrainCommand(CLI::App& app);
void AddEvalCommand(CLI::App& app);
void AddRobustnessCommand(CLI::App& app);
void AddSweepCommand(CLI::App& app);
void AddPlotCommand(CLI::App& app);
void AddReportCommand(CLI::App& app);
void AddExportPolicyCommand(CLI::App& app);  // export_policy.cc
void AddAveragePoliciesCommand(CLI::App& app);  // average_policies.cc
void AddRenderCommand(CLI::App& app);
void AddDatasetCommand(CLI::App& app);
void AddPretrainAeCommand(CLI::App& app);  // EDS stage 1 (pretrain_ae.cc)
void AddTrainEdsCommand(CLI::App& app);    // EDS stage 2 (train_eds.cc)
void AddEvalEdsCommand(CLI::App& app);
void AddBenchCommand(CLI::App& app);  // the `bench` group; its members:
void AddBenchEnvCommand(CLI::App& bench);
void AddBenchEdsCommand(CLI::App& bench);
void AddBenchSensorsCommand(CLI::App& bench);
void AddBenchIterationCommand(CLI::App& bench);
void AddBenchMpiCommand(CLI::App& bench);  // and its internal `mpi-worker`

// The default config of `dataset` and `bench sensors`: configs/perception/dataset.yaml.
std::string DefaultDatasetConfigPath();
void AddBenchPpoCommand(CLI::App& bench);

}  // namespace hmloco::app
