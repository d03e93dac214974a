#include "app/plot/image_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "app/plot/font.h"

namespace hmloco::plot {
namespace {

struct TileLayout {
  int image_w = 0, image_h = 0;  // drawn image size
  int bar_w = 0;                 // colorbar with labels, 0 without
  double vmin = 0.0, vmax = 0.0;
};

constexpr int kBarWidth = 14;

// Fits the image into the box; integer upscaling when it keeps at least 80 % of the fit.
void FitImage(const ImageTile& tile, const ImageGridOptions& options, int* w, int* h) {
  const double natural_w = tile.image.cols() * std::max(tile.pixel_aspect, 1e-6);
  const double natural_h = static_cast<double>(tile.image.rows());
  double scale = std::min(options.max_tile_width / natural_w, options.max_tile_height / natural_h);
  if (scale >= 1.0 && std::floor(scale) / scale >= 0.8) scale = std::floor(scale);
  *w = std::max(1, static_cast<int>(std::lround(natural_w * scale)));
  *h = std::max(1, static_cast<int>(std::lround(natural_h * scale)));
}

template <typename Vector>
Eigen::MatrixXf HeightmapImageImpl(const Vector& heights, int nx, int ny) {
  if (nx <= 0 || ny <= 0 || heights.size() != static_cast<Eigen::Index>(nx) * ny) {
    throw std::invalid_argument("HeightmapImage: " + std::to_string(heights.size()) +
                                " heights for a " + std::to_string(nx) + " x " +
                                std::to_string(ny) + " grid");
  }
  Eigen::MatrixXf image(nx, ny);  // (nx x ny), forward up, left to the left
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      image(nx - 1 - ix, ny - 1 - iy) = static_cast<float>(heights[iy * nx + ix]);
    }
  }
  return image;
}

}  // namespace

void TileRange(const ImageTile& tile, double* vmin, double* vmax) {
  double lo = INFINITY, hi = -INFINITY;
  for (Eigen::Index i = 0; i < tile.image.size(); ++i) {
    const double v = tile.image.data()[i];
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(lo <= hi)) lo = 0.0, hi = 1.0;
  if (tile.symmetric) {
    const double m = std::max(std::abs(lo), std::abs(hi));
    lo = -m;
    hi = m;
  }
  *vmin = std::isnan(tile.vmin) ? lo : tile.vmin;
  *vmax = std::isnan(tile.vmax) ? hi : tile.vmax;
}

Canvas RenderImageGrid(const std::vector<ImageTile>& tiles, const ImageGridOptions& options) {
  const int s = std::max(options.text_scale, 1);
  const int n = static_cast<int>(tiles.size());
  const int columns = options.columns > 0 ? options.columns : std::max(n, 1);
  const int rows = std::max(1, (n + columns - 1) / columns);
  const int text_h = Canvas::TextHeight(s);
  const int gap = 12 * s;               // between cells
  const int title_h = text_h + 10 * s;  // tile title above each image, room for bar labels
  const int margin = 8 * s;

  std::vector<TileLayout> layout(tiles.size());
  std::vector<int> column_w(columns, 0), row_h(rows, 0);
  for (int i = 0; i < n; ++i) {
    const ImageTile& tile = tiles[i];
    TileLayout& l = layout[i];
    if (tile.image.size() > 0) {
      FitImage(tile, options, &l.image_w, &l.image_h);
      TileRange(tile, &l.vmin, &l.vmax);
      if (tile.colorbar) {
        l.bar_w = 5 * s + Canvas::ColorbarWidth(kBarWidth, l.vmin, l.vmax, l.image_h, s);
      }
    }
    int title_w = Canvas::TextWidth(tile.title, s);
    column_w[i % columns] = std::max({column_w[i % columns], l.image_w + l.bar_w, title_w});
    row_h[i / columns] = std::max(row_h[i / columns], title_h + l.image_h);
  }
  int label_w = 0;
  for (const std::string& label : options.row_labels) {
    label_w = std::max(label_w, Canvas::TextWidth(label, s));
  }
  if (label_w > 0) label_w += gap;
  const int figure_title_h = options.title.empty() ? 0 : Canvas::TextHeight(s + 1) + 12 * s;

  int width = 2 * margin + label_w, height = 2 * margin + figure_title_h;
  for (int w : column_w) width += w;
  for (int h : row_h) height += h;
  width += gap * (columns - 1);
  height += gap * (rows - 1);
  // A title wider than the tiles widens the figure; the tiles are centred under it.
  const int content_w = width;
  if (!options.title.empty()) {
    width = std::max(width, Canvas::TextWidth(options.title, s + 1) + 2 * margin + 2);
  }
  const int x0 = (width - content_w) / 2;
  Canvas canvas(width, height);

  if (!options.title.empty()) {
    canvas.DrawText(width / 2, margin, options.title, kTextColor, s + 1, HAlign::kCenter);
    canvas.DrawText(width / 2 + 1, margin, options.title, kTextColor, s + 1, HAlign::kCenter);
  }
  int y = margin + figure_title_h;
  for (int r = 0; r < rows; ++r) {
    if (r < static_cast<int>(options.row_labels.size())) {
      canvas.DrawText(x0 + margin + label_w - gap, y + title_h + (row_h[r] - title_h) / 2,
                      options.row_labels[r], kTextColor, s, HAlign::kRight, VAlign::kMiddle);
    }
    int x = x0 + margin + label_w;
    for (int c = 0; c < columns; ++c) {
      const int i = r * columns + c;
      if (i < n) {
        const ImageTile& tile = tiles[i];
        const TileLayout& l = layout[i];
        const int cell_x = x + (column_w[c] - l.image_w - l.bar_w) / 2;
        // Title centred over the image, kept inside the column.
        const std::string title = Canvas::FitText(tile.title, s, column_w[c]);
        const int title_w = Canvas::TextWidth(title, s);
        const int title_x = std::clamp(cell_x + l.image_w / 2 - title_w / 2, x,
                                       std::max(x, x + column_w[c] - title_w));
        canvas.DrawText(title_x, y, title, kTextColor, s);
        if (tile.image.size() > 0) {
          const Rect image_rect{cell_x, y + title_h, l.image_w, l.image_h};
          canvas.DrawImage(tile.image, image_rect, *tile.colormap, l.vmin, l.vmax);
          if (tile.colorbar) {
            canvas.DrawColorbar({image_rect.right() + 5 * s, image_rect.y, kBarWidth, l.image_h},
                                *tile.colormap, l.vmin, l.vmax, s);
          }
        }
      }
      x += column_w[c] + gap;
    }
    y += row_h[r] + gap;
  }
  return canvas;
}

Eigen::MatrixXf HeightmapImage(const Eigen::Ref<const Eigen::VectorXd>& heights, int nx, int ny) {
  return HeightmapImageImpl(heights, nx, ny);
}

Eigen::MatrixXf HeightmapImage(const Eigen::Ref<const Eigen::VectorXf>& heights, int nx, int ny) {
  return HeightmapImageImpl(heights, nx, ny);
}

}  // namespace hmloco::plot
