// Axis ticks on "nice" values (1, 2 or 5 times a power of ten) and their compact labels.
#pragma once

#include <string>
#include <vector>

namespace hmloco::plot {

struct Ticks {
  double lo = 0.0, hi = 1.0;   // the range the ticks were chosen for (widened when degenerate)
  double step = 0.2;           // 1, 2 or 5 x 10^k
  std::vector<double> values;  // multiples of step inside [lo, hi], ascending
};

// Ticks for the range [lo, hi] (either order): the smallest nice step that gives at most
// max_ticks ticks inside it. A constant range v..v widens to v -/+ max(|v| / 10, 1e-12) (0: -1..1);
// non-finite ends give 0..1.
Ticks NiceTicks(double lo, double hi, int max_ticks = 6);

// Compact label of a tick value for ticks spaced step apart: "0", "0.25", "1.2k", "20M",
// "3e-4", "-2.5e-4". Enough decimals to tell neighbouring ticks apart, trailing zeros dropped.
// The style (plain, k/M/G suffix, scientific) follows axis_max_abs, the largest |tick| of the
// axis, so that one axis uses one style; 0 means: follow |value|.
std::string FormatTick(double value, double step, double axis_max_abs = 0.0);
// The labels of all ticks of one axis.
std::vector<std::string> FormatTicks(const Ticks& ticks);

// Compact label of a single value (legends, colorbar ends): three significant digits.
std::string FormatValue(double value);

}  // namespace hmloco::plot
