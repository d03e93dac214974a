// YAML configuration documents: loading with composition, --set overrides, and the origin of
// every value, so an error names the file, the YAML path and the value.
//
// Composition: a file may start with `defaults: [a.yaml, b.yaml]` (paths relative to the file);
// those are loaded first, in order, and deep-merged (maps merge key by key, everything else is
// replaced), then the file's own keys are merged on top. `--set a.b.c=value` overrides are applied
// last; `value` is parsed as YAML (`--set rewards.feet_slide.weight=-0.2`,
// `--set terrain.types=[flat,rough]`).
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace hmloco::app {

// A configuration error with file, YAML path and message already formatted.
class ConfigFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class YamlDocument {
 public:
  // Loads `path` with its defaults; throws ConfigFileError for missing files, YAML syntax errors
  // (with line and column) and include cycles.
  static YamlDocument Load(const std::string& path);
  static YamlDocument FromString(const std::string& text, const std::string& name);

  // Applies "dotted.key=value"; throws ConfigFileError for a malformed override.
  void ApplyOverride(const std::string& assignment);

  const YAML::Node& root() const { return root_; }
  // The file (or "--set ...") that gave the value at a dotted path, falling back to the nearest
  // parent's origin and then to the main file.
  std::string OriginOf(const std::string& path) const;
  const std::string& main_file() const { return main_file_; }
  // The fully resolved configuration as YAML text (written to the run directory).
  std::string Dump() const;

 private:
  void Merge(YAML::Node target, const YAML::Node& source, const std::string& path,
             const std::string& origin);
  void LoadInto(const std::string& path, std::vector<std::string>* stack);

  YAML::Node root_ = YAML::Node(YAML::NodeType::Map);
  std::map<std::string, std::string> origins_;  // dotted path -> file
  std::string main_file_;
};

}  // namespace hmloco::app
