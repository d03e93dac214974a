// A run directory, runs/<name>-<timestamp>/ (or an explicit path): holds the resolved config
// (config.yaml) and the log (log.txt, through spdlog, also echoed to the console).
//
// A run directory has one owner at a time: Open() takes an exclusive flock(2) on DIR/run.lock
// (holding the owner's pid and command line) for the lifetime of the RunDirectory. A second
// process on the same directory fails at once with the owner named; the kernel drops the lock
// when the owner exits, kill -9 included, so a killed run can be resumed.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/config/yaml_document.h"

namespace hmloco::app {

class RunDirectory {
 public:
  // Creates the directory (an explicit `dir` may already exist, e.g. for --resume) and takes
  // its lock. Throws std::runtime_error naming the directory when another process holds it.
  static RunDirectory Open(const std::string& name, const std::string& dir = "");
  // Open() + WriteConfig() + InstallLogger(): for commands whose directory holds one output.
  // A directory that already holds one of `outputs` (an earlier run's result, which this run
  // would otherwise present as its own if it saved nothing) is refused before anything is
  // written.
  static RunDirectory Create(const std::string& name, const YamlDocument& config,
                             const std::string& dir = "",
                             const std::vector<std::string>& outputs = {});

  // config.yaml, written through a temporary (an existing one is never left half-written).
  void WriteConfig(const YamlDocument& config) const;
  // Installs the console + log.txt logger as spdlog's default (log.txt is appended to).
  void InstallLogger() const;
  // Appends one line (time and command line) to invocations.txt: what made each part of a run.
  void RecordInvocation() const;

  // True when the directory holds a training run's files (checkpoint.h5, metrics.csv).
  bool HoldsRun() const;
  // Removes the files a training run writes (checkpoint, snapshots, metrics, log, config,
  // invocations); anything else in the directory stays. For train --overwrite.
  void RemoveRunFiles() const;

  const std::string& path() const { return path_; }
  std::string File(const std::string& name) const { return path_ + "/" + name; }

 private:
  struct Lock;
  std::string path_;
  std::shared_ptr<Lock> lock_;  // released when the last copy goes
};

// Console-only logging on stderr (stdout is for --json and other command output), installed
// before every command; a run directory adds its log file (RunDirectory::InstallLogger).
void InstallConsoleLogger();

// The command line of this process ("hmloco train --config ..."), as RunCli received it.
void SetCommandLine(int argc, char** argv);
const std::string& CommandLine();

}  // namespace hmloco::app
