// The train / validation / test split of the perception dataset, made by episode (never by
// frame, so no two splits share a sequence's neighbouring frames) and seeded.
#pragma once

#include <cstdint>
#include <vector>

namespace hmloco {

enum class DatasetSplit { kTrain, kVal, kTest };
const char* DatasetSplitName(DatasetSplit split);  // "train" | "val" | "test"

struct EpisodeSplit {
  std::vector<int> train, val, test;  // episode ids, each sorted ascending
  const std::vector<int>& of(DatasetSplit split) const;
};

// Shuffles episode ids 0..num_episodes-1 with `seed` and cuts them into round(train_share * n)
// train and round(val_share * n) validation episodes, the rest test. With n >= 3 and non-zero
// shares, validation and test each get at least one episode.
EpisodeSplit MakeEpisodeSplit(int num_episodes, double train_share, double val_share,
                              uint64_t seed);

}  // namespace hmloco
