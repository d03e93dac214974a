#include "envs/rewards/joint_selection.h"

#include <fnmatch.h>

#include <algorithm>

#include "envs/env_config.h"

namespace hmloco {
namespace {

std::string Trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t");
  return s.substr(begin, end - begin + 1);
}

bool Matches(const std::string& pattern, const std::string& name) {
  if (pattern.find_first_of("*?[") != std::string::npos) {
    return fnmatch(pattern.c_str(), name.c_str(), 0) == 0;
  }
  return name.find(pattern) != std::string::npos;
}

}  // namespace

std::vector<int> SelectJoints(const std::string& patterns,
                              const std::vector<std::string>& joint_names,
                              const std::string& path) {
  std::vector<bool> selected(joint_names.size(), false);
  int num_patterns = 0;
  size_t start = 0;
  while (start <= patterns.size()) {
    size_t comma = patterns.find(',', start);
    if (comma == std::string::npos) comma = patterns.size();
    const std::string pattern = Trim(patterns.substr(start, comma - start));
    start = comma + 1;
    if (pattern.empty()) {
      throw ConfigError(path, "empty joint pattern in '" + patterns + "'");
    }
    ++num_patterns;
    bool matched = false;
    for (size_t j = 0; j < joint_names.size(); ++j) {
      if (Matches(pattern, joint_names[j])) selected[j] = matched = true;
    }
    if (!matched) {
      std::string names;
      for (const std::string& n : joint_names) names += (names.empty() ? "" : ", ") + n;
      throw ConfigError(path, "pattern '" + pattern + "' matches no joint; joints: " + names);
    }
  }
  std::vector<int> indices;
  for (size_t j = 0; j < selected.size(); ++j) {
    if (selected[j]) indices.push_back(static_cast<int>(j));
  }
  return indices;
}

}  // namespace hmloco
