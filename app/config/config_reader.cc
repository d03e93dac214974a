#include "app/config/config_reader.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <sstream>

namespace hmloco::app {
namespace {

std::string Show(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

}  // namespace

ConfigReader::ConfigReader(const YamlDocument& doc, YAML::Node node, std::string path)
    : doc_(doc), node_(node), path_(std::move(path)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    throw ConfigFileError(doc_.OriginOf(path_) + ": " + path_ + ": expected a mapping, got " +
                          Show(node_));
  }
}

std::string ConfigReader::KeyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void ConfigReader::Fail(const std::string& key, const std::string& message) const {
  const std::string path = key.empty() ? path_ : KeyPath(key);
  throw ConfigFileError(doc_.OriginOf(path) + ": " + path + ": " + message);
}

bool ConfigReader::Has(const std::string& key) const {
  const YAML::Node& map = node_;
  return node_ && node_.IsMap() && map[key];
}

std::vector<std::string> ConfigReader::Keys() const {
  std::vector<std::string> keys;
  if (node_ && node_.IsMap()) {
    for (const auto& kv : node_) keys.push_back(kv.first.as<std::string>());
  }
  return keys;
}

YAML::Node ConfigReader::Lookup(const std::string& key) {
  read_.insert(key);
  if (!node_ || !node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node& map = node_;  // const lookup: never inserts the key
  return map[key];
}

void ConfigReader::Retired(const std::string& key, const std::string& why) {
  if (Lookup(key).IsDefined()) {
    spdlog::debug("{}: {} is retired and ignored ({})", doc_.OriginOf(KeyPath(key)), KeyPath(key),
                  why);
  }
}

void ConfigReader::Get(const std::string& key, bool* out) {
  const YAML::Node v = Lookup(key);
  if (!v) return;
  try {
    *out = v.as<bool>();
  } catch (const YAML::Exception&) {
    Fail(key, "expected true or false, got " + Show(v));
  }
}

void ConfigReader::Get(const std::string& key, std::string* out) {
  const YAML::Node v = Lookup(key);
  if (!v) return;
  if (!v.IsScalar()) Fail(key, "expected a string, got " + Show(v));
  *out = v.Scalar();
}

void ConfigReader::Get(const std::string& key, std::vector<std::string>* out) {
  const YAML::Node v = Lookup(key);
  if (!v) return;
  if (!v.IsSequence()) Fail(key, "expected a list of strings, got " + Show(v));
  out->clear();
  for (const YAML::Node& e : v) {
    if (!e.IsScalar()) Fail(key, "expected a list of strings, got " + Show(v));
    out->push_back(e.Scalar());
  }
}

void ConfigReader::Get(const std::string& key, std::vector<int>* out) {
  const YAML::Node v = Lookup(key);
  if (!v) return;
  if (!v.IsSequence()) Fail(key, "expected a list of integers, got " + Show(v));
  out->clear();
  for (const YAML::Node& e : v) {
    try {
      out->push_back(e.as<int>());
    } catch (const YAML::Exception&) {
      Fail(key, "expected a list of integers, got " + Show(v));
    }
  }
}

void ConfigReader::Get(const std::string& key, int* out, int min, int max) {
  const YAML::Node v = Lookup(key);
  if (!v) return;
  int value = 0;
  try {
    value = v.as<int>();
  } catch (const YAML::Exception&) {
    Fail(key, "expected an integer, got " + Show(v));
  }
  if (value < min || value > max) {
    Fail(key, "value " + Show(v) + " out of range [" + std::to_string(min) + ", " +
                  std::to_string(max) + "]");
  }
  *out = value;
}

void ConfigReader::Get(const std::string& key, unsigned* out) {
  int value = static_cast<int>(*out);
  Get(key, &value, 0);
  *out = static_cast<unsigned>(value);
}

void ConfigReader::Get(const std::string& key, double* out, double min, double max) {
  const YAML::Node v = Lookup(key);
  if (!v) return;
  double value = 0;
  try {
    value = v.as<double>();
  } catch (const YAML::Exception&) {
    Fail(key, "expected a number, got " + Show(v));
  }
  if (!(value >= min && value <= max)) {
    std::ostringstream range;
    range << "[" << min << ", " << max << "]";
    Fail(key, "value " + Show(v) + " out of range " + range.str());
  }
  *out = value;
}

void ConfigReader::GetChoice(const std::string& key, std::string* out,
                             const std::vector<std::string>& choices) {
  std::string value = *out;
  Get(key, &value);
  if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
    Fail(key, "'" + value + "' is not one of: " + list);
  }
  *out = value;
}

ConfigReader ConfigReader::Child(const std::string& key) {
  return ConfigReader(doc_, Lookup(key), KeyPath(key));
}

void ConfigReader::ForEach(const std::string& key,
                           const std::function<void(ConfigReader&, int)>& read) {
  const YAML::Node v = Lookup(key);
  if (!v) return;
  if (!v.IsSequence()) Fail(key, "expected a list, got " + Show(v));
  for (size_t i = 0; i < v.size(); ++i) {
    ConfigReader element(doc_, v[i], KeyPath(key) + "[" + std::to_string(i) + "]");
    read(element, static_cast<int>(i));
    element.Finish();
  }
}

YAML::Node ConfigReader::Raw(const std::string& key) { return Lookup(key); }

void ConfigReader::Finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (!read_.count(key)) Fail(key, "unknown key (value " + Show(kv.second) + ")");
  }
}

}  // namespace hmloco::app
