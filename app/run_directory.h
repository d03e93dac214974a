// A run directory, runs/<name>-<timestamp>/ (or an explicit path): holds the resolved config
// (config.yaml) and the log (log.txt, through spdlog, also echoed to the console).
#pragma once

#include <string>

#include "app/config/yaml_document.h"

namespace hmloco::app {

class RunDirectory {
 public:
  // Creates the directory (an explicit `dir` may already exist, e.g. for --resume), writes the
  // resolved config and installs the console + file logger as spdlog's default.
  static RunDirectory Create(const std::string& name, const YamlDocument& config,
                             const std::string& dir = "");
  const std::string& path() const { return path_; }
  std::string File(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

// Console-only logging for commands without a run directory.
void InstallConsoleLogger();

}  // namespace hmloco::app
