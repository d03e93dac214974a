// Where in the grid a heightmap source errs, compared across evaluations (hmloco plot EVAL_DIR
// ...): one row of per-cell MAE, bias and share of large errors per evaluation, from the `heightmap_error_cells` that
// hmloco eval writes into eval.json, on shared colour ranges.
#pragma once

#include <string>
#include <vector>

#include "app/plot/heightmap_error_plots.h"

namespace hmloco::plot {

// True when `path` is an eval.json or a directory holding one.
bool IsEvalOutput(const std::string& path);

struct EvalCellErrors {
  int nx = 0, ny = 0;
  CellErrorGroup all;  // label: the eval directory's name
};

// Reads EVAL_DIR/eval.json (or the file). Throws std::runtime_error naming the file and the field
// when it has no `heightmap_error_cells` (a blind policy, or an eval from an older build) or the
// field's sizes disagree with its grid.
EvalCellErrors ReadEvalCellErrors(const std::string& path);

// The figure of `evals` (row labels: `labels` when given, one per eval) to out_png. Throws
// std::invalid_argument when the label count differs from the evals', std::runtime_error when
// the evals' grids differ.
void WriteCellErrorComparison(const std::vector<std::string>& evals,
                              const std::vector<std::string>& labels, const std::string& out_png);

}  // namespace hmloco::plot
