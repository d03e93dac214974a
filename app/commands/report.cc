// hmloco report DIR [--out FILE.html]: one self-contained HTML file of a run, an evaluation, a
// terrain suite or a sweep (app/report/html_report.h); DIR/report.html by default.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "app/commands/command.h"
#include "app/report/html_report.h"

namespace hmloco::app {

void AddReportCommand(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand(
      "report", "one self-contained HTML file (figures, tables, videos, config) of a directory");
  cmd->add_option("dir", *dir, "a run, evaluation or sweep directory")->required();
  cmd->add_option("--out", *out, "the HTML file (default: DIR/report.html)");
  cmd->callback([dir, out]() {
    const std::string html =
        out->empty() ? (std::filesystem::path(*dir) / "report.html").string() : *out;
    const ReportContents c = WriteHtmlReport(*dir, html);
    std::cout << html << ": " << c.images.size() << " figures, " << c.tables << " tables, "
              << c.videos.size() << " videos, " << c.evaluations.size() << " evaluations";
    for (const std::string& s : c.skipped) std::cout << "; skipped " << s;
    std::cout << std::endl;
  });
}

}  // namespace hmloco::app
