#include "app/cli_checks.h"

#include <cmath>
#include <sstream>
#include <string>

namespace hmloco::app {
namespace {

std::string Number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// The value as a number, or the message saying it is not one.
bool Parse(const std::string& text, double* value, std::string* error) {
  try {
    size_t used = 0;
    *value = std::stod(text, &used);
    if (used == text.size() && std::isfinite(*value)) return true;
  } catch (const std::exception&) {
  }
  *error = "expected a number (got '" + text + "')";
  return false;
}

}  // namespace

CLI::Validator InRange(double min, double max) {
  const bool bounded = max < 1e300;
  const std::string description =
      bounded ? "in [" + Number(min) + ", " + Number(max) + "]" : ">= " + Number(min);
  return CLI::Validator(
      [min, max, bounded](std::string& text) -> std::string {
        double value = 0;
        std::string error;
        if (!Parse(text, &value, &error)) return error;
        if (value < min) return "must be at least " + Number(min) + " (got " + text + ")";
        if (bounded && value > max) return "must be at most " + Number(max) + " (got " + text + ")";
        return "";
      },
      description);
}

CLI::Validator Positive() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0;
        std::string error;
        if (!Parse(text, &value, &error)) return error;
        if (value <= 0) return "must be greater than 0 (got " + text + ")";
        return "";
      },
      "> 0");
}

}  // namespace hmloco::app
