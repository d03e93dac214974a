#include "app/plot/line_chart.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "app/plot/font.h"
#include "app/plot/ticks.h"

namespace hmloco::plot {
namespace {

constexpr Color kFrameColor{200, 200, 200};
constexpr Color kMutedText{120, 120, 120};

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  bool empty() const { return !(lo <= hi); }
  void Add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

// Title text drawn twice, one pixel apart, for a bold look at scale >= 2.
void DrawBold(Canvas& canvas, int x, int y, const std::string& text, Color c, int scale, HAlign h) {
  canvas.DrawText(x, y, text, c, scale, h, VAlign::kTop);
  if (scale >= 2) canvas.DrawText(x + 1, y, text, c, scale, h, VAlign::kTop);
}

// Pads a data range by `fraction` of its span on both sides (the ticks' widening for constants).
Range Padded(Range r, double fraction) {
  const Ticks widened = NiceTicks(r.lo, r.hi, 2);
  const double span = widened.hi - widened.lo;
  if (r.hi - r.lo < span) return {widened.lo, widened.hi};  // constant: already widened
  return {r.lo - fraction * span, r.hi + fraction * span};
}

struct Legend {
  std::vector<const Series*> entries;
  int width = 0, height = 0;
};

}  // namespace

std::vector<double> SmoothEma(const std::vector<double>& y, double smoothing) {
  std::vector<double> out(y.size(), std::numeric_limits<double>::quiet_NaN());
  const double w = std::clamp(smoothing, 0.0, 0.9999);
  double average = 0.0, weight_power = 1.0;
  for (size_t i = 0; i < y.size(); ++i) {
    if (!std::isfinite(y[i])) continue;
    average = w * average + (1.0 - w) * y[i];
    weight_power *= w;
    out[i] = average / (1.0 - weight_power);
  }
  return out;
}

double AutoSmoothing(size_t n) {
  if (n < 20) return 0.0;
  // The EMA lags by w / (1 - w) points: keep that at 1.5 % of the curve.
  const double lag = 0.015 * static_cast<double>(n);
  return std::min(lag / (1.0 + lag), 0.97);
}

void DrawPanel(Canvas& canvas, const Rect& area, const Panel& panel, int text_scale) {
  const int s = std::max(text_scale, 1);
  const int text_h = Canvas::TextHeight(s);
  const int line_h = kLineHeight * s;

  // Data ranges over the finite points.
  Range xr, yr;
  size_t finite_points = 0;
  for (const Series& series : panel.series) {
    const size_t n = std::min(series.x.size(), series.y.size());
    const bool bars = series.lower.size() == n && series.upper.size() == n;
    for (size_t i = 0; i < n; ++i) {
      if (!std::isfinite(series.x[i]) || !std::isfinite(series.y[i])) continue;
      xr.Add(series.x[i]);
      yr.Add(series.y[i]);
      if (bars && std::isfinite(series.lower[i]) && std::isfinite(series.upper[i])) {
        yr.Add(series.lower[i]);
        yr.Add(series.upper[i]);
      }
      ++finite_points;
    }
  }
  const bool has_data = finite_points > 0;
  if (!has_data) xr = {0.0, 1.0}, yr = {0.0, 1.0};
  xr = Padded(xr, 0.01);
  yr = Padded(yr, 0.06);

  // Layout: title on top, y label and tick labels on the left, x tick labels and label below.
  const int title_y = area.y + 4 * s;
  const int plot_top = title_y + text_h + 7 * s;
  const int x_label_y = area.bottom() - 10 * s - text_h;
  const int plot_bottom =
      (panel.x_label.empty() ? area.bottom() - 10 * s : x_label_y - 5 * s) - text_h - 5 * s;
  const int plot_h = std::max(plot_bottom - plot_top, 10);
  const Ticks yt = NiceTicks(yr.lo, yr.hi, std::clamp(plot_h / (22 * s), 2, 8));
  const std::vector<std::string> y_labels = FormatTicks(yt);
  int y_label_w = 0;
  for (const std::string& l : y_labels) y_label_w = std::max(y_label_w, Canvas::TextWidth(l, s));
  const int y_title_x = area.x + 5 * s + text_h / 2;
  const int plot_left =
      area.x + 5 * s + (panel.y_label.empty() ? 0 : text_h + 6 * s) + y_label_w + 7 * s;
  const int plot_right = area.right() - 14 * s;
  const Rect plot{plot_left, plot_top, std::max(plot_right - plot_left, 10), plot_h};
  const Ticks xt = NiceTicks(xr.lo, xr.hi, std::clamp(plot.w / (42 * s), 2, 8));
  const std::vector<std::string> x_labels = FormatTicks(xt);

  auto to_px = [&](double x) { return plot.x + (x - xr.lo) / (xr.hi - xr.lo) * (plot.w - 1); };
  auto to_py = [&](double y) {
    return plot.y + (1.0 - (y - yr.lo) / (yr.hi - yr.lo)) * (plot.h - 1);
  };

  // Title centred over the plot; the latest value of a single-series panel at the right end of
  // the title row, shifting the title left when they would touch and left out when both do not
  // fit.
  std::string last_label;
  if (panel.series.size() == 1) {
    const Series& series = panel.series[0];
    for (size_t i = std::min(series.x.size(), series.y.size()); i-- > 0;) {
      if (std::isfinite(series.x[i]) && std::isfinite(series.y[i])) {
        last_label = "last " + FormatValue(series.y[i]);
        break;
      }
    }
  }
  const std::string title = Canvas::FitText(panel.title, s, plot.w);
  const int title_w = Canvas::TextWidth(title, s) + 1;
  int title_x = plot.x + plot.w / 2 - title_w / 2;
  if (!last_label.empty()) {
    const int last_x = plot.right() - Canvas::TextWidth(last_label, s);
    const int gap = 6 * s;
    if (title_x + title_w + gap > last_x) title_x = std::max(plot.x, last_x - gap - title_w);
    if (title_x + title_w + gap <= last_x) {
      canvas.DrawText(plot.right(), title_y, last_label, kMutedText, s, HAlign::kRight);
    }
  }
  DrawBold(canvas, title_x, title_y, title, kTextColor, s, HAlign::kLeft);
  if (!panel.x_label.empty()) {
    canvas.DrawText(plot.x + plot.w / 2, x_label_y, panel.x_label, kTextColor, s, HAlign::kCenter);
  }
  if (!panel.y_label.empty()) {
    canvas.DrawTextVertical(y_title_x, plot.y + plot.h / 2,
                            Canvas::FitText(panel.y_label, s, plot.h), kTextColor, s);
  }

  // Grid, frame, ticks.
  for (size_t i = 0; i < yt.values.size(); ++i) {
    const int y = static_cast<int>(std::lround(to_py(yt.values[i])));
    canvas.FillRect({plot.x, y, plot.w, 1}, kGridColor);
    canvas.FillRect({plot.x - 4 * s / 2 - 2, y, 4 * s / 2 + 2, 1}, kAxisColor);
    canvas.DrawText(plot.x - 6 * s, y, y_labels[i], kAxisColor, s, HAlign::kRight, VAlign::kMiddle);
  }
  for (size_t i = 0; i < xt.values.size(); ++i) {
    const int x = static_cast<int>(std::lround(to_px(xt.values[i])));
    canvas.FillRect({x, plot.y, 1, plot.h}, kGridColor);
    canvas.FillRect({x, plot.bottom(), 1, 4 * s / 2 + 2}, kAxisColor);
    canvas.DrawText(x, plot.bottom() + 5 * s, x_labels[i], kAxisColor, s, HAlign::kCenter);
  }
  canvas.DrawRect(plot, kFrameColor);
  canvas.FillRect({plot.x, plot.y, 1, plot.h}, kAxisColor);
  canvas.FillRect({plot.x, plot.bottom() - 1, plot.w, 1}, kAxisColor);

  if (!has_data) {
    canvas.DrawText(plot.x + plot.w / 2, plot.y + plot.h / 2, "no data", kMutedText, s,
                    HAlign::kCenter, VAlign::kMiddle);
    return;
  }

  // Series: raw (faded when smoothed), then the smoothed curve on top.
  const double line_w = 1.2 + 0.5 * s;
  std::vector<Point> points;
  Legend legend;
  for (const Series& series : panel.series) {
    const size_t n = std::min(series.x.size(), series.y.size());
    std::vector<double> y(series.y.begin(), series.y.begin() + n);
    size_t finite = 0;
    for (size_t i = 0; i < n; ++i) finite += std::isfinite(series.x[i]) && std::isfinite(y[i]);
    if (!series.name.empty()) legend.entries.push_back(&series);
    if (finite == 0) continue;
    auto draw = [&](const std::vector<double>& values, const Stroke& stroke) {
      points.clear();
      for (size_t i = 0; i < n; ++i) {
        if (!std::isfinite(series.x[i]) || !std::isfinite(values[i])) continue;  // skip, no break
        points.push_back({to_px(series.x[i]), to_py(values[i])});
      }
      if (points.size() == 1) {
        canvas.DrawMarker(points[0], Marker::kCircle, 3.0 * s + 2.0, stroke.color);
      } else {
        canvas.DrawPolyline(points, stroke);
      }
    };
    // Error bars under the curve: a vertical line with caps per point.
    if (series.lower.size() == n && series.upper.size() == n) {
      const double cap = 3.0 * s;
      for (size_t i = 0; i < n; ++i) {
        if (!std::isfinite(series.x[i]) || !std::isfinite(series.lower[i]) ||
            !std::isfinite(series.upper[i])) {
          continue;
        }
        const double px = to_px(series.x[i]);
        const double lo = to_py(series.lower[i]), hi = to_py(series.upper[i]);
        const Stroke bar{series.color, std::max(1.0, line_w * 0.6), 1.0, /*antialias=*/false};
        canvas.DrawLine({px, lo}, {px, hi}, bar);
        canvas.DrawLine({px - cap, lo}, {px + cap, lo}, bar);
        canvas.DrawLine({px - cap, hi}, {px + cap, hi}, bar);
      }
    }
    if (panel.smoothing > 0.0 && finite > 2) {
      draw(y, {series.color, std::max(1.0, line_w * 0.7), 0.28});
      draw(SmoothEma(y, panel.smoothing), {series.color, line_w});
    } else {
      draw(y, {series.color, line_w});
    }
  }

  // Legend in the plot corner that covers the fewest data points.
  if (legend.entries.size() >= 2) {
    const int sample_w = 12 * s, pad = 4 * s;
    for (const Series* e : legend.entries) {
      legend.width = std::max(legend.width, Canvas::TextWidth(e->name, s));
    }
    legend.width += sample_w + 4 * s + 2 * pad;
    legend.height = static_cast<int>(legend.entries.size()) * line_h + 2 * pad - 2 * s;
    const int margin = 4 * s;
    // Candidate places: the corners first, then the edge middles and the centre.
    const int xs[3] = {plot.right() - margin - legend.width, plot.x + margin,
                       plot.x + (plot.w - legend.width) / 2};
    const int ys[3] = {plot.y + margin, plot.bottom() - margin - legend.height,
                       plot.y + (plot.h - legend.height) / 2};
    const int order[9][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {0, 2},
                             {1, 2}, {2, 0}, {2, 1}, {2, 2}};
    Rect best_box;
    size_t best_count = std::numeric_limits<size_t>::max();
    for (const auto& [ix, iy] : order) {
      const Rect box{xs[ix], ys[iy], legend.width, legend.height};
      size_t count = 0;
      for (const Series& series : panel.series) {
        const size_t n = std::min(series.x.size(), series.y.size());
        for (size_t i = 0; i < n; ++i) {
          if (!std::isfinite(series.x[i]) || !std::isfinite(series.y[i])) continue;
          const double px = to_px(series.x[i]), py = to_py(series.y[i]);
          count +=
              px >= box.x - 2 && px <= box.right() + 2 && py >= box.y - 2 && py <= box.bottom() + 2;
        }
      }
      if (count < best_count) best_count = count, best_box = box;
    }
    const Rect box = best_box;
    canvas.FillRect(box, kWhite, 0.88);
    canvas.DrawRect(box, kFrameColor);
    for (size_t i = 0; i < legend.entries.size(); ++i) {
      const int cy = box.y + pad + static_cast<int>(i) * line_h + text_h / 2;
      canvas.DrawLine({double(box.x + pad), double(cy)},
                      {double(box.x + pad + sample_w), double(cy)},
                      {legend.entries[i]->color, line_w + 0.5});
      canvas.DrawText(box.x + pad + sample_w + 4 * s, cy, legend.entries[i]->name, kTextColor, s,
                      HAlign::kLeft, VAlign::kMiddle);
    }
  }
}

Canvas RenderLineFigure(const std::vector<Panel>& panels, const LineFigureOptions& options) {
  const int s = std::max(options.text_scale, 1);
  const int columns =
      std::max(1, std::min<int>(options.columns, std::max<size_t>(panels.size(), 1)));
  const int rows = std::max<int>(1, (static_cast<int>(panels.size()) + columns - 1) / columns);
  const int title_h = options.title.empty() ? 0 : Canvas::TextHeight(s + 1) + 14 * s;
  const int margin = 6 * s;
  Canvas canvas(columns * options.panel_width + 2 * margin,
                title_h + rows * options.panel_height + 2 * margin);
  if (!options.title.empty()) {
    DrawBold(canvas, canvas.width() / 2, margin + 6 * s, options.title, kTextColor, s + 1,
             HAlign::kCenter);
  }
  for (size_t i = 0; i < panels.size(); ++i) {
    const int col = static_cast<int>(i) % columns, row = static_cast<int>(i) / columns;
    DrawPanel(canvas,
              {margin + col * options.panel_width, margin + title_h + row * options.panel_height,
               options.panel_width, options.panel_height},
              panels[i], s);
  }
  return canvas;
}

}  // namespace hmloco::plot
