// Colormaps: evenly spaced colour stops with linear interpolation between them.
#pragma once

#include <vector>

#include "app/plot/color.h"

namespace hmloco::plot {

class Colormap {
 public:
  // stops[0] is the colour of 0, stops.back() of 1; at least two stops.
  explicit Colormap(std::vector<Color> stops);

  // Colour of t in [0, 1] (clamped); NaN gives kNanColor.
  Color At(double t) const;
  // Colour of v on the range [vmin, vmax] (vmin == vmax maps everything to the middle).
  Color Map(double v, double vmin, double vmax) const;

  static const Colormap& Viridis();    // perceptually uniform, dark blue -> yellow
  static const Colormap& Magma();      // black -> purple -> light yellow, for errors
  static const Colormap& Diverging();  // blue -> white -> red, for signed values around 0
  static const Colormap& Gray();       // black -> white, for masks

 private:
  std::vector<Color> stops_;
};

}  // namespace hmloco::plot
