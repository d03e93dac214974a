#include "app/plot/ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace hmloco::plot {
namespace {

// "1.50" -> "1.5", "2.0" -> "2", "10" stays.
std::string StripZeros(std::string s) {
  if (s.find('.') == std::string::npos) return s;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

std::string Fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", std::clamp(decimals, 0, 15), v);
  return StripZeros(buf);
}

// Decimals that resolve multiples of step (0.2 -> 1, 0.05 -> 2, 5 -> 0).
int DecimalsFor(double step) {
  return std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
}

}  // namespace

Ticks NiceTicks(double lo, double hi, int max_ticks) {
  max_ticks = std::max(max_ticks, 2);
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0.0, hi = 1.0;
  if (hi < lo) std::swap(lo, hi);
  const double magnitude = std::max(std::abs(lo), std::abs(hi));
  if (hi - lo <= 1e-12 * magnitude || hi == lo) {
    const double pad = magnitude == 0.0 ? 1.0 : std::max(magnitude / 10.0, 1e-12);
    const double mid = 0.5 * (lo + hi);
    lo = mid - pad;
    hi = mid + pad;
  }
  Ticks ticks;
  ticks.lo = lo;
  ticks.hi = hi;
  const double span = hi - lo;
  // Start one decade below the step that would give max_ticks intervals, walk 1-2-5 upwards.
  double decade = std::pow(10.0, std::floor(std::log10(span / max_ticks)) - 1.0);
  for (int guard = 0; guard < 64; ++guard) {
    bool found = false;
    for (double mantissa : {1.0, 2.0, 5.0}) {
      const double step = mantissa * decade;
      const double first = std::ceil(lo / step - 1e-9);
      const double last = std::floor(hi / step + 1e-9);
      if (last - first + 1.0 <= max_ticks) {
        ticks.step = step;
        ticks.values.clear();
        for (double k = first; k <= last; k += 1.0) {
          const double v = k * step;
          ticks.values.push_back(std::abs(v) < 1e-9 * step ? 0.0 : v);
        }
        found = true;
        break;
      }
    }
    if (found) break;
    decade *= 10.0;
  }
  return ticks;
}

std::string FormatTick(double value, double step, double axis_max_abs) {
  step = std::abs(step);
  if (!std::isfinite(value)) return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
  if (!(step > 0.0) || !std::isfinite(step)) return FormatValue(value);
  const double a = std::abs(value);
  if (a < 1e-6 * step) return "0";
  const double style_abs = std::isfinite(axis_max_abs) && axis_max_abs > 0.0 ? axis_max_abs : a;
  if (style_abs >= 1e15 || (style_abs < 1e-2 && step < 1e-3)) {
    // Scientific with the exponent of the value and the mantissa resolved to the step.
    const int exponent = static_cast<int>(std::floor(std::log10(a) + 1e-9));
    const int decimals =
        std::max(0, exponent - static_cast<int>(std::floor(std::log10(step) + 1e-9)));
    return Fixed(value / std::pow(10.0, exponent), std::min(decimals, 3)) + "e" +
           std::to_string(exponent);
  }
  if (style_abs >= 1e3) {
    static constexpr std::pair<double, const char*> kUnits[] = {
        {1e12, "T"}, {1e9, "G"}, {1e6, "M"}, {1e3, "k"}};
    for (const auto& [unit, suffix] : kUnits) {
      if (style_abs >= unit) return Fixed(value / unit, DecimalsFor(step / unit)) + suffix;
    }
  }
  return Fixed(value, DecimalsFor(step));
}

std::vector<std::string> FormatTicks(const Ticks& ticks) {
  double max_abs = 0.0;
  for (double v : ticks.values) max_abs = std::max(max_abs, std::abs(v));
  std::vector<std::string> labels;
  for (double v : ticks.values) labels.push_back(FormatTick(v, ticks.step, max_abs));
  return labels;
}

std::string FormatValue(double value) {
  if (!std::isfinite(value)) return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
  if (value == 0.0) return "0";
  const double a = std::abs(value);
  const int exponent = static_cast<int>(std::floor(std::log10(a) + 1e-9));
  // Three significant digits expressed as a step at the third digit.
  return FormatTick(value, std::pow(10.0, exponent - 2));
}

}  // namespace hmloco::plot
