// Reader for a training run's metrics.csv (app/metrics_log.h): a header row of column names, then
// one row of numbers per iteration.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace hmloco::plot {

struct MetricsTable {
  std::string path;
  std::vector<std::string> names;            // header order
  std::vector<std::vector<double>> columns;  // (names.size()) columns of rows() values
  std::vector<std::string> warnings;         // e.g. the ignored truncated last line

  size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
  bool Has(std::string_view name) const;
  // Throws std::runtime_error naming the file and the column when it is absent.
  const std::vector<double>& Column(std::string_view name) const;
  // Names starting with prefix, in header order ("reward/" -> every reward term).
  std::vector<std::string> NamesWithPrefix(std::string_view prefix) const;
};

// Reads path. Fields are numbers as strtod reads them ("nan" and "inf" included); an empty field
// reads NaN. Throws std::runtime_error naming the file (and "file:line" for a bad row: wrong
// number of fields, a non-numeric field, a duplicate or empty column name). A malformed last line
// is the row a killed run was writing: it is dropped with a warning (spdlog and `warnings`).
MetricsTable ReadMetricsCsv(const std::string& path);

}  // namespace hmloco::plot
