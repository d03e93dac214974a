// Typed reading of one YAML mapping into plain structs. Every key read is remembered; Finish()
// rejects the keys nobody read, so a typo is an error and never silently ignored. Errors name the
// file the value came from, the YAML path and the value.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "app/config/yaml_document.h"
#include "envs/env_config.h"  // ConfigError

namespace hmloco::app {

class ConfigReader {
 public:
  // `node` must be a mapping (or null/absent: then every Get keeps its default).
  ConfigReader(const YamlDocument& doc, YAML::Node node, std::string path);

  const std::string& path() const { return path_; }
  bool Has(const std::string& key) const;
  // Keys of the mapping, in file order.
  std::vector<std::string> Keys() const;

  // Optional scalars: a missing key keeps *out. Wrong type or out-of-range -> ConfigFileError.
  void Get(const std::string& key, bool* out);
  void Get(const std::string& key, std::string* out);
  void Get(const std::string& key, std::vector<std::string>* out);
  void Get(const std::string& key, std::vector<int>* out);
  void Get(const std::string& key, int* out, int min = std::numeric_limits<int>::min(),
           int max = std::numeric_limits<int>::max());
  void Get(const std::string& key, unsigned* out);
  void Get(const std::string& key, double* out,
           double min = -std::numeric_limits<double>::infinity(),
           double max = std::numeric_limits<double>::infinity());
  // A string restricted to a set of choices.
  void GetChoice(const std::string& key, std::string* out, const std::vector<std::string>& choices);

  // A nested mapping (absent -> an empty reader).
  ConfigReader Child(const std::string& key);
  // A sequence of mappings: calls read(reader_of_element, index) for each element.
  void ForEach(const std::string& key, const std::function<void(ConfigReader&, int)>& read);
  // The raw node of a key, marked as read (for free-form maps such as reward parameters).
  YAML::Node Raw(const std::string& key);
  // A key that no longer does anything but that older configs (and every checkpoint's
  // config) still hold: accepted and ignored, with `why` in the debug log.
  void Retired(const std::string& key, const std::string& why);

  // Throws for every key of this mapping that was present but never read. Readers made by
  // ForEach finish themselves; call Finish() on each Child.
  void Finish() const;

  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;

 private:
  std::string KeyPath(const std::string& key) const;
  YAML::Node Lookup(const std::string& key);

  const YamlDocument& doc_;
  YAML::Node node_;
  std::string path_;
  std::set<std::string> read_;
};

// Runs a struct's own validator; its ConfigError (path "<section>.<key>...") becomes r's
// ConfigFileError naming the file and the key that set the value.
template <typename F>
void Validated(const ConfigReader& r, F validate) {
  try {
    validate();
  } catch (const ConfigError& e) {
    const std::string prefix = r.path() + ".";
    std::string message = e.what();
    if (message.rfind(e.path() + ": ", 0) == 0) message = message.substr(e.path().size() + 2);
    if (e.path().rfind(prefix, 0) == 0) r.Fail(e.path().substr(prefix.size()), message);
    r.Fail("", e.what());
  }
}

}  // namespace hmloco::app
