#include "app/sweep/sweep_spec.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>

#include "app/config/app_config.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

// A value as one-line YAML, the form --set parses back.
std::string Flow(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

// "a.b=0.07,c=[x]" -> safe for a directory name.
std::string Sanitize(const std::string& text) {
  std::string s;
  for (char c : text) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '=' ||
                    c == '-' || c == '_' || c == ',';
    s += ok ? c : '_';
  }
  return s;
}

[[noreturn]] void Fail(const std::string& file, const std::string& key, const std::string& msg) {
  throw ConfigFileError(file + ": " + key + ": " + msg);
}

std::string ResolvePath(const std::string& file, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) Fail(file, key, "expected a path");
  const fs::path p = fs::path(file).parent_path() / node.as<std::string>();
  if (!fs::exists(p)) Fail(file, key, "no such file " + p.lexically_normal().string());
  return p.lexically_normal().string();
}

// Flattens a map of dotted or nested keys into overrides.
void Flatten(const YAML::Node& node, const std::string& prefix, std::vector<Override>* out) {
  for (const auto& kv : node) {
    const std::string key = prefix.empty() ? kv.first.as<std::string>()
                                           : prefix + "." + kv.first.as<std::string>();
    if (kv.second.IsMap()) {
      Flatten(kv.second, key, out);
    } else {
      out->push_back({key, Flow(kv.second)});
    }
  }
}

void CheckKnown(const YAML::Node& node, const std::string& file, const std::string& where,
                const std::set<std::string>& known) {
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (!known.count(key)) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      Fail(file, where.empty() ? key : where + "." + key, "unknown key; known: " + list);
    }
  }
}

}  // namespace

SweepSpec LoadSweepSpec(const std::string& path) {
  if (!fs::exists(path)) throw ConfigFileError(path + ": no such sweep file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigFileError(path + ": " + e.what());
  }
  if (!root.IsMap()) throw ConfigFileError(path + ": the top level must be a mapping");
  CheckKnown(root, path, "",
             {"base", "init_from", "init_zero", "budget", "seeds", "grid", "variants", "set", "eval"});
  SweepSpec spec;
  spec.file = path;
  if (!root["base"]) Fail(path, "base", "the base train config is required");
  spec.base = ResolvePath(path, root["base"], "base");
  if (root["init_from"]) spec.init_from = ResolvePath(path, root["init_from"], "init_from");
  try {
    if (const YAML::Node z = root["init_zero"]) {
      if (!z.IsSequence() || z.size() == 0) Fail(path, "init_zero", "expected a non-empty list");
      if (spec.init_from.empty()) Fail(path, "init_zero", "applies to init_from, which is not set");
      spec.init_zero = z.as<std::vector<std::string>>();
    }
    if (const YAML::Node b = root["budget"]) {
      CheckKnown(b, path, "budget", {"iterations", "wall_clock_s"});
      if (b["iterations"]) spec.iterations = b["iterations"].as<int>();
      if (b["wall_clock_s"]) spec.wall_clock_s = b["wall_clock_s"].as<double>();
      if (spec.iterations < 0 || spec.wall_clock_s < 0) {
        Fail(path, "budget", "iterations and wall_clock_s must be >= 0");
      }
    }
    if (const YAML::Node s = root["seeds"]) {
      if (!s.IsSequence() || s.size() == 0) Fail(path, "seeds", "expected a non-empty list");
      spec.seeds = s.as<std::vector<int>>();
    }
    if (const YAML::Node e = root["eval"]) {
      CheckKnown(e, path, "eval", {"episodes", "suite"});
      if (e["episodes"]) spec.eval_episodes = e["episodes"].as<int>();
      if (spec.eval_episodes < 1) Fail(path, "eval.episodes", "must be >= 1");
      for (const auto& kv : e["suite"]) {
        SuiteEntry entry{kv.first.as<std::string>(), {}};
        if (!kv.second.IsMap()) Fail(path, "eval.suite." + entry.name, "expected a mapping");
        Flatten(kv.second, "", &entry.overrides);
        spec.suite.push_back(entry);
      }
    }
  } catch (const YAML::Exception& e) {
    throw ConfigFileError(path + ": " + e.what());
  }
  if (spec.suite.empty()) spec.suite.push_back({"config", {}});  // the config's own terrain
  if (const YAML::Node s = root["set"]) Flatten(s, "", &spec.fixed);

  // Variants: the grid's Cartesian product, then the explicit list.
  std::vector<std::vector<Override>> variants;
  if (const YAML::Node g = root["grid"]) {
    if (!g.IsMap()) Fail(path, "grid", "expected a mapping of key: [values]");
    variants.push_back({});
    for (const auto& kv : g) {
      const std::string key = kv.first.as<std::string>();
      if (!kv.second.IsSequence()) Fail(path, "grid." + key, "expected a list of values");
      if (kv.second.size() == 0) Fail(path, "grid." + key, "the list of values is empty");
      spec.grid_keys.push_back(key);
      std::vector<std::vector<Override>> next;
      for (const auto& partial : variants) {
        for (const YAML::Node& value : kv.second) {
          auto v = partial;
          v.push_back({key, Flow(value)});
          next.push_back(v);
        }
      }
      variants = next;
    }
  }
  if (const YAML::Node list = root["variants"]) {
    if (!list.IsSequence() || list.size() == 0) {
      Fail(path, "variants", "expected a non-empty list of override maps");
    }
    for (const YAML::Node& v : list) {
      if (!v.IsMap()) Fail(path, "variants", "each variant is a mapping of key: value");
      std::vector<Override> overrides;
      Flatten(v, "", &overrides);
      variants.push_back(overrides);
    }
  }
  if (variants.empty()) variants.push_back({});  // seeds of the base config alone
  std::set<std::string> names;
  for (const auto& overrides : variants) {
    std::string variant;
    for (const auto& [key, value] : overrides) variant += (variant.empty() ? "" : ",") + key + "=" + value;
    if (variant.empty()) variant = "base";
    variant = Sanitize(variant);
    for (int seed : spec.seeds) {
      SweepRun run{variant + "-seed" + std::to_string(seed), variant, overrides, seed};
      if (!names.insert(run.name).second) Fail(path, "variants", "run " + run.name + " twice");
      spec.runs.push_back(run);
    }
  }
  return spec;
}

std::vector<std::string> TrainOverrides(const SweepSpec& spec, const SweepRun& run) {
  std::vector<std::string> sets;
  for (const auto& [key, value] : spec.fixed) sets.push_back(key + "=" + value);
  for (const auto& [key, value] : run.overrides) sets.push_back(key + "=" + value);
  sets.push_back("runner.seed=" + std::to_string(run.seed));
  if (spec.iterations > 0) sets.push_back("ppo.max_iterations=" + std::to_string(spec.iterations));
  if (spec.wall_clock_s > 0) {
    sets.push_back("runner.max_wall_clock_s=" + std::to_string(spec.wall_clock_s));
  }
  return sets;
}

void ValidateSweep(const SweepSpec& spec) {
  for (const SweepRun& run : spec.runs) {
    std::vector<std::string> sets = TrainOverrides(spec, run);
    try {
      LoadAppConfig(spec.base, sets);
    } catch (const ConfigFileError& e) {
      throw ConfigFileError(spec.file + ": run " + run.name + ": " + e.what());
    }
    for (const SuiteEntry& entry : spec.suite) {
      std::vector<std::string> eval_sets = sets;
      for (const auto& [key, value] : entry.overrides) eval_sets.push_back(key + "=" + value);
      try {
        LoadAppConfig(spec.base, eval_sets);
      } catch (const ConfigFileError& e) {
        throw ConfigFileError(spec.file + ": eval.suite." + entry.name + ": " + e.what());
      }
    }
  }
}

}  // namespace hmloco::app
