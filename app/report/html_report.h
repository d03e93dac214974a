// hmloco report DIR: one self-contained HTML file for what DIR holds (a training run, an
// evaluation, a terrain suite of evaluations, a sweep): the run's summary and figures, one row
// per eval.json with its fall rate and tracking errors (and the per-terrain rows of a single
// evaluation), a sweep's summary.csv, every PNG and MP4 inline as data: URIs, and the config.
// Nothing is linked: the file opens offline and can be mailed. An inline script checks in the
// browser that every image decoded and sets <body data-report-check="ok ..."> (or "missing ...")
// for scripts/check_report.sh (headless chromium) to read.
#pragma once

#include <string>
#include <vector>

namespace hmloco::app {

// What a report embedded, relative to DIR (for the log and the tests).
struct ReportContents {
  std::vector<std::string> images, videos, evaluations, configs;
  int tables = 0;
  std::vector<std::string> skipped;  // e.g. a video too large to inline, with the reason
};

// Builds the report of `dir` into `out_html` (written whole or not at all). A run directory
// without its training.png gets one first (hmloco plot). Throws std::runtime_error naming `dir`
// when it does not exist or holds nothing a report shows.
ReportContents WriteHtmlReport(const std::string& dir, const std::string& out_html);

}  // namespace hmloco::app
