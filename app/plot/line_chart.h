// Multi-panel line charts: a grid of panels, each with a title, axis labels, nice ticks, light
// grid lines, one or more series, a legend and optional EMA smoothing over the faded raw curve.
#pragma once

#include <string>
#include <vector>

#include "app/plot/canvas.h"

namespace hmloco::plot {

struct Series {
  std::string name;  // legend entry; the legend shows when a panel has two or more named series
  Color color = SeriesColor(0);
  std::vector<double> x, y;  // same length; points with a non-finite x or y are skipped
  // Optional error bars (e.g. 95 % intervals): both empty, or both of y's length.
  std::vector<double> lower, upper;
};

struct Panel {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  // EMA weight in [0, 1) (TensorBoard's "smoothing", debiased at the start): > 0 draws the raw
  // curve faded and the smoothed one on top; 0 draws the raw curve only.
  double smoothing = 0.0;
};

struct LineFigureOptions {
  std::string title;      // above the grid; empty: none
  int columns = 3;        // panels per row
  int panel_width = 620;  // pixels per panel
  int panel_height = 420;
  int text_scale = 2;  // integer scale of the 5 x 7 font (2: 14-pixel capitals)
};

// The figure with panels laid out row by row. A panel without any finite point says "no data".
Canvas RenderLineFigure(const std::vector<Panel>& panels, const LineFigureOptions& options = {});

// Draws one panel into the rectangle `area` of canvas.
void DrawPanel(Canvas& canvas, const Rect& area, const Panel& panel, int text_scale);

// The debiased exponential moving average of y with weight `smoothing`; non-finite values are
// skipped (their output is NaN) and do not reset the average.
std::vector<double> SmoothEma(const std::vector<double>& y, double smoothing);

// A smoothing weight that suits n points: 0 below 20 points, else a lag of 1.5 % of the curve
// (100 points: 0.6, 400: 0.86), at most 0.97.
double AutoSmoothing(size_t n);

}  // namespace hmloco::plot
