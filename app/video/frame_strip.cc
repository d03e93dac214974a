#include "app/video/frame_strip.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hmloco::app {

FrameStrip::FrameStrip(int width, int height, int count, int total_frames, int downscale)
    : width_(width), height_(height), downscale_(downscale) {
  if (width <= 0 || height <= 0 || count <= 0 || downscale <= 0 || count > total_frames ||
      width / std::max(downscale, 1) == 0 || height / std::max(downscale, 1) == 0) {
    throw std::invalid_argument(
        "frame strip: need positive sizes, 1 <= count <= total frames and a downscale that "
        "leaves pixels; got " +
        std::to_string(width) + " x " + std::to_string(height) + ", " + std::to_string(count) +
        " of " + std::to_string(total_frames) + " frames, downscale " + std::to_string(downscale));
  }
  tile_w_ = width / downscale;
  tile_h_ = height / downscale;
  for (int k = 0; k < count; ++k) {
    const int index = count == 1 ? (total_frames - 1) / 2
                                 : static_cast<int>(std::lround(static_cast<double>(k) *
                                                                (total_frames - 1) / (count - 1)));
    indices_.push_back(index);
  }
  tiles_.assign(count, std::vector<unsigned char>(static_cast<size_t>(tile_w_) * tile_h_ * 3, 0));
}

bool FrameStrip::Offer(int index, const unsigned char* rgb) {
  const auto it = std::lower_bound(indices_.begin(), indices_.end(), index);
  if (it == indices_.end() || *it != index) return false;
  std::vector<unsigned char>& tile = tiles_[it - indices_.begin()];
  const int s = downscale_;
  const double inv = 1.0 / (s * s);
  for (int r = 0; r < tile_h_; ++r) {
    for (int c = 0; c < tile_w_; ++c) {
      for (int k = 0; k < 3; ++k) {
        int sum = 0;
        for (int dr = 0; dr < s; ++dr) {
          const unsigned char* row = rgb + (static_cast<size_t>(r * s + dr) * width_ + c * s) * 3;
          for (int dc = 0; dc < s; ++dc) sum += row[dc * 3 + k];
        }
        tile[(static_cast<size_t>(r) * tile_w_ + c) * 3 + k] =
            static_cast<unsigned char>(std::lround(sum * inv));
      }
    }
  }
  return true;
}

plot::Canvas FrameStrip::Compose() const {
  const int n = static_cast<int>(tiles_.size());
  plot::Canvas canvas(n * tile_w_ + (n - 1) * kGap, tile_h_, plot::kWhite);
  for (int t = 0; t < n; ++t) {
    const int x0 = t * (tile_w_ + kGap);
    const unsigned char* p = tiles_[t].data();
    for (int r = 0; r < tile_h_; ++r) {
      for (int c = 0; c < tile_w_; ++c, p += 3) canvas.SetPixel(x0 + c, r, {p[0], p[1], p[2]});
    }
  }
  return canvas;
}

void FrameStrip::Save(const std::string& path) const { Compose().SavePng(path); }

}  // namespace hmloco::app
