// Figures of labelled image tiles: each tile a float matrix through a colormap with its value
// range, a title and an optional colorbar; e.g. "depth | range image | mask | heightmap" previews
// or "true | predicted | error" heightmap comparisons, one row per frame.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "app/plot/canvas.h"

namespace hmloco::plot {

struct ImageTile {
  std::string title;
  Eigen::MatrixXf image;  // (rows x cols), row 0 drawn at the top; non-finite values drawn grey
  const Colormap* colormap = &Colormap::Viridis();
  // Value range of the colormap; NaN: the finite minimum / maximum of the image.
  double vmin = std::numeric_limits<double>::quiet_NaN();
  double vmax = std::numeric_limits<double>::quiet_NaN();
  // With an automatic range: centre it on zero (-m..m, m = max |value|), for diverging maps.
  bool symmetric = false;
  bool colorbar = true;
  double pixel_aspect = 1.0;  // displayed width / height of one image pixel
};

struct ImageGridOptions {
  std::string title;                    // above the grid; empty: none
  int columns = 0;                      // tiles per row; 0: all tiles in one row
  std::vector<std::string> row_labels;  // drawn left of each row; empty: none
  int max_tile_width = 480;             // each image is scaled to fit this box (pixels),
  int max_tile_height = 240;            //   by an integer factor where that loses little
  int text_scale = 2;
};

// The figure; empty tiles (0 x 0 image) leave their cell blank.
Canvas RenderImageGrid(const std::vector<ImageTile>& tiles, const ImageGridOptions& options = {});

// The value range a tile is drawn with (its vmin/vmax, or the automatic one).
void TileRange(const ImageTile& tile, double* vmin, double* vmax);

// A robot-centric heightmap (index iy * nx + ix, ix forward from the rear edge, iy leftward from
// the right edge; envs/heightmap/heightmap_grid.h) as a top view: forward up, left to the left,
// (nx rows x ny cols).
Eigen::MatrixXf HeightmapImage(const Eigen::Ref<const Eigen::VectorXd>& heights, int nx, int ny);
Eigen::MatrixXf HeightmapImage(const Eigen::Ref<const Eigen::VectorXf>& heights, int nx, int ny);

}  // namespace hmloco::plot
