#include "app/plot/metrics_csv.h"

#include <spdlog/spdlog.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace hmloco::plot {
namespace {

std::string Trim(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
  return std::string(s.substr(b, e - b));
}

std::vector<std::string> SplitFields(std::string_view line) {
  std::vector<std::string> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    fields.push_back(
        Trim(line.substr(start, comma == std::string_view::npos ? line.npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

// Parses one row into values; on failure returns false with the reason in *error.
bool ParseRow(std::string_view line, size_t expected, std::vector<double>* values,
              std::string* error) {
  const std::vector<std::string> fields = SplitFields(line);
  if (fields.size() != expected) {
    *error =
        "expected " + std::to_string(expected) + " fields, got " + std::to_string(fields.size());
    return false;
  }
  values->clear();
  for (size_t i = 0; i < fields.size(); ++i) {
    const std::string& f = fields[i];
    if (f.empty()) {
      values->push_back(std::nan(""));
      continue;
    }
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(f.c_str(), &end);
    if (end != f.c_str() + f.size() || (errno == ERANGE && std::isinf(v))) {
      *error = "field " + std::to_string(i + 1) + " is not a number: \"" + f + "\"";
      return false;
    }
    values->push_back(v);
  }
  return true;
}

}  // namespace

bool MetricsTable::Has(std::string_view name) const {
  for (const std::string& n : names) {
    if (n == name) return true;
  }
  return false;
}

const std::vector<double>& MetricsTable::Column(std::string_view name) const {
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return columns[i];
  }
  throw std::runtime_error(path + ": no column \"" + std::string(name) + "\"");
}

std::vector<std::string> MetricsTable::NamesWithPrefix(std::string_view prefix) const {
  std::vector<std::string> out;
  for (const std::string& n : names) {
    if (n.size() > prefix.size() && n.compare(0, prefix.size(), prefix) == 0) out.push_back(n);
  }
  return out;
}

MetricsTable ReadMetricsCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open (" + std::strerror(errno) + ")");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

  // Lines with their numbers; blank lines are skipped.
  struct Line {
    size_t number;
    std::string_view text;
  };
  std::vector<Line> lines;
  size_t number = 0;
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    ++number;
    const std::string_view line(text.data() + start, end - start);
    if (!Trim(line).empty()) lines.push_back({number, line});
    start = end + 1;
  }
  if (lines.empty()) throw std::runtime_error(path + ": empty file, expected a header row");

  MetricsTable table;
  table.path = path;
  std::set<std::string> seen;
  for (std::string& name : SplitFields(lines[0].text)) {
    const std::string where = path + ":" + std::to_string(lines[0].number);
    if (name.empty()) throw std::runtime_error(where + ": empty column name in the header");
    if (!seen.insert(name).second) {
      throw std::runtime_error(where + ": duplicate column \"" + name + "\" in the header");
    }
    table.names.push_back(std::move(name));
  }
  table.columns.resize(table.names.size());
  std::vector<double> values;
  std::string error;
  for (size_t i = 1; i < lines.size(); ++i) {
    if (ParseRow(lines[i].text, table.names.size(), &values, &error)) {
      for (size_t c = 0; c < values.size(); ++c) table.columns[c].push_back(values[c]);
      continue;
    }
    const std::string where = path + ":" + std::to_string(lines[i].number);
    if (i + 1 == lines.size()) {
      table.warnings.push_back(where + ": ignoring the truncated last line (" + error + ")");
      spdlog::warn("{}", table.warnings.back());
      break;
    }
    throw std::runtime_error(where + ": " + error);
  }
  return table;
}

}  // namespace hmloco::plot
