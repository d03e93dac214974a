// MetricsLog on resume: rows of the same columns in another order (a code change that reorders
// the end/* columns) are kept, rewritten in the new order; the old file is kept whole.
#include "app/metrics_log.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/app/read_file.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Lines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string LastFields(const std::string& line, int n) {
  size_t pos = line.size();
  for (int i = 0; i < n; ++i) pos = line.rfind(',', pos - 1);
  return line.substr(pos + 1);
}

TEST(MetricsLog, AResumeKeepsTheRowsOfReorderedColumns) {
  const fs::path dir = fs::temp_directory_path() / ("hmloco_metrics_log_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / "metrics.csv";
  {
    MetricsLog log(path.string(), {"end/time_out", "end/tilt"});
    for (int it = 1; it <= 3; ++it) {
      rl::IterationLog row;
      row.iteration = it;
      row.episode_means = {0.25 * it, 0.5 * it};  // time_out, tilt
      log.Write(row);
    }
  }
  const std::string before = ReadAll(path);
  {
    MetricsLog resumed(path.string(), {"end/tilt", "end/time_out"}, {}, /*resumed_iteration=*/2);
  }
  const std::vector<std::string> lines = Lines(path);
  ASSERT_EQ(lines.size(), 3u);  // header + iterations 1, 2
  EXPECT_EQ(LastFields(lines[0], 2), "end/tilt,end/time_out");
  EXPECT_EQ(LastFields(lines[1], 2), "0.5,0.25");
  EXPECT_EQ(LastFields(lines[2], 2), "1,0.5");
  EXPECT_EQ(ReadAll(dir / "metrics.csv.old"), before);
  // Other columns (not a reordering): a fresh file, the old one kept.
  {
    MetricsLog other(path.string(), {"end/tilt", "end/unstable"}, {}, 2);
  }
  EXPECT_EQ(Lines(path).size(), 1u);
  EXPECT_TRUE(fs::exists(dir / "metrics.csv.old.1"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hmloco::app
