#include "app/plot/heightmap_error_plots.h"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <stdexcept>

#include "app/plot/image_grid.h"

namespace hmloco::plot {
namespace {

constexpr float kCm = 100.0f;

void CheckSize(Eigen::Index size, int nx, int ny, const char* what) {
  if (size != static_cast<Eigen::Index>(nx) * ny) {
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(size) +
                                " values for a " + std::to_string(nx) + " x " +
                                std::to_string(ny) + " grid");
  }
}

}  // namespace

Canvas CellErrorFigure(const Eigen::VectorXd& cell_mae_cm, const Eigen::VectorXd& cell_bias_cm,
                       int nx, int ny, const std::string& title) {
  CheckSize(cell_mae_cm.size(), nx, ny, "CellErrorFigure: cell_mae_cm");
  CheckSize(cell_bias_cm.size(), nx, ny, "CellErrorFigure: cell_bias_cm");
  std::vector<ImageTile> tiles(2);
  tiles[0].title = "MAE (cm)";
  tiles[0].image = HeightmapImage(cell_mae_cm, nx, ny);
  tiles[0].colormap = &Colormap::Magma();
  tiles[0].vmin = 0.0;
  tiles[1].title = "bias (cm)";
  tiles[1].image = HeightmapImage(cell_bias_cm, nx, ny);
  tiles[1].colormap = &Colormap::Diverging();
  tiles[1].symmetric = true;
  ImageGridOptions options;
  options.title = title;
  options.max_tile_width = 360;
  options.max_tile_height = 360;
  return RenderImageGrid(tiles, options);
}

std::string LargeErrorTitle(double bound_m) {
  return fmt::format("|error| > {:g} cm (%)", 100.0 * bound_m);
}

Canvas CellErrorGroupsFigure(const std::vector<CellErrorGroup>& groups, int nx, int ny,
                             const std::string& title) {
  double mae_max = 0.0, bias_max = 0.0, large_max = 0.0;
  bool with_large = !groups.empty();
  for (const CellErrorGroup& g : groups) {
    CheckSize(g.cell_mae_cm.size(), nx, ny, "CellErrorGroupsFigure: cell_mae_cm");
    CheckSize(g.cell_bias_cm.size(), nx, ny, "CellErrorGroupsFigure: cell_bias_cm");
    mae_max = std::max(mae_max, g.cell_mae_cm.maxCoeff());
    bias_max = std::max(bias_max, g.cell_bias_cm.cwiseAbs().maxCoeff());
    with_large = with_large && g.cell_large_percent.size() > 0;
    if (g.cell_large_percent.size() > 0) {
      CheckSize(g.cell_large_percent.size(), nx, ny, "CellErrorGroupsFigure: cell_large_percent");
      large_max = std::max(large_max, g.cell_large_percent.maxCoeff());
    }
  }
  // A source without error (the ground truth) still gets readable colour bars.
  mae_max = std::max(mae_max, 0.1);
  bias_max = std::max(bias_max, 0.1);
  large_max = std::max(large_max, 0.1);
  std::vector<ImageTile> tiles;
  ImageGridOptions options;
  options.title = title;
  options.columns = with_large ? 3 : 2;
  options.max_tile_width = 240;
  options.max_tile_height = 240;
  for (const CellErrorGroup& g : groups) {
    ImageTile mae;
    mae.title = "MAE (cm)";
    mae.image = HeightmapImage(g.cell_mae_cm, nx, ny);
    mae.colormap = &Colormap::Magma();
    mae.vmin = 0.0;
    mae.vmax = mae_max;
    ImageTile bias;
    bias.title = "bias (cm)";
    bias.image = HeightmapImage(g.cell_bias_cm, nx, ny);
    bias.colormap = &Colormap::Diverging();
    bias.vmin = -bias_max;
    bias.vmax = bias_max;
    tiles.push_back(std::move(mae));
    tiles.push_back(std::move(bias));
    if (with_large) {
      ImageTile large;
      large.title = g.large_title;
      large.image = HeightmapImage(g.cell_large_percent, nx, ny);
      large.colormap = &Colormap::Magma();
      large.vmin = 0.0;
      large.vmax = large_max;
      tiles.push_back(std::move(large));
    }
    options.row_labels.push_back(g.label);
  }
  return RenderImageGrid(tiles, options);
}

Canvas HeightmapComparisonFigure(const std::vector<HeightmapComparisonRow>& rows, int nx, int ny,
                                 const std::string& title) {
  std::vector<ImageTile> tiles;
  ImageGridOptions options;
  options.title = title;
  options.columns = 3;
  options.max_tile_width = 240;
  options.max_tile_height = 240;
  for (const HeightmapComparisonRow& row : rows) {
    CheckSize(row.pred.size(), nx, ny, "HeightmapComparisonFigure: pred");
    CheckSize(row.target.size(), nx, ny, "HeightmapComparisonFigure: target");
    const Eigen::VectorXf truth = row.target * kCm, pred = row.pred * kCm;
    const Eigen::VectorXf error = (pred - truth).cwiseAbs();
    double lo = std::min(truth.minCoeff(), pred.minCoeff());
    double hi = std::max(truth.maxCoeff(), pred.maxCoeff());
    if (hi - lo < 1.0) {  // flat ground: a 1 cm range keeps the colour bar readable
      const double mid = 0.5 * (lo + hi);
      lo = mid - 0.5;
      hi = mid + 0.5;
    }
    ImageTile t;
    t.title = "true (cm)";
    t.image = HeightmapImage(truth, nx, ny);
    t.vmin = lo;
    t.vmax = hi;
    tiles.push_back(t);
    t.title = "predicted (cm)";
    t.image = HeightmapImage(pred, nx, ny);
    tiles.push_back(t);
    ImageTile e;
    e.title = fmt::format("|error| (cm), MAE {:.2f}", error.mean());
    e.image = HeightmapImage(error, nx, ny);
    e.colormap = &Colormap::Magma();
    e.vmin = 0.0;
    tiles.push_back(e);
    options.row_labels.push_back(row.label);
  }
  return RenderImageGrid(tiles, options);
}

}  // namespace hmloco::plot
