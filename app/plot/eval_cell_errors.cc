#include "app/plot/eval_cell_errors.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace hmloco::plot {
namespace fs = std::filesystem;
namespace {

std::string EvalFile(const std::string& path) {
  return fs::is_directory(path) ? (fs::path(path) / "eval.json").string() : path;
}

Eigen::VectorXd Cells(const nlohmann::json& values, int size, const std::string& file,
                      const std::string& field) {
  if (!values.is_array() || static_cast<int>(values.size()) != size) {
    throw std::runtime_error(file + ": " + field + " must hold " + std::to_string(size) +
                             " values (nx * ny)");
  }
  Eigen::VectorXd v(size);
  for (int k = 0; k < size; ++k) v[k] = values[k].get<double>();
  return v;
}

}  // namespace

bool IsEvalOutput(const std::string& path) {
  return fs::is_regular_file(EvalFile(path)) && fs::path(EvalFile(path)).filename() == "eval.json";
}

EvalCellErrors ReadEvalCellErrors(const std::string& path) {
  const std::string file = EvalFile(path);
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot open");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file + ": not JSON (" + e.what() + ")");
  }
  if (!j.contains("heightmap_error_cells")) {
    throw std::runtime_error(file + ": no heightmap_error_cells (a blind policy, or an eval "
                             "written before per-cell errors existed)");
  }
  const nlohmann::json& cells = j["heightmap_error_cells"];
  EvalCellErrors r;
  r.nx = cells.value("nx", 0);
  r.ny = cells.value("ny", 0);
  if (r.nx <= 0 || r.ny <= 0 || !cells.contains("all")) {
    throw std::runtime_error(file + ": heightmap_error_cells needs nx, ny > 0 and all");
  }
  const int size = r.nx * r.ny;
  r.all.label = fs::path(file).parent_path().filename().string();
  r.all.cell_mae_cm = Cells(cells["all"].value("mae_cm", nlohmann::json()), size, file,
                            "heightmap_error_cells.all.mae_cm");
  r.all.cell_bias_cm = Cells(cells["all"].value("bias_cm", nlohmann::json()), size, file,
                             "heightmap_error_cells.all.bias_cm");
  if (cells["all"].contains("large_error_percent")) {  // absent before it was counted
    r.all.cell_large_percent = Cells(cells["all"]["large_error_percent"], size, file,
                                     "heightmap_error_cells.all.large_error_percent");
    r.all.large_title = LargeErrorTitle(cells.value("large_error_m", 0.05));
  }
  return r;
}

void WriteCellErrorComparison(const std::vector<std::string>& evals,
                              const std::vector<std::string>& labels, const std::string& out_png) {
  if (!labels.empty() && labels.size() != evals.size()) {
    throw std::invalid_argument("--labels: " + std::to_string(labels.size()) + " labels for " +
                             std::to_string(evals.size()) + " evaluations");
  }
  std::vector<CellErrorGroup> groups;
  int nx = 0, ny = 0;
  for (size_t i = 0; i < evals.size(); ++i) {
    EvalCellErrors e = ReadEvalCellErrors(evals[i]);
    if (i == 0) {
      nx = e.nx;
      ny = e.ny;
    } else if (e.nx != nx || e.ny != ny) {
      throw std::runtime_error(EvalFile(evals[i]) + ": heightmap_error_cells grid " +
                               std::to_string(e.nx) + " x " + std::to_string(e.ny) + " differs from " +
                               EvalFile(evals[0]) + "'s " + std::to_string(nx) + " x " +
                               std::to_string(ny));
    }
    if (!labels.empty()) e.all.label = labels[i];
    groups.push_back(std::move(e.all));
  }
  CellErrorGroupsFigure(groups, nx, ny, "heightmap - ground truth per cell (forward up)")
      .SavePng(out_png);
}

}  // namespace hmloco::plot
