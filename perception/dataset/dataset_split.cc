#include "perception/dataset/dataset_split.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "envs/random.h"

namespace hmloco {

const char* DatasetSplitName(DatasetSplit split) {
  switch (split) {
    case DatasetSplit::kTrain:
      return "train";
    case DatasetSplit::kVal:
      return "val";
    case DatasetSplit::kTest:
      return "test";
  }
  return "?";
}

const std::vector<int>& EpisodeSplit::of(DatasetSplit split) const {
  switch (split) {
    case DatasetSplit::kTrain:
      return train;
    case DatasetSplit::kVal:
      return val;
    case DatasetSplit::kTest:
      break;
  }
  return test;
}

EpisodeSplit MakeEpisodeSplit(int n, double train_share, double val_share, uint64_t seed) {
  std::vector<int> ids(std::max(n, 0));
  std::iota(ids.begin(), ids.end(), 0);
  Rng rng(seed);
  for (int i = n - 1; i > 0; --i) std::swap(ids[i], ids[rng.UniformInt(i + 1)]);  // Fisher-Yates
  const double test_share = 1.0 - train_share - val_share;
  int n_val = static_cast<int>(std::lround(val_share * n));
  int n_test = n - static_cast<int>(std::lround(train_share * n)) - n_val;
  if (n >= 3 && val_share > 0 && n_val == 0) n_val = 1;
  if (n >= 3 && test_share > 1e-9 && n_test <= 0) n_test = 1;
  n_test = std::clamp(n_test, 0, n - n_val);
  const int n_train = n - n_val - n_test;
  EpisodeSplit split;
  split.train.assign(ids.begin(), ids.begin() + n_train);
  split.val.assign(ids.begin() + n_train, ids.begin() + n_train + n_val);
  split.test.assign(ids.begin() + n_train + n_val, ids.end());
  for (auto* v : {&split.train, &split.val, &split.test}) std::sort(v->begin(), v->end());
  return split;
}

}  // namespace hmloco
