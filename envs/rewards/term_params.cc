#include "envs/rewards/term_params.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hmloco {
namespace {

std::string FormatNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

TermParams::TermParams(const RewardTermConfig& config) : config_(config) {}

std::string TermParams::Path(const std::string& key) const {
  return "rewards." + config_.name + "." + key;
}

void TermParams::Declare(const std::string& key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
}

bool TermParams::Has(const std::string& key) const {
  return config_.params.count(key) > 0 || config_.string_params.count(key) > 0;
}

double TermParams::Number(const std::string& key, double default_value) {
  Declare(key);
  if (auto s = config_.string_params.find(key); s != config_.string_params.end()) {
    throw ConfigError(Path(key), "expected a number, got '" + s->second + "'");
  }
  auto it = config_.params.find(key);
  if (it == config_.params.end()) return default_value;
  if (!std::isfinite(it->second)) {
    throw ConfigError(Path(key), "expected a finite number, got " + FormatNumber(it->second));
  }
  return it->second;
}

double TermParams::PositiveNumber(const std::string& key, double default_value) {
  const double value = Number(key, default_value);
  if (!(value > 0.0)) throw ConfigError(Path(key), "must be > 0, got " + FormatNumber(value));
  return value;
}

double TermParams::NonNegativeNumber(const std::string& key, double default_value) {
  const double value = Number(key, default_value);
  if (!(value >= 0.0)) throw ConfigError(Path(key), "must be >= 0, got " + FormatNumber(value));
  return value;
}

bool TermParams::Flag(const std::string& key, bool default_value) {
  const double value = Number(key, default_value ? 1.0 : 0.0);
  if (value != 0.0 && value != 1.0) {
    throw ConfigError(Path(key), "must be 0 or 1, got " + FormatNumber(value));
  }
  return value == 1.0;
}

std::string TermParams::String(const std::string& key, const std::string& default_value) {
  Declare(key);
  if (auto n = config_.params.find(key); n != config_.params.end()) {
    throw ConfigError(Path(key), "expected a string, got " + FormatNumber(n->second));
  }
  auto it = config_.string_params.find(key);
  return it == config_.string_params.end() ? default_value : it->second;
}

void TermParams::CheckNoUnknown() const {
  auto check = [this](const std::string& key) {
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) return;
    std::string known;
    for (const std::string& k : known_) known += (known.empty() ? "" : ", ") + k;
    throw ConfigError(Path(key),
                      "unknown parameter of reward term '" + config_.name + "'; " +
                          (known.empty() ? "it takes no parameters" : "known: " + known));
  };
  for (const auto& [key, value] : config_.params) check(key);
  for (const auto& [key, value] : config_.string_params) check(key);
}

}  // namespace hmloco
