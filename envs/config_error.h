// The error every module throws for an invalid configuration value: `path` is the dotted config
// path ("ppo.learning_rate"), so app/ can add the file (or the --set) that gave the value. A
// header of its own so that policy/, rl/ and perception/ need not include the env's config.
#pragma once

#include <stdexcept>
#include <string>

namespace hmloco {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& path, const std::string& message)
      : std::runtime_error(path + ": " + message), path_(path) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace hmloco
