#include "app/format.h"

#include <cmath>
#include <cstdio>

namespace hmloco::app {

std::string FormatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--";
  const long t = std::lround(seconds);
  char text[32];
  if (t >= 3600) {
    std::snprintf(text, sizeof(text), "%ldh%02ldm", t / 3600, (t / 60) % 60);
  } else {
    std::snprintf(text, sizeof(text), "%ldm%02lds", t / 60, t % 60);
  }
  return text;
}

std::string FormatCount(double n) {
  char text[32];
  if (n >= 1e6) {
    std::snprintf(text, sizeof(text), "%.2fM", n / 1e6);
  } else if (n >= 1e3) {
    std::snprintf(text, sizeof(text), "%.1fk", n / 1e3);
  } else {
    std::snprintf(text, sizeof(text), "%.0f", n);
  }
  return text;
}

}  // namespace hmloco::app
