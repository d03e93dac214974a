// A tiny synthetic perception dataset for the EDS command tests.
#pragma once

#include <cmath>
#include <string>

#include "perception/dataset/dataset_writer.h"
#include "tests/perception/builtin_layout.h"

namespace hmloco::app {

// 8 episodes of 10 frames of smooth synthetic frames (12 x 16 depth, 8 x 24 range, 5 x 4 grid).
inline void WriteTinyDataset(const std::string& path) {
  DatasetMetadata meta;
  meta.layout = BuiltinLayout(12, 16, 8, 24, 5, 4);
  meta.sequence_length = 10;
  meta.terrain_types = {"flat"};
  meta.sensors_config = "{}";
  const DatasetLayout& l = meta.layout;
  DatasetWriter writer(path, meta, {1, 4});
  EpisodeBuffer b;
  b.Allocate(l, 10);
  for (int e = 0; e < 8; ++e) {
    b.Clear();
    for (int f = 0; f < 10; ++f) {
      const double phase = 0.3 * f + 0.7 * e;
      const ImageChannel &depth = l.Image(kDepthImage), &range = l.Image(kRangeImage);
      for (int i = 0; i < depth.size(); ++i) {
        b.image(kDepthImage)[f * depth.size() + i] =
            static_cast<float>(1.2 + 0.4 * std::sin(0.5 * (i % depth.cols) + phase));
      }
      for (int i = 0; i < range.size(); ++i) {
        b.image(kRangeImage)[f * range.size() + i] =
            static_cast<float>(1.5 + 0.3 * std::cos(0.25 * (i % range.cols) + phase));
        b.image(kRangeMaskImage)[f * range.size() + i] = 1;
      }
      for (int i = 0; i < 15; ++i) b.state[f * 15 + i] = static_cast<float>(std::sin(phase + i));
      for (int i = 0; i < l.grid_size(); ++i) {
        b.heightmap[f * l.grid_size() + i] =
            static_cast<float>(0.05 * std::sin(0.8 * (i % l.grid.nx) + phase));
      }
      ++b.frames;
    }
    writer.AppendEpisode(b);
  }
  writer.Finish(0.75, 0.125, 1);
}

}  // namespace hmloco::app
