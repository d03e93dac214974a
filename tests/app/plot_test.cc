// The figure library: pixels of lines and text, nice ticks, the metrics reader, PNG round trip and
// the training figures of a synthetic run.
#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "app/plot/canvas.h"
#include "app/plot/eval_cell_errors.h"
#include "app/plot/font.h"
#include "app/plot/image_grid.h"
#include "app/plot/line_chart.h"
#include "app/plot/metrics_csv.h"
#include "app/plot/run_comparison.h"
#include "app/plot/ticks.h"
#include "app/plot/training_figures.h"

namespace hmloco::plot {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("hmloco_plot_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

struct PngImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // (height x width x 3)
  Color At(int x, int y) const {
    const uint8_t* p = &rgb[(static_cast<size_t>(y) * width + x) * 3];
    return {p[0], p[1], p[2]};
  }
};

// Reads a PNG with libpng's simplified API, as an independent check of the writer.
PngImage ReadPng(const std::string& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    ADD_FAILURE() << path << ": " << image.message;
    return {};
  }
  image.format = PNG_FORMAT_RGB;
  PngImage out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr)) {
    ADD_FAILURE() << path << ": " << image.message;
  }
  return out;
}

bool IsBackground(const Canvas& c, int x, int y) { return c.GetPixel(x, y) == kWhite; }

TEST(Canvas, PlainLinesCoverExactlyTheirPixels) {
  Canvas c(100, 60);
  c.DrawLine({10, 20}, {90, 20}, {kBlack, 1.0, 1.0, false});
  for (int x = 10; x <= 90; ++x) EXPECT_EQ(c.GetPixel(x, 20), kBlack) << x;
  EXPECT_TRUE(IsBackground(c, 9, 20));
  EXPECT_TRUE(IsBackground(c, 91, 20));
  EXPECT_TRUE(IsBackground(c, 50, 19));
  EXPECT_TRUE(IsBackground(c, 50, 21));

  // A vertical five-pixel-wide line covers columns 48..52.
  const Color red{255, 0, 0};
  c.DrawLine({50, 30}, {50, 55}, {red, 5.0, 1.0, false});
  for (int x = 48; x <= 52; ++x) EXPECT_EQ(c.GetPixel(x, 40), red) << x;
  EXPECT_TRUE(IsBackground(c, 47, 40));
  EXPECT_TRUE(IsBackground(c, 53, 40));
}

TEST(Canvas, AntialiasedDiagonalIsDarkOnTheLineAndFadesOff) {
  Canvas c(64, 64);
  c.DrawLine({5, 5}, {55, 55}, {kBlack, 2.0});
  for (int i = 5; i <= 55; ++i) EXPECT_EQ(c.GetPixel(i, i), kBlack) << i;
  // One pixel off the diagonal is 0.71 px from the line: partly covered, between black and white.
  const Color side = c.GetPixel(30, 31);
  EXPECT_GT(side.r, 0);
  EXPECT_LT(side.r, 255);
  EXPECT_TRUE(IsBackground(c, 30, 34));
  EXPECT_TRUE(IsBackground(c, 10, 50));
}

TEST(Canvas, TranslucentPolylineBlendsOnceAtJoints) {
  Canvas c(60, 40);
  c.DrawPolyline({{5, 20}, {30, 20}, {55, 20}}, {kBlack, 1.0, 0.5, false});
  EXPECT_EQ(c.GetPixel(30, 20), c.GetPixel(15, 20));  // the joint is not darker
  EXPECT_EQ(c.GetPixel(15, 20), (Color{128, 128, 128}));
  // A NaN point breaks the line.
  Canvas d(60, 40);
  d.DrawPolyline({{5, 20}, {20, 20}, {NAN, NAN}, {40, 20}, {55, 20}}, {kBlack, 1.0, 1.0, false});
  EXPECT_EQ(d.GetPixel(10, 20), kBlack);
  EXPECT_TRUE(IsBackground(d, 30, 20));
  EXPECT_EQ(d.GetPixel(50, 20), kBlack);
}

TEST(Canvas, RectsAndCircles) {
  Canvas c(40, 40);
  const Color blue{0, 0, 255};
  c.FillRect({5, 6, 10, 4}, blue);
  EXPECT_EQ(c.GetPixel(5, 6), blue);
  EXPECT_EQ(c.GetPixel(14, 9), blue);
  EXPECT_TRUE(IsBackground(c, 15, 9));
  EXPECT_TRUE(IsBackground(c, 14, 10));
  c.DrawRect({20, 20, 10, 10}, kBlack);
  EXPECT_EQ(c.GetPixel(20, 25), kBlack);
  EXPECT_EQ(c.GetPixel(29, 25), kBlack);
  EXPECT_TRUE(IsBackground(c, 25, 25));
  c.FillCircle({10, 30}, 4.0, kBlack);
  EXPECT_EQ(c.GetPixel(10, 30), kBlack);
  EXPECT_EQ(c.GetPixel(13, 30), kBlack);
  EXPECT_TRUE(IsBackground(c, 15, 30));
  EXPECT_TRUE(IsBackground(c, 14, 33));   // 5 px from the centre
  const Color edge = c.GetPixel(13, 33);  // 4.24 px: the antialiased rim
  EXPECT_GT(edge.r, 0);
  EXPECT_LT(edge.r, 255);
}

TEST(Canvas, TextInksOnlyInsideItsBoxAndGlyphsDiffer) {
  for (int scale : {1, 2, 3}) {
    Canvas c(200, 60);
    const Rect box = c.DrawText(20, 10, "Hg1.k", kBlack, scale);
    EXPECT_EQ(box.w, Canvas::TextWidth("Hg1.k", scale));
    EXPECT_EQ(box.h, kGlyphRows * scale);
    int inked = 0;
    for (int y = 0; y < c.height(); ++y) {
      for (int x = 0; x < c.width(); ++x) {
        if (IsBackground(c, x, y)) continue;
        ++inked;
        EXPECT_TRUE(x >= box.x && x < box.right() && y >= box.y && y < box.bottom())
            << "ink at " << x << "," << y << " scale " << scale;
      }
    }
    EXPECT_GT(inked, 20 * scale * scale);
    // The descender of g reaches below the baseline (cap height 7 rows).
    bool below_baseline = false;
    for (int x = box.x; x < box.right(); ++x) {
      below_baseline |= !IsBackground(c, x, box.y + kCapHeight * scale);
    }
    EXPECT_TRUE(below_baseline);
  }
  // Every printable glyph has ink and no two glyphs share a bitmap.
  std::set<std::string> bitmaps;
  for (int code = 33; code <= 126; ++code) {
    std::string bits;
    for (int row = 0; row < kGlyphRows; ++row) {
      for (int col = 0; col < kGlyphColumns; ++col)
        bits += GlyphPixel(char(code), row, col) ? '#' : '.';
    }
    EXPECT_NE(bits.find('#'), std::string::npos) << char(code);
    EXPECT_TRUE(bitmaps.insert(bits).second) << "glyph " << char(code) << " duplicates another";
  }
  // Rendered strings differ per glyph.
  Canvas a(20, 20), b(20, 20);
  a.DrawText(2, 2, "A", kBlack, 1);
  b.DrawText(2, 2, "B", kBlack, 1);
  EXPECT_NE(a.pixels(), b.pixels());
}

TEST(Canvas, VerticalTextRotatesTheBox) {
  Canvas c(60, 120);
  const Rect box = c.DrawTextVertical(30, 60, "reward", kBlack, 2);
  EXPECT_EQ(box.h, Canvas::TextWidth("reward", 2));
  EXPECT_EQ(box.w, kGlyphRows * 2);
  int inked = 0;
  for (int y = 0; y < c.height(); ++y) {
    for (int x = 0; x < c.width(); ++x) {
      if (IsBackground(c, x, y)) continue;
      ++inked;
      EXPECT_TRUE(x >= box.x && x < box.right() && y >= box.y && y < box.bottom());
    }
  }
  EXPECT_GT(inked, 50);
}

TEST(Canvas, ImageUsesNearestNeighbourAndTheColormapEnds) {
  Eigen::MatrixXf image(2, 3);  // (rows x cols)
  image << 0.0f, 1.0f, NAN, 0.5f, 0.0f, 1.0f;
  Canvas c(30, 20);
  c.DrawImage(image, {0, 0, 30, 20}, Colormap::Viridis(), 0.0, 1.0);
  EXPECT_EQ(c.GetPixel(0, 0), (Color{68, 1, 84}));      // value 0: first viridis stop
  EXPECT_EQ(c.GetPixel(15, 5), (Color{253, 231, 37}));  // value 1: last stop
  EXPECT_EQ(c.GetPixel(25, 5), kNanColor);
  EXPECT_EQ(c.GetPixel(9, 19), (Color{33, 145, 140}));  // 0.5: the middle stop
  EXPECT_EQ(c.GetPixel(9, 0), c.GetPixel(0, 9));        // one block of 10 x 10 pixels
  EXPECT_EQ(Colormap::Diverging().Map(0.0, -1.0, 1.0), (Color{247, 247, 247}));
  EXPECT_EQ(Colormap::Gray().At(0.5), (Color{128, 128, 128}));
}

TEST(Ticks, NiceStepsForSeveralRanges) {
  auto is_nice = [](double step) {
    const double m = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    return std::abs(m - 1.0) < 1e-9 || std::abs(m - 2.0) < 1e-9 || std::abs(m - 5.0) < 1e-9;
  };
  struct Case {
    double lo, hi, step;
    std::vector<std::string> labels;
  };
  const std::vector<Case> cases = {
      {0.0, 1.0, 0.2, {"0", "0.2", "0.4", "0.6", "0.8", "1"}},
      {0.0, 937.0, 200.0, {"0", "200", "400", "600", "800"}},
      {-3e-4, 5e-4, 2e-4, {"-2e-4", "0", "2e-4", "4e-4"}},
      {0.0, 5e7, 1e7, {"0", "10M", "20M", "30M", "40M", "50M"}},
      {1000.0, 2400.0, 200.0, {"1k", "1.2k", "1.4k", "1.6k", "1.8k", "2k", "2.2k", "2.4k"}},
  };
  for (const Case& c : cases) {
    const Ticks t = NiceTicks(c.lo, c.hi, c.labels.size() > 6 ? 8 : 6);
    EXPECT_TRUE(is_nice(t.step)) << t.step;
    EXPECT_NEAR(t.step, c.step, 1e-12 * c.step) << c.lo << ".." << c.hi;
    EXPECT_EQ(FormatTicks(t), c.labels) << c.lo << ".." << c.hi;
    for (double v : t.values) {
      EXPECT_GE(v, c.lo - 1e-12);
      EXPECT_LE(v, c.hi + 1e-12);
    }
  }
  // A constant range widens around the value and keeps it as a tick.
  const Ticks constant = NiceTicks(5.0, 5.0);
  EXPECT_LT(constant.lo, 5.0);
  EXPECT_GT(constant.hi, 5.0);
  EXPECT_GE(constant.values.size(), 3u);
  EXPECT_NE(std::find(constant.values.begin(), constant.values.end(), 5.0), constant.values.end());
  const Ticks zero = NiceTicks(0.0, 0.0);
  EXPECT_DOUBLE_EQ(zero.lo, -1.0);
  EXPECT_DOUBLE_EQ(zero.hi, 1.0);
  // Reversed and non-finite ranges.
  EXPECT_EQ(NiceTicks(1.0, 0.0).values, NiceTicks(0.0, 1.0).values);
  EXPECT_EQ(NiceTicks(NAN, INFINITY).values, NiceTicks(0.0, 1.0).values);
  EXPECT_EQ(FormatValue(0.012345), "0.0123");
  EXPECT_EQ(FormatValue(12345.0), "12.3k");
  EXPECT_EQ(FormatValue(-0.00025), "-2.5e-4");
}

TEST(Smoothing, DebiasedEmaSkipsNan) {
  const std::vector<double> y = {2.0, NAN, 4.0};
  const std::vector<double> s = SmoothEma(y, 0.5);
  EXPECT_DOUBLE_EQ(s[0], 2.0);  // debiased: the first value is itself
  EXPECT_TRUE(std::isnan(s[1]));
  // average = 0.5 * (0.5 * 2) + 0.5 * 4 = 2.5, debias 1 - 0.25 = 0.75.
  EXPECT_DOUBLE_EQ(s[2], 2.5 / 0.75);
  EXPECT_EQ(AutoSmoothing(5), 0.0);
  EXPECT_GT(AutoSmoothing(1000), 0.9);
}

TEST(MetricsCsv, ReadsColumnsAndToleratesATruncatedLastLine) {
  const fs::path dir = TempDir("csv");
  const fs::path csv = dir / "metrics.csv";
  WriteFile(csv,
            "iteration,env_steps,mean_reward,kl\n0,100,1.5,0.01\n1,200,,nan\n2,300,2.5,1e-3\n3,40");
  const MetricsTable t = ReadMetricsCsv(csv.string());
  EXPECT_EQ(t.names, (std::vector<std::string>{"iteration", "env_steps", "mean_reward", "kl"}));
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_EQ(t.Column("env_steps"), (std::vector<double>{100, 200, 300}));
  EXPECT_DOUBLE_EQ(t.Column("mean_reward")[0], 1.5);
  EXPECT_TRUE(std::isnan(t.Column("mean_reward")[1]));  // empty field
  EXPECT_TRUE(std::isnan(t.Column("kl")[1]));
  EXPECT_DOUBLE_EQ(t.Column("kl")[2], 1e-3);
  ASSERT_EQ(t.warnings.size(), 1u);
  EXPECT_NE(t.warnings[0].find("metrics.csv:5"), std::string::npos) << t.warnings[0];
  EXPECT_TRUE(t.Has("kl"));
  EXPECT_FALSE(t.Has("lr"));
  EXPECT_THROW(t.Column("lr"), std::runtime_error);
  fs::remove_all(dir);
}

TEST(MetricsCsv, MalformedMiddleLineNamesFileAndLine) {
  const fs::path dir = TempDir("bad");
  const fs::path csv = dir / "metrics.csv";
  auto message = [&](const std::string& text) {
    WriteFile(csv, text);
    try {
      ReadMetricsCsv(csv.string());
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string m = message("a,b\n1,2\n3\n5,6\n");
  EXPECT_NE(m.find(csv.string() + ":3"), std::string::npos) << m;
  EXPECT_NE(m.find("expected 2 fields, got 1"), std::string::npos) << m;
  m = message("a,b\n1,2\n3,x4\n5,6\n");
  EXPECT_NE(m.find(csv.string() + ":3"), std::string::npos) << m;
  EXPECT_NE(m.find("x4"), std::string::npos) << m;
  m = message("a,a\n1,2\n");
  EXPECT_NE(m.find("duplicate column \"a\""), std::string::npos) << m;
  m = message("");
  EXPECT_NE(m.find("empty file"), std::string::npos) << m;
  m = message("a,b\n1,2\n");
  EXPECT_EQ(m, "no error");
  fs::remove_all(dir);
  try {
    ReadMetricsCsv((dir / "metrics.csv").string());
    ADD_FAILURE() << "missing file read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "metrics.csv").string()), std::string::npos);
  }
}

TEST(Png, RoundTripsSizeAndPixelsAndLeavesNoTemporaryFile) {
  const fs::path dir = TempDir("png");
  Canvas c(37, 23, {10, 20, 30});
  c.SetPixel(0, 0, {255, 0, 0});
  c.SetPixel(36, 22, {0, 255, 0});
  c.SetPixel(5, 17, {1, 2, 3});
  const std::string path = (dir / "out.png").string();
  c.SavePng(path);
  const PngImage read = ReadPng(path);
  ASSERT_EQ(read.width, 37);
  ASSERT_EQ(read.height, 23);
  EXPECT_EQ(read.At(0, 0), (Color{255, 0, 0}));
  EXPECT_EQ(read.At(36, 22), (Color{0, 255, 0}));
  EXPECT_EQ(read.At(5, 17), (Color{1, 2, 3}));
  EXPECT_EQ(read.At(20, 10), (Color{10, 20, 30}));
  EXPECT_EQ(read.rgb, c.pixels());
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
  // An unwritable destination names the file.
  const std::string bad = (dir / "no_such_dir" / "x.png").string();
  try {
    c.SavePng(bad);
    ADD_FAILURE() << "saved into a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(LineChart, EmptyConstantAndNanSeriesRender) {
  Panel empty{"empty", "x", "y", {}};
  Panel constant{"constant", "x", "y", {}};
  constant.series = {{"", SeriesColor(0), {0, 1, 2}, {3, 3, 3}, {}, {}}};
  Panel with_nan{"nan", "x", "y", {}};
  with_nan.series = {{"a", SeriesColor(1), {0, 1, 2, 3}, {1, NAN, INFINITY, 2}, {}, {}},
                     {"b", SeriesColor(2), {0, 1}, {NAN, NAN}, {}, {}}};
  const Canvas c = RenderLineFigure({empty, constant, with_nan}, {"t", 3, 300, 200, 1});
  EXPECT_EQ(c.width(), 3 * 300 + 12);
  // The constant series is drawn in (nearly) its colour along one row of its panel.
  auto near = [](Color a, Color b) {
    return std::abs(a.r - b.r) <= 40 && std::abs(a.g - b.g) <= 40 && std::abs(a.b - b.b) <= 40;
  };
  int best_row_count = 0;
  for (int y = 0; y < c.height(); ++y) {
    int count = 0;
    for (int x = 300; x < 600; ++x) count += near(c.GetPixel(x + 6, y), SeriesColor(0));
    best_row_count = std::max(best_row_count, count);
  }
  EXPECT_GT(best_row_count, 150);  // a horizontal line across most of the 300-pixel panel
}

TEST(LineChart, ErrorBarsAreVerticalLinesAtTheirPointsWithinTheAxisRange) {
  // A constant series at y = 1 with bars of +-1 at x = 0 and 2: the bars span a column of the
  // series colour taller than the flat curve, and the y range grows to hold them.
  Panel bars{"bars", "x", "y", {}};
  bars.series = {{"", SeriesColor(0), {0, 1, 2}, {1, 1, 1}, {0, NAN, 0}, {2, NAN, 2}}};
  Panel plain = bars;
  plain.series[0].lower.clear();
  plain.series[0].upper.clear();
  auto tallest_column = [](const Canvas& c) {
    int best = 0;
    for (int x = 0; x < c.width(); ++x) {
      int count = 0;
      for (int y = 0; y < c.height(); ++y) {
        const Color p = c.GetPixel(x, y), want = SeriesColor(0);
        count += std::abs(p.r - want.r) <= 60 && std::abs(p.g - want.g) <= 60 &&
                 std::abs(p.b - want.b) <= 60;
      }
      best = std::max(best, count);
    }
    return best;
  };
  const int with_bars = tallest_column(RenderLineFigure({bars}, {"", 1, 300, 200, 1}));
  const int without = tallest_column(RenderLineFigure({plain}, {"", 1, 300, 200, 1}));
  EXPECT_LT(without, 10);     // a flat line: a few pixels per column
  EXPECT_GT(with_bars, 100);  // the bar spans most of the plot's height (range 0..2)
}

TEST(ImageGrid, HeightmapTopViewAndTileRange) {
  // nx = 3 (forward), ny = 2 (left): index iy * nx + ix.
  Eigen::VectorXd h(6);
  h << 0, 1, 2, 10, 11, 12;
  const Eigen::MatrixXf image = HeightmapImage(h, 3, 2);
  ASSERT_EQ(image.rows(), 3);
  ASSERT_EQ(image.cols(), 2);
  EXPECT_EQ(image(0, 0), 12.0f);  // front-left
  EXPECT_EQ(image(0, 1), 2.0f);   // front-right
  EXPECT_EQ(image(2, 1), 0.0f);   // rear-right
  EXPECT_THROW(HeightmapImage(h, 4, 2), std::invalid_argument);
  ImageTile tile{"e", image.array() - 5.0f, &Colormap::Diverging()};
  tile.symmetric = true;
  double lo, hi;
  TileRange(tile, &lo, &hi);
  EXPECT_DOUBLE_EQ(lo, -7.0);
  EXPECT_DOUBLE_EQ(hi, 7.0);
  const Canvas c = RenderImageGrid({tile, {"raw", image}}, {"", 0, {"row"}});
  EXPECT_GT(c.width(), 2 * 240 / 3 * 2);
}

TEST(TrainingFigures, WritesTrainingAndRewardPngsFromASyntheticRun) {
  const fs::path dir = TempDir("run");
  std::string csv =
      "iteration,env_steps,steps_per_s,mean_reward,mean_episode_length_s,fall_rate,terrain_level,"
      "loss/surrogate,loss/value,kl,lr,action_std,collect_s,update_s,error/lin_vel,error/ang_vel,"
      "reward/track_lin_vel,reward/action_rate,end/time_out\n";
  for (int i = 0; i < 120; ++i) {
    const double t = i / 120.0;
    csv += std::to_string(i) + "," + std::to_string((i + 1) * 24576) + ",30000," +
           std::to_string(10 * t + std::sin(i)) + "," + std::to_string(2 + 18 * t) + "," +
           std::to_string(1 - t) + ",0," + std::to_string(-0.01 * std::cos(i)) + "," +
           std::to_string(5 * (1 - t)) + ",0.01,0.001,1.0,0.6,0.3," + std::to_string(1 - 0.8 * t) +
           "," + std::to_string(0.9 - 0.5 * t) + "," + std::to_string(t) + ",-0.1," +
           std::to_string(t) + "\n";
  }
  csv += "120,2973";  // the row a killed run was writing
  WriteFile(dir / "metrics.csv", csv);
  const std::vector<std::string> written =
      WriteTrainingFigures(dir.string(), (dir / "plots").string());
  ASSERT_EQ(written.size(), 2u);
  EXPECT_EQ(written[0], (dir / "plots" / "training.png").string());
  EXPECT_EQ(written[1], (dir / "plots" / "rewards.png").string());
  const PngImage training = ReadPng(written[0]);
  EXPECT_EQ(training.width, 4 * 560 + 24);  // four columns of panels
  EXPECT_GT(training.height, 3 * 390);      // 13 panels: four rows
  const PngImage rewards = ReadPng(written[1]);
  EXPECT_EQ(rewards.width, 2 * 560 + 24);  // two reward terms: one row of two
  const MetricsTable table = ReadMetricsCsv((dir / "metrics.csv").string());
  const std::vector<Panel> panels = TrainingPanels(table);
  std::vector<std::string> titles;
  for (const Panel& p : panels) titles.push_back(p.title);
  EXPECT_EQ(titles,
            (std::vector<std::string>{"mean reward", "episode length", "velocity tracking error",
                                      "terrain level", "fall rate", "surrogate loss", "value loss",
                                      "KL divergence", "learning rate", "action std",
                                      "iteration time", "throughput", "episode ends"}));
  EXPECT_EQ(panels[0].x_label, "env steps");
  EXPECT_EQ(panels[2].series.size(), 2u);
  // A run killed before its first row: a header only still gives a figure, its panels empty.
  const fs::path fresh = dir / "fresh";
  fs::create_directories(fresh);
  WriteFile(fresh / "metrics.csv", "iteration,env_steps,mean_reward\n");
  const std::vector<std::string> fresh_written =
      WriteTrainingFigures(fresh.string(), fresh.string());
  ASSERT_EQ(fresh_written.size(), 1u);  // no reward/ columns: no rewards.png
  EXPECT_EQ(ReadPng(fresh_written[0]).width, 560 + 24);
  // Without the run's metrics the error names the expected path.
  try {
    WriteTrainingFigures((dir / "plots").string(), (dir / "plots").string());
    ADD_FAILURE() << "no error without metrics.csv";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "plots" / "metrics.csv").string()),
              std::string::npos);
  }
  fs::remove_all(dir);
}

TEST(RunComparison, OneCurvePerRunPerSharedMetricAndPerTerrainType) {
  const fs::path dir = TempDir("compare");
  // Run a: 3 rows with two terrain types; run b (a bare CSV file): 2 rows, one type, no errors.
  fs::create_directories(dir / "stage_a");
  WriteFile(dir / "stage_a" / "metrics.csv",
            "iteration,env_steps,elapsed_s,mean_reward,error/lin_vel,level/stairs_up,level/flat\n"
            "1,100,1.5,1,0.5,0,1\n2,200,3.0,2,0.4,1,2\n3,300,4.5,3,0.3,1,3\n");
  WriteFile(dir / "b.csv",
            "iteration,env_steps,elapsed_s,mean_reward,level/stairs_up\n1,50,1,5,2\n2,100,2,6,3\n");
  std::vector<ComparedRun> runs = {ReadComparedRun((dir / "stage_a").string()),
                                   ReadComparedRun((dir / "b.csv").string())};
  EXPECT_EQ(runs[0].label, "stage_a");
  EXPECT_EQ(runs[1].label, "b");
  const std::vector<Panel> panels = ComparisonPanels(runs, "env_steps");
  std::vector<std::string> titles;
  for (const Panel& p : panels) titles.push_back(p.title + ":" + std::to_string(p.series.size()));
  EXPECT_EQ(titles, (std::vector<std::string>{"mean reward:2", "linear velocity error:1",
                                              "level: stairs_up:2", "level: flat:1"}));
  EXPECT_EQ(panels[0].series[1].name, "b");
  EXPECT_EQ(panels[0].series[1].x, (std::vector<double>{50, 100}));
  EXPECT_NE(panels[0].series[0].color, panels[0].series[1].color);
  EXPECT_EQ(ComparisonPanels(runs, "elapsed_s")[0].series[0].x,
            (std::vector<double>{1.5, 3.0, 4.5}));
  EXPECT_THROW(ComparisonPanels(runs, "steps"), std::invalid_argument);

  const std::string png = (dir / "out" / "comparison.png").string();
  WriteComparisonFigure({(dir / "stage_a").string(), (dir / "b.csv").string()}, {"A", "B"},
                        "env_steps", png);
  EXPECT_EQ(ReadPng(png).width, 4 * 560 + 24);
  EXPECT_THROW(WriteComparisonFigure({(dir / "stage_a").string(), (dir / "b.csv").string()},
                                     {"only one"}, "env_steps", png),
               std::invalid_argument);
  try {
    ReadComparedRun((dir / "missing").string());
    ADD_FAILURE() << "no error for a missing run";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "missing" / "metrics.csv").string()),
              std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// hmloco plot EVAL_DIR ...: the per-cell errors of eval.json, one row per evaluation; a file
// without them, or with another grid, is an error naming the file and the field.
TEST(EvalCellErrors, ReadsTheGridAndComparesEvaluations) {
  const fs::path dir = TempDir("cells");
  auto write_eval = [&](const std::string& name, int nx, int ny, double hot_cm,
                        bool with_large = true) {
    fs::create_directories(dir / name);
    std::ostringstream mae, bias;
    for (int k = 0; k < nx * ny; ++k) {
      const double v = k == nx * ny - 1 ? hot_cm : 1.0;  // the front-left cell is hot
      mae << (k ? "," : "") << v;
      bias << (k ? "," : "") << -0.5 * v;
    }
    std::ostringstream json;
    json << "{\"heightmap_error_cells\": {\"nx\": " << nx << ", \"ny\": " << ny
         << ", \"all\": {\"steps\": 10, \"mae_cm\": [" << mae.str() << "], \"bias_cm\": ["
         << bias.str() << "]" << (with_large ? ", \"large_error_percent\": [" + mae.str() + "]" : "")
         << "}}}";
    WriteFile(dir / name / "eval.json", json.str());
  };
  write_eval("eds", 3, 2, 6.0);
  write_eval("noisy", 3, 2, 1.0);
  write_eval("before_large_errors", 3, 2, 1.0, /*with_large=*/false);
  write_eval("other_grid", 2, 2, 1.0);
  WriteFile(dir / "blind.json", "{\"fall_rate\": 0.1}");
  fs::create_directories(dir / "blind");
  fs::copy_file(dir / "blind.json", dir / "blind" / "eval.json");

  EXPECT_TRUE(IsEvalOutput((dir / "eds").string()));
  EXPECT_TRUE(IsEvalOutput((dir / "eds" / "eval.json").string()));
  EXPECT_FALSE(IsEvalOutput(dir.string()));
  const EvalCellErrors e = ReadEvalCellErrors((dir / "eds").string());
  EXPECT_EQ(e.nx, 3);
  EXPECT_EQ(e.ny, 2);
  EXPECT_EQ(e.all.label, "eds");
  EXPECT_DOUBLE_EQ(e.all.cell_mae_cm[5], 6.0);
  EXPECT_DOUBLE_EQ(e.all.cell_bias_cm[5], -3.0);
  // Front-left is the top-left pixel of the top view (HeightmapImage).
  EXPECT_FLOAT_EQ(HeightmapImage(e.all.cell_mae_cm, 3, 2)(0, 0), 6.0f);

  const std::string one = (dir / "one.png").string(), two = (dir / "two.png").string();
  WriteCellErrorComparison({(dir / "eds").string()}, {}, one);
  WriteCellErrorComparison({(dir / "eds").string(), (dir / "noisy").string()}, {"EDS", "2 cm"},
                           two);
  EXPECT_GT(ReadPng(two).height, ReadPng(one).height);  // a row per evaluation
  EXPECT_DOUBLE_EQ(e.all.cell_large_percent[5], 6.0);
  EXPECT_EQ(e.all.large_title, "|error| > 5 cm (%)");
  // An eval without the large-error share: its row, and so every row, has two tiles.
  EXPECT_TRUE(ReadEvalCellErrors((dir / "before_large_errors").string())
                  .all.cell_large_percent.size() == 0);
  const CellErrorGroup old_eval = ReadEvalCellErrors((dir / "before_large_errors").string()).all;
  EXPECT_LT(CellErrorGroupsFigure({e.all, old_eval}, 3, 2, "").width(),
            CellErrorGroupsFigure({e.all, e.all}, 3, 2, "").width());

  auto error_of = [](auto&& f) {
    try {
      f();
    } catch (const std::exception& ex) {
      return std::string(ex.what());
    }
    return std::string("no error");
  };
  const std::string blind = error_of([&] { ReadEvalCellErrors((dir / "blind").string()); });
  EXPECT_NE(blind.find((dir / "blind" / "eval.json").string()), std::string::npos) << blind;
  EXPECT_NE(blind.find("heightmap_error_cells"), std::string::npos) << blind;
  const std::string grids = error_of([&] {
    WriteCellErrorComparison({(dir / "eds").string(), (dir / "other_grid").string()}, {}, two);
  });
  EXPECT_NE(grids.find("other_grid"), std::string::npos) << grids;
  EXPECT_NE(grids.find("2 x 2"), std::string::npos) << grids;
  EXPECT_THROW(WriteCellErrorComparison({(dir / "eds").string()}, {"a", "b"}, two),
               std::invalid_argument);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hmloco::plot
