// Reads one reward term's parameters from its RewardTermConfig with defaults and range checks,
// remembering which keys were asked for so that any other key is reported as unknown.
#pragma once

#include <string>
#include <vector>

#include "envs/env_config.h"

namespace hmloco {

class TermParams {
 public:
  explicit TermParams(const RewardTermConfig& config);

  // "rewards.<name>.<key>"
  std::string Path(const std::string& key) const;

  // Numeric parameter; throws if it was given as a string or is not finite.
  double Number(const std::string& key, double default_value);
  double PositiveNumber(const std::string& key, double default_value);     // > 0
  double NonNegativeNumber(const std::string& key, double default_value);  // >= 0
  // 0 or 1.
  bool Flag(const std::string& key, bool default_value);
  // String parameter; throws if it was given as a number.
  std::string String(const std::string& key, const std::string& default_value);
  bool Has(const std::string& key) const;

  // Call after reading every parameter: throws ConfigError("rewards.<name>.<key>", ...) for the
  // first key the term did not ask for.
  void CheckNoUnknown() const;

 private:
  void Declare(const std::string& key);

  const RewardTermConfig& config_;
  std::vector<std::string> known_;  // keys the term reads, in declaration order
};

}  // namespace hmloco
