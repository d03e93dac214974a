#include "app/report/html_report.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "app/atomic_file.h"
#include "app/plot/metrics_csv.h"
#include "envs/vec_env_interface.h"
#include "app/plot/training_figures.h"
#include "app/report/base64.h"
#include "app/version.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxDepth = 3;                         // eval.json / PNG search below DIR
constexpr uintmax_t kMaxInlineBytes = 64ull << 20;   // larger videos are listed, not inlined

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Files under dir (depth <= kMaxDepth) with one of the extensions, sorted by relative path
// (the shallowest first, so a run's own training.png leads).
std::vector<fs::path> FindFiles(const fs::path& dir, const std::vector<std::string>& names,
                                const std::string& extension) {
  std::vector<fs::path> found;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator();
       ++it) {
    if (it.depth() >= kMaxDepth) it.disable_recursion_pending();
    if (!it->is_regular_file()) continue;
    const fs::path& p = it->path();
    const bool by_name = std::find(names.begin(), names.end(), p.filename().string()) != names.end();
    if (by_name || (!extension.empty() && p.extension() == extension)) {
      found.push_back(fs::relative(p, dir));
    }
  }
  // A run's overview figures lead; then the shallowest first, by name.
  auto rank = [](const fs::path& p) {
    const std::string name = p.filename().string();
    const bool top = std::distance(p.begin(), p.end()) == 1;
    if (top && name == "training.png") return 0;
    if (top && (name == "comparison.png" || name == "summary.png")) return 1;
    return 2;
  };
  std::sort(found.begin(), found.end(), [&](const fs::path& a, const fs::path& b) {
    const auto da = std::distance(a.begin(), a.end()), db = std::distance(b.begin(), b.end());
    if (rank(a) != rank(b)) return rank(a) < rank(b);
    return da != db ? da < db : a < b;
  });
  return found;
}

std::string Number(const nlohmann::json& v, int precision = 3) {
  if (!v.is_number()) return "";
  std::ostringstream o;
  o.precision(precision);
  o << v.get<double>();
  return o.str();
}

std::string Percent(const nlohmann::json& v) {
  return v.is_number() ? Number(v.get<double>() * 100.0, 3) + " %" : "";
}

std::string Interval(const nlohmann::json& ci, bool percent) {
  if (!ci.is_array() || ci.size() != 2) return "";
  auto f = [&](const nlohmann::json& x) { return percent ? Number(x.get<double>() * 100.0, 3) : Number(x); };
  return "[" + f(ci[0]) + ", " + f(ci[1]) + "]";
}

void Row(std::ostringstream& html, const std::vector<std::string>& cells, bool header = false) {
  html << "<tr>";
  for (const std::string& c : cells) html << (header ? "<th>" : "<td>") << c << (header ? "</th>" : "</td>");
  html << "</tr>\n";
}

// The last complete row of metrics.csv: where the run ended.
void TrainingSummary(const fs::path& csv, std::ostringstream& html, ReportContents* contents) {
  const plot::MetricsTable t = plot::ReadMetricsCsv(csv.string());
  if (t.rows() == 0) return;
  html << "<h2>Training</h2>\n<table>\n";
  Row(html, {"column", "last value"}, true);
  const std::vector<std::string> wanted = {"iteration", "env_steps", "elapsed_s", "mean_reward",
                                           "mean_episode_length_s", "fall_rate", "terrain_level",
                                           kLinVelErrorStat, kAngVelErrorStat, "lr", "action_std"};
  std::vector<std::string> names = wanted;
  for (const std::string& n : t.NamesWithPrefix("level/")) names.push_back(n);
  for (const std::string& n : names) {
    if (!t.Has(n)) continue;
    Row(html, {Escape(n), Number(t.Column(n).back(), 5)});
  }
  html << "</table>\n";
  ++contents->tables;
}

void Evaluations(const fs::path& dir, const std::vector<fs::path>& files, std::ostringstream& html,
                 ReportContents* contents) {
  if (files.empty()) return;
  html << "<h2>Evaluations</h2>\n<table>\n";
  Row(html, {"eval.json", "checkpoint", "terrain", "episodes", "fall rate", "95 % CI",
             "off terrain", "lin. error m/s", "ang. error rad/s", "heightmap source"},
      true);
  std::vector<nlohmann::json> parsed;
  for (const fs::path& f : files) {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(ReadFile(dir / f));
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error((dir / f).string() + ": not valid JSON (" + e.what() + ")");
    }
    std::string terrain = j.value("terrain", "");
    if (j.contains("terrain_params") && j["terrain_params"].contains("types")) {
      terrain += " " + j["terrain_params"]["types"].dump();
    }
    Row(html, {Escape(f.string()), Escape(j.value("checkpoint", "")), Escape(terrain),
               Number(j.value("episodes", nlohmann::json())), Percent(j.value("fall_rate", nlohmann::json())),
               Interval(j.value("fall_rate_ci95", nlohmann::json()), true),
               Number(j.value("off_terrain", nlohmann::json())),
               Number(j.value("lin_vel_error", nlohmann::json())),
               Number(j.value("ang_vel_error", nlohmann::json())),
               Escape(j.value("heightmap_source", ""))});
    contents->evaluations.push_back(f.string());
    parsed.push_back(std::move(j));
  }
  html << "</table>\n";
  ++contents->tables;
  // One evaluation over several terrain types: its rows per type.
  if (parsed.size() == 1 && parsed[0].contains("by_terrain") && parsed[0]["by_terrain"].size() > 1) {
    html << "<h3>By terrain type</h3>\n<table>\n";
    Row(html, {"terrain", "episodes", "fall rate", "95 % CI", "lin. error m/s", "ang. error rad/s"},
        true);
    for (const auto& [name, r] : parsed[0]["by_terrain"].items()) {
      Row(html, {Escape(name), Number(r.value("episodes", nlohmann::json())),
                 Percent(r.value("fall_rate", nlohmann::json())),
                 Interval(r.value("fall_rate_ci95", nlohmann::json()), true),
                 Number(r["lin_vel_error"].value("mean", nlohmann::json())),
                 Number(r["ang_vel_error"].value("mean", nlohmann::json()))});
    }
    html << "</table>\n";
    ++contents->tables;
  }
}

void CsvTable(const fs::path& dir, const fs::path& file, std::ostringstream& html,
              ReportContents* contents) {
  std::istringstream in(ReadFile(dir / file));
  html << "<h2>" << Escape(file.string()) << "</h2>\n<table>\n";
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(Escape(cell));
    Row(html, cells, header);
    header = false;
  }
  html << "</table>\n";
  ++contents->tables;
}

}  // namespace

ReportContents WriteHtmlReport(const std::string& dir_text, const std::string& out_html) {
  const fs::path dir(dir_text);
  if (!fs::is_directory(dir)) throw std::runtime_error(dir_text + ": not a directory");
  ReportContents contents;
  // A training run gets its figures first.
  if (fs::is_regular_file(dir / "metrics.csv") && !fs::exists(dir / "training.png")) {
    plot::WriteTrainingFigures(dir.string(), dir.string());
  }
  const std::vector<fs::path> evals = FindFiles(dir, {"eval.json"}, "");
  const std::vector<fs::path> images = FindFiles(dir, {}, ".png");
  const std::vector<fs::path> videos = FindFiles(dir, {}, ".mp4");
  const std::vector<fs::path> summaries = FindFiles(dir, {"summary.csv"}, "");
  const bool is_run = fs::is_regular_file(dir / "metrics.csv");
  if (!is_run && evals.empty() && images.empty() && videos.empty() && summaries.empty()) {
    throw std::runtime_error(dir_text + ": holds no metrics.csv, eval.json, summary.csv, PNG or "
                             "MP4 to report");
  }

  std::string name = dir.lexically_normal().filename().string();
  if (name.empty() || name == ".") name = fs::absolute(dir).lexically_normal().filename().string();
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char stamp[32];
  std::strftime(stamp, sizeof(stamp), "%Y-%m-%d %H:%M", std::localtime(&now));

  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>"
       << Escape(name) << " - hmloco report</title>\n<style>\n"
       << "body{font-family:sans-serif;margin:2em;max-width:1800px;color:#222}\n"
       << "table{border-collapse:collapse;margin:0.5em 0 1.5em}\n"
       << "td,th{border:1px solid #bbb;padding:3px 8px;text-align:right;font-size:90%}\n"
       << "th{background:#eee}td:first-child{text-align:left}\n"
       << "img,video{max-width:100%;border:1px solid #ddd;margin:0.3em 0}\n"
       << "pre{background:#f6f6f6;padding:1em;overflow:auto;font-size:85%}\n"
       << "figcaption{font-size:85%;color:#555}\n</style></head>\n<body>\n";
  html << "<h1>" << Escape(name) << "</h1>\n<p>" << Escape(fs::absolute(dir).string())
       << " &middot; report of " << stamp << " &middot; " << Escape(CodeVersion()) << "</p>\n";

  if (is_run) TrainingSummary(dir / "metrics.csv", html, &contents);
  Evaluations(dir, evals, html, &contents);
  for (const fs::path& s : summaries) CsvTable(dir, s, html, &contents);

  if (!images.empty()) html << "<h2>Figures</h2>\n";
  for (const fs::path& p : images) {
    html << "<figure><img alt=\"" << Escape(p.string()) << "\" src=\"data:image/png;base64,"
         << Base64Encode(ReadFile(dir / p)) << "\"><figcaption>" << Escape(p.string())
         << "</figcaption></figure>\n";
    contents.images.push_back(p.string());
  }
  if (!videos.empty()) html << "<h2>Videos</h2>\n";
  for (const fs::path& p : videos) {
    const uintmax_t bytes = fs::file_size(dir / p);
    if (bytes > kMaxInlineBytes) {
      contents.skipped.push_back(p.string() + " (" + std::to_string(bytes >> 20) +
                                 " MiB: too large to inline)");
      html << "<p>" << Escape(p.string()) << ": " << (bytes >> 20)
           << " MiB, too large to inline; beside this report.</p>\n";
      continue;
    }
    html << "<figure><video controls muted loop src=\"data:video/mp4;base64,"
         << Base64Encode(ReadFile(dir / p)) << "\"></video><figcaption>" << Escape(p.string())
         << "</figcaption></figure>\n";
    contents.videos.push_back(p.string());
  }
  for (const char* config : {"config.yaml", "sweep.yaml"}) {
    if (!fs::is_regular_file(dir / config)) continue;
    html << "<h2>" << config << "</h2>\n<pre>" << Escape(ReadFile(dir / config)) << "</pre>\n";
    contents.configs.push_back(config);
  }
  // The browser's own check that nothing is missing (scripts/check_report.sh reads it).
  html << "<script>\nwindow.addEventListener('load', function () {\n"
       << "  var imgs = document.images, bad = 0;\n"
       << "  for (var i = 0; i < imgs.length; ++i) if (!imgs[i].complete || imgs[i].naturalWidth === 0) ++bad;\n"
       << "  var tables = document.getElementsByTagName('table').length;\n"
       << "  document.body.setAttribute('data-report-check', (bad === 0 && imgs.length === "
       << images.size() << " && tables === " << contents.tables
       << " ? 'ok' : 'missing') + ' images=' + (imgs.length - bad) + '/" << images.size()
       << " tables=' + tables + '/" << contents.tables << "');\n});\n</script>\n";
  html << "</body></html>\n";
  WriteTextAtomically(out_html, html.str());
  return contents;
}

}  // namespace hmloco::app
