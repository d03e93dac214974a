// Range checks for command-line numbers with messages people read ("--episodes: must be at
// least 1 (got 0)"), instead of CLI11's PositiveNumber / Range ("Value 0 not in range 0.000000
// to 1797693134862315708145..."). The upper bounds keep sizes that would exhaust memory (or
// run for days) out, named.
#pragma once

#include <CLI/CLI.hpp>

namespace hmloco::app {

// A number in [min, max]; `max` defaults to no bound.
CLI::Validator InRange(double min, double max = 1e300);
// A number > 0 (durations, rates).
CLI::Validator Positive();

}  // namespace hmloco::app
