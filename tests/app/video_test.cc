// VideoWriter through the ffmpeg binary (checked with ffprobe: codec, size, frame count, pixel
// values), the atomic finish, clear errors for a missing ffmpeg and a failing encoder, and the
// frame strip's choice of frames, downscaling and PNG.
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/video/frame_strip.h"
#include "app/video/video_writer.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

class VideoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hmloco_video_test_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

std::string ReadCommand(const std::string& cmd) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  char buf[256];
  while (pipe && fgets(buf, sizeof(buf), pipe.get())) out += buf;
  return out;
}

// Frame k of a synthetic clip: a flat colour that changes with k, so frames are distinct.
std::vector<unsigned char> SyntheticFrame(int w, int h, int k) {
  std::vector<unsigned char> rgb(static_cast<size_t>(w) * h * 3);
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      unsigned char* p = &rgb[(static_cast<size_t>(r) * w + c) * 3];
      p[0] = static_cast<unsigned char>(20 * k);
      p[1] = r < h / 2 ? 200 : 40;  // top half bright green: row order survives encoding
      p[2] = 100;
    }
  }
  return rgb;
}

TEST_F(VideoTest, WritesAnH264Mp4WithTheRightSizeAndFrameCount) {
  ASSERT_FALSE(VideoWriter::FindExecutable("ffprobe").empty()) << "ffprobe (FFmpeg) missing";
  const std::string path = Path("clip.mp4");
  {
    VideoWriter video(path, 64, 48, 25);
    for (int k = 0; k < 10; ++k) {
      video.Write(SyntheticFrame(64, 48, k).data());
      EXPECT_FALSE(fs::exists(path));  // nothing at the final path until Close
    }
    EXPECT_EQ(video.frames(), 10);
    video.Close();
  }
  ASSERT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp.mp4"));
  EXPECT_FALSE(fs::exists(path + ".tmp.log"));
  const std::string probe = ReadCommand(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,nb_read_frames,pix_fmt,r_frame_rate -of "
      "default=noprint_wrappers=1 '" +
      path + "'");
  EXPECT_NE(probe.find("codec_name=h264"), std::string::npos) << probe;
  EXPECT_NE(probe.find("width=64"), std::string::npos) << probe;
  EXPECT_NE(probe.find("height=48"), std::string::npos) << probe;
  EXPECT_NE(probe.find("pix_fmt=yuv420p"), std::string::npos) << probe;
  EXPECT_NE(probe.find("r_frame_rate=25/1"), std::string::npos) << probe;
  EXPECT_NE(probe.find("nb_read_frames=10"), std::string::npos) << probe;

  // Decoded frame 5: red 100, green 200 on top / 40 below, blue 100, within lossy tolerance.
  const std::string raw =
      ReadCommand("ffmpeg -v error -i '" + path +
                  "' -vf 'select=eq(n\\,5)' -vframes 1 -f rawvideo -pix_fmt rgb24 -");
  ASSERT_EQ(raw.size(), 64u * 48 * 3);
  auto at = [&](int r, int c, int k) {
    return static_cast<unsigned char>(raw[(r * 64 + c) * 3 + k]);
  };
  EXPECT_NEAR(at(10, 30, 0), 100, 12);
  EXPECT_NEAR(at(10, 30, 1), 200, 12);
  EXPECT_NEAR(at(40, 30, 1), 40, 12);
  EXPECT_NEAR(at(40, 30, 2), 100, 12);
}

TEST_F(VideoTest, OddSizesArePaddedToEven) {
  const std::string path = Path("odd.mp4");
  VideoWriter video(path, 33, 21, 10);
  for (int k = 0; k < 3; ++k) video.Write(SyntheticFrame(33, 21, k).data());
  video.Close();
  const std::string probe = ReadCommand(
      "ffprobe -v error -show_entries stream=width,height -of "
      "default=noprint_wrappers=1 '" +
      path + "'");
  EXPECT_NE(probe.find("width=34"), std::string::npos) << probe;
  EXPECT_NE(probe.find("height=22"), std::string::npos) << probe;
}

TEST_F(VideoTest, MissingFfmpegGivesAClearError) {
  for (const std::string& ffmpeg : {std::string("hmloco-no-such-ffmpeg"), Path("nope/ffmpeg")}) {
    VideoOptions options;
    options.ffmpeg = ffmpeg;
    try {
      VideoWriter video(Path("x.mp4"), 64, 48, 25, options);
      FAIL() << "expected an error for " << ffmpeg;
    } catch (const std::runtime_error& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("ffmpeg not found"), std::string::npos) << msg;
      EXPECT_NE(msg.find(ffmpeg), std::string::npos) << msg;
    }
  }
  EXPECT_FALSE(fs::exists(Path("x.mp4.tmp.mp4")));
  EXPECT_TRUE(VideoWriter::FindExecutable("sh").size() > 0);
}

TEST_F(VideoTest, EncoderFailureLeavesNothingAtThePath) {
  // An unknown x264 preset makes ffmpeg exit at once: the error carries its message, and no
  // file (final or temporary) remains.
  const std::string path = Path("bad.mp4");
  VideoOptions options;
  options.preset = "no-such-preset";
  try {
    VideoWriter video(path, 64, 48, 25, options);
    const auto frame = SyntheticFrame(64, 48, 0);
    for (int k = 0; k < 200; ++k) video.Write(frame.data());
    video.Close();
    FAIL() << "expected ffmpeg to fail";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ffmpeg"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp.mp4"));
  EXPECT_FALSE(fs::exists(path + ".tmp.log"));
}

TEST_F(VideoTest, AbandonedOrEmptyVideosLeaveNoFile) {
  const std::string path = Path("abandoned.mp4");
  {
    VideoWriter video(path, 64, 48, 25);
    video.Write(SyntheticFrame(64, 48, 0).data());
  }  // destroyed without Close
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp.mp4"));
  VideoWriter empty(path, 64, 48, 25);
  EXPECT_THROW(empty.Close(), std::runtime_error);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_THROW(VideoWriter(Path("missing_dir/v.mp4"), 64, 48, 25), std::runtime_error);
  EXPECT_THROW(VideoWriter(path, 0, 48, 25), std::invalid_argument);
}

TEST(FrameStrip, ChoosesEvenlySpacedFramesIncludingFirstAndLast) {
  EXPECT_EQ(FrameStrip(8, 6, 5, 101).indices(), (std::vector<int>{0, 25, 50, 75, 100}));
  EXPECT_EQ(FrameStrip(8, 6, 1, 11).indices(), (std::vector<int>{5}));
  EXPECT_EQ(FrameStrip(8, 6, 3, 3).indices(), (std::vector<int>{0, 1, 2}));
  EXPECT_THROW(FrameStrip(8, 6, 4, 3), std::invalid_argument);
  EXPECT_THROW(FrameStrip(8, 6, 2, 10, 9), std::invalid_argument);
}

TEST_F(VideoTest, FrameStripDownscalesAndSavesAPng) {
  // 3 frames of 4 x 2 shrunk by 2: each tile 2 x 1, the mean of 2 x 2 blocks.
  FrameStrip strip(4, 2, 3, 5, 2);
  ASSERT_EQ(strip.indices(), (std::vector<int>{0, 2, 4}));
  std::vector<unsigned char> frame(4 * 2 * 3);
  for (int f = 0; f < 5; ++f) {
    for (int r = 0; r < 2; ++r) {
      for (int c = 0; c < 4; ++c) {
        unsigned char* p = &frame[(r * 4 + c) * 3];
        p[0] = static_cast<unsigned char>(10 * f);
        p[1] = static_cast<unsigned char>(c * 40 + r * 20);  // block means 30 and 110
        p[2] = 7;
      }
    }
    EXPECT_EQ(strip.Offer(f, frame.data()), f % 2 == 0);
  }
  const std::string path = Path("strip.png");
  strip.Save(path);
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_file(&image, path.c_str())) << image.message;
  image.format = PNG_FORMAT_RGB;
  const int w = 3 * 2 + 2 * FrameStrip::kGap;
  ASSERT_EQ(static_cast<int>(image.width), w);
  ASSERT_EQ(static_cast<int>(image.height), 1);
  std::vector<unsigned char> px(PNG_IMAGE_SIZE(image));
  ASSERT_TRUE(png_image_finish_read(&image, nullptr, px.data(), 0, nullptr));
  for (int t = 0; t < 3; ++t) {
    const int x0 = t * (2 + FrameStrip::kGap);
    EXPECT_EQ(px[x0 * 3 + 0], 20 * t * 1);  // frame 2t: red 10 * 2t
    EXPECT_EQ(px[x0 * 3 + 1], 30);
    EXPECT_EQ(px[(x0 + 1) * 3 + 1], 110);
    EXPECT_EQ(px[x0 * 3 + 2], 7);
  }
  EXPECT_EQ(px[2 * 3], 255);  // the white gap after the first tile
}

}  // namespace
}  // namespace hmloco::app
