// A frame strip: evenly spaced frames of a video side by side in one PNG (first and last frame
// included), for documents where a video cannot play.
#pragma once

#include <string>
#include <vector>

#include "app/plot/canvas.h"

namespace hmloco::app {

class FrameStrip {
 public:
  // Keeps `count` of `total_frames` frames of (width x height), each shrunk by the integer
  // `downscale` (mean of downscale x downscale pixels). Throws std::invalid_argument for
  // non-positive sizes or count, count > total_frames, or a downscale that leaves no pixel.
  FrameStrip(int width, int height, int count, int total_frames, int downscale = 1);

  // Keeps frame `index` (0-based, (height x width x 3) RGB, top row first) when it is one of
  // the chosen frames; returns whether it was.
  bool Offer(int index, const unsigned char* rgb);

  // The chosen frame indices, increasing.
  const std::vector<int>& indices() const { return indices_; }
  // The strip: the kept frames left to right with a white gap of `kGap` pixels; frames never
  // offered stay black.
  plot::Canvas Compose() const;
  // Compose() written as PNG (atomic: a temporary file renamed over path).
  void Save(const std::string& path) const;

  static constexpr int kGap = 4;
  int tile_width() const { return tile_w_; }
  int tile_height() const { return tile_h_; }

 private:
  int width_, height_, downscale_, tile_w_, tile_h_;
  std::vector<int> indices_;
  std::vector<std::vector<unsigned char>> tiles_;  // per chosen frame (tile_h x tile_w x 3)
};

}  // namespace hmloco::app
