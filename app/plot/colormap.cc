#include "app/plot/colormap.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace hmloco::plot {

Colormap::Colormap(std::vector<Color> stops) : stops_(std::move(stops)) {
  if (stops_.size() < 2) throw std::invalid_argument("Colormap: needs at least two stops");
}

Color Colormap::At(double t) const {
  if (std::isnan(t)) return kNanColor;
  t = std::clamp(t, 0.0, 1.0) * static_cast<double>(stops_.size() - 1);
  const size_t i = std::min(static_cast<size_t>(t), stops_.size() - 2);
  return Lerp(stops_[i], stops_[i + 1], t - static_cast<double>(i));
}

Color Colormap::Map(double v, double vmin, double vmax) const {
  if (!std::isfinite(v)) return kNanColor;
  if (!(vmax > vmin)) return At(0.5);
  return At((v - vmin) / (vmax - vmin));
}

// Stops sampled from matplotlib's viridis and magma at 0, 0.1, ..., 1.
const Colormap& Colormap::Viridis() {
  static const Colormap map({{68, 1, 84},
                             {72, 36, 117},
                             {65, 68, 135},
                             {53, 95, 141},
                             {42, 120, 142},
                             {33, 145, 140},
                             {34, 168, 132},
                             {68, 191, 112},
                             {122, 209, 81},
                             {189, 223, 38},
                             {253, 231, 37}});
  return map;
}

const Colormap& Colormap::Magma() {
  static const Colormap map({{0, 0, 4},
                             {20, 14, 54},
                             {59, 15, 112},
                             {100, 26, 128},
                             {140, 41, 129},
                             {183, 55, 121},
                             {222, 73, 104},
                             {247, 112, 92},
                             {254, 159, 109},
                             {254, 207, 146},
                             {252, 253, 191}});
  return map;
}

// ColorBrewer RdBu, reversed so that negative is blue.
const Colormap& Colormap::Diverging() {
  static const Colormap map({{5, 48, 97},
                             {33, 102, 172},
                             {67, 147, 195},
                             {146, 197, 222},
                             {209, 229, 240},
                             {247, 247, 247},
                             {253, 219, 199},
                             {244, 165, 130},
                             {214, 96, 77},
                             {178, 24, 43},
                             {103, 0, 31}});
  return map;
}

const Colormap& Colormap::Gray() {
  static const Colormap map({{0, 0, 0}, {255, 255, 255}});
  return map;
}

}  // namespace hmloco::plot
