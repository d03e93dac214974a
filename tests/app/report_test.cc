// hmloco report: the HTML of a run directory holds every artefact (training summary, evaluation
// rows, per-terrain rows, a sweep's summary.csv, every PNG and MP4 as a data: URI that decodes
// to the file's bytes, the config) and links nothing outside itself; base64 round-trips.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/plot/canvas.h"
#include "app/report/base64.h"
#include "app/report/html_report.h"
#include "tests/app/read_file.h"
#include "tests/app/run_cli.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

void Write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

TEST(Base64, RoundTripsEveryLengthAndMatchesTheRfcVectors) {
  EXPECT_EQ(Base64Encode(""), "");
  EXPECT_EQ(Base64Encode("f"), "Zg==");
  EXPECT_EQ(Base64Encode("fo"), "Zm8=");
  EXPECT_EQ(Base64Encode("foo"), "Zm9v");
  EXPECT_EQ(Base64Encode("foobar"), "Zm9vYmFy");
  std::string bytes;
  for (int i = 0; i < 300; ++i) {
    bytes += static_cast<char>((i * 37) & 255);
    EXPECT_EQ(Base64Decode(Base64Encode(bytes)), bytes) << i;
  }
  EXPECT_THROW(Base64Decode("Zm9"), std::invalid_argument);
  EXPECT_THROW(Base64Decode("Zm*v"), std::invalid_argument);
}

TEST(HtmlReport, ARunDirectoryReportHoldsEveryArtefactInline) {
  const fs::path dir = fs::temp_directory_path() / ("hmloco_report_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  // A run: metrics, config, a frame strip, a video; a terrain suite of two evaluations.
  Write(dir / "metrics.csv",
        "iteration,env_steps,elapsed_s,mean_reward,fall_rate,terrain_level,level/stairs_up\n"
        "1,100,2,1.5,0.5,1,0\n2,200,4,2.5,0.25,2,1.5\n");
  Write(dir / "config.yaml", "ppo:\n  gamma: 0.99  # <b>escaped</b>\n");
  plot::Canvas strip(8, 4);
  strip.SavePng((dir / "strip.png").string());
  const std::string video = std::string("\0\0\0\x18" "ftypmp42 fake video bytes", 30);
  Write(dir / "rollout.mp4", video);
  Write(dir / "suite" / "stairs" / "eval.json",
        R"({"checkpoint": "p.h5", "episodes": 20, "fall_rate": 0.05, "fall_rate_ci95": [0.01, 0.24],
            "off_terrain": 3, "lin_vel_error": 0.31, "ang_vel_error": 0.42, "terrain": "curriculum",
            "terrain_params": {"types": ["stairs_up"]}, "heightmap_source": "ground_truth"})");
  Write(dir / "suite" / "rough" / "eval.json",
        R"({"checkpoint": "p.h5", "episodes": 20, "fall_rate": 0.5, "fall_rate_ci95": [0.3, 0.7]})");
  Write(dir / "summary.csv", "variant,seed,fall_rate\nres=0.05,1,0.1\n");

  ASSERT_EQ(RunHmloco({"report", dir.string()}), 0);
  const std::string html = ReadAll(dir / "report.html");
  // The run's figures were made for it, and every PNG and the video are inline.
  EXPECT_TRUE(fs::exists(dir / "training.png"));
  for (const char* png : {"training.png", "strip.png"}) {
    const std::string prefix = "alt=\"" + std::string(png) + "\" src=\"data:image/png;base64,";
    const size_t start = html.find(prefix);
    ASSERT_NE(start, std::string::npos) << png;
    const size_t begin = start + prefix.size(), end = html.find('"', begin);
    EXPECT_EQ(Base64Decode(html.substr(begin, end - begin)), ReadAll(dir / png)) << png;
  }
  EXPECT_NE(html.find("src=\"data:video/mp4;base64," + Base64Encode(video) + "\""),
            std::string::npos);
  // Tables: the training summary, the two evaluations, summary.csv.
  EXPECT_NE(html.find("<td>level/stairs_up</td><td>1.5</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>suite/stairs/eval.json</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>5 %</td><td>[1, 24]</td><td>3</td><td>0.31</td><td>0.42</td>"),
            std::string::npos);
  EXPECT_NE(html.find("<td>suite/rough/eval.json</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>res=0.05</td>"), std::string::npos);
  EXPECT_NE(html.find("tables === 3"), std::string::npos);  // the browser check's expectation
  EXPECT_NE(html.find("&lt;b&gt;escaped&lt;/b&gt;"), std::string::npos);
  // Self-contained: no reference to anything outside the file.
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("href="), std::string::npos);
  auto count = [&](const std::string& needle) {
    int n = 0;
    for (size_t at = html.find(needle); at != std::string::npos; at = html.find(needle, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("src=\""), 3);  // two images and the video
  EXPECT_EQ(count("src=\"data:"), 3);

  // Nothing to report, or no directory: errors naming it.
  fs::create_directories(dir / "empty");
  EXPECT_THROW(WriteHtmlReport((dir / "empty").string(), (dir / "e.html").string()),
               std::runtime_error);
  EXPECT_NE(RunHmloco({"report", (dir / "missing").string()}), 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hmloco::app
