// How the command line prints durations and counts (progress lines, ETAs).
#pragma once

#include <string>

namespace hmloco::app {

// "1m05s" / "2h03m" (rounded to the second); "--" for a negative or non-finite time.
std::string FormatDuration(double seconds);
// "950", "12.3k", "4.56M".
std::string FormatCount(double n);

}  // namespace hmloco::app
