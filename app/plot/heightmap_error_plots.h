// Figures of heightmap reconstruction errors (eval-eds): a per-cell error map of the grid and
// predicted-vs-true comparisons of single frames, as top views (HeightmapImage: forward up, left
// to the left), every tile with its colour bar. Heights and errors in cm.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "app/plot/canvas.h"

namespace hmloco::plot {

// cell_mae_cm, cell_bias_cm: (nx * ny) in grid order (envs/heightmap/heightmap_grid.h).
// Tiles: "MAE (cm)" on magma from 0, and "bias (cm)" (mean signed error, pred - true) on the
// diverging map centred on 0.
Canvas CellErrorFigure(const Eigen::VectorXd& cell_mae_cm, const Eigen::VectorXd& cell_bias_cm,
                       int nx, int ny, const std::string& title);

struct CellErrorGroup {
  std::string label;                         // drawn left of the row, e.g. a terrain type
  Eigen::VectorXd cell_mae_cm, cell_bias_cm;  // (nx * ny) in grid order
  Eigen::VectorXd cell_large_percent;         // optional (empty: no tile): % of steps over a bound
  std::string large_title;                    // its tile's title, e.g. "|error| > 5 cm (%)"
};

// The large-error tile's title for a bound in metres: "|error| > 5 cm (%)".
std::string LargeErrorTitle(double bound_m);

// One row per group: "MAE (cm)" | "bias (cm)" [| large errors (%)], every row on the same colour
// ranges (MAE and the large-error share from 0 to the largest cell of any group, bias symmetric
// about 0), so the rows compare by eye.
Canvas CellErrorGroupsFigure(const std::vector<CellErrorGroup>& groups, int nx, int ny,
                             const std::string& title);

struct HeightmapComparisonRow {
  std::string label;             // drawn left of the row
  Eigen::VectorXf pred, target;  // (nx * ny) metres, grid order
};

// One row per frame: "true (cm)" | "predicted (cm)" (one shared range per row) | "|error| (cm)"
// (magma from 0, titled with the frame's MAE).
Canvas HeightmapComparisonFigure(const std::vector<HeightmapComparisonRow>& rows, int nx, int ny,
                                 const std::string& title);

}  // namespace hmloco::plot
