#include "app/config/yaml_document.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

namespace hmloco::app {
namespace fs = std::filesystem;

namespace {

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// yaml-cpp keeps both entries of a repeated key and a lookup returns the first: a typo'd copy of
// a section would silently lose to the original. Repeated keys are errors, with their line.
void RequireUniqueKeys(const YAML::Node& node, const std::string& path, const std::string& file) {
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) RequireUniqueKeys(item, path, file);
    return;
  }
  if (!node.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    const std::string child = Join(path, key);
    if (!seen.insert(key).second) {
      throw ConfigFileError(file + ": key '" + child + "' appears twice (again on line " +
                            std::to_string(kv.first.Mark().line + 1) + ")");
    }
    RequireUniqueKeys(kv.second, child, file);
  }
}

}  // namespace

YamlDocument YamlDocument::Load(const std::string& path) {
  YamlDocument doc;
  doc.main_file_ = path;
  std::vector<std::string> stack;
  doc.LoadInto(path, &stack);
  return doc;
}


YamlDocument YamlDocument::FromString(const std::string& text, const std::string& name) {
  YamlDocument doc;
  doc.main_file_ = name;
  try {
    const YAML::Node node = YAML::Load(text);
    RequireUniqueKeys(node, "", name);
    doc.Merge(doc.root_, node, "", name);
  } catch (const YAML::Exception& e) {
    throw ConfigFileError(name + ": " + e.what());
  }
  return doc;
}

void YamlDocument::LoadInto(const std::string& path, std::vector<std::string>* stack) {
  if (!fs::exists(path)) throw ConfigFileError(path + ": no such config file");
  if (fs::is_directory(path)) {
    throw ConfigFileError(path + ": is a directory, not a config file (e.g. " +
                          (fs::path(path) / "train/flat.yaml").string() + ")");
  }
  const std::string canonical = fs::canonical(path).string();
  if (std::find(stack->begin(), stack->end(), canonical) != stack->end()) {
    throw ConfigFileError(path + ": defaults form a cycle");
  }
  YAML::Node node;
  try {
    node = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigFileError(path + ": " + e.what());
  }
  if (node.IsNull()) return;
  if (!node.IsMap()) throw ConfigFileError(path + ": the top level must be a mapping");
  RequireUniqueKeys(node, "", path);
  stack->push_back(canonical);
  if (const YAML::Node defaults = node["defaults"]) {
    if (!defaults.IsSequence()) {
      throw ConfigFileError(path + ": defaults: must be a list of files");
    }
    for (const YAML::Node& entry : defaults) {
      const fs::path included = fs::path(path).parent_path() / entry.as<std::string>();
      LoadInto(included.lexically_normal().string(), stack);
    }
  }
  YAML::Node own(YAML::NodeType::Map);
  for (const auto& kv : node) {
    if (kv.first.as<std::string>() != "defaults") own[kv.first.as<std::string>()] = kv.second;
  }
  Merge(root_, own, "", path);
  stack->pop_back();
}

void YamlDocument::Merge(YAML::Node target, const YAML::Node& source, const std::string& path,
                         const std::string& origin) {
  for (const auto& kv : source) {
    const std::string key = kv.first.as<std::string>();
    const std::string child_path = Join(path, key);
    YAML::Node existing = target[key];
    if (kv.second.IsMap() && existing.IsMap()) {
      Merge(existing, kv.second, child_path, origin);
    } else {
      // Drop the origins of what is replaced, then record this one.
      for (auto it = origins_.lower_bound(child_path + ".");
           it != origins_.end() && it->first.rfind(child_path + ".", 0) == 0;) {
        it = origins_.erase(it);
      }
      if (kv.second.IsMap()) {
        // A new mapping is merged key by key into an empty one, so that every nested key
        // records this origin: a later file that merges into the mapping must not take over
        // the origin of the keys it does not set.
        target[key] = YAML::Node(YAML::NodeType::Map);
        Merge(target[key], kv.second, child_path, origin);
      } else {
        target[key] = YAML::Clone(kv.second);
      }
    }
    origins_[child_path] = origin;
  }
}

void YamlDocument::ApplyOverride(const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigFileError("--set " + assignment + ": expected dotted.key=value");
  }
  const std::string key = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw ConfigFileError("--set " + assignment + ": " + e.what());
  }
  // Build the nested map for the key and merge it like a file.
  YAML::Node patch(YAML::NodeType::Map);
  YAML::Node cursor = patch;
  std::stringstream parts(key);
  std::string part;
  std::vector<std::string> names;
  while (std::getline(parts, part, '.')) names.push_back(part);
  if (std::any_of(names.begin(), names.end(), [](const std::string& s) { return s.empty(); })) {
    throw ConfigFileError("--set " + assignment + ": empty component in the key");
  }
  for (size_t i = 0; i + 1 < names.size(); ++i) {
    cursor[names[i]] = YAML::Node(YAML::NodeType::Map);
    cursor.reset(cursor[names[i]]);  // rebind; operator= would overwrite the node's content
  }
  cursor[names.back()] = value;
  Merge(root_, patch, "", "--set " + assignment);
}

std::string YamlDocument::OriginOf(const std::string& path) const {
  std::string p = path;
  while (true) {
    // Sequence elements ("a.b[2].c") take the origin of the sequence.
    const size_t bracket = p.find('[');
    const std::string lookup = bracket == std::string::npos ? p : p.substr(0, bracket);
    auto it = origins_.find(lookup);
    if (it != origins_.end()) return it->second;
    const size_t dot = lookup.rfind('.');
    if (dot == std::string::npos) return main_file_;
    p = lookup.substr(0, dot);
  }
}

std::string YamlDocument::Dump() const {
  YAML::Emitter out;
  out << root_;
  return std::string(out.c_str()) + "\n";
}

}  // namespace hmloco::app
