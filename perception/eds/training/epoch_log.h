// What both training stages report after every epoch: the stats passed to the caller's progress
// callback, and the metrics CSV (one row per epoch, flushed as written so a killed run keeps its
// rows).
#pragma once

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace hmloco::eds {

struct EpochStats {
  int epoch = 0, epochs = 0;  // 1-based
  double train_loss = 0, val_loss = 0;
  double lr = 0;                     // the rate this epoch trained with
  double seconds = 0;                // this epoch, training + validation (wall)
  double elapsed = 0;                // since training started (wall)
  double eta = 0;                    // remaining, from the mean epoch time so far
  bool best = false;                 // lowest validation loss so far (the model file was written)
  double val_mae = 0, val_rmse = 0;  // stage 2: heightmap errors (m); stage 1: 0
};

using EpochCallback = std::function<void(const EpochStats&)>;

class EpochCsv {
 public:
  // Writes the header: epoch,train_loss,val_loss,lr,seconds[,val_mae_cm,val_rmse_cm].
  // Throws std::runtime_error naming the file when it cannot be created.
  EpochCsv(const std::string& path, bool heightmap_errors);
  ~EpochCsv();
  EpochCsv(const EpochCsv&) = delete;
  EpochCsv& operator=(const EpochCsv&) = delete;
  void Write(const EpochStats& stats);

 private:
  std::FILE* file_ = nullptr;
  bool heightmap_errors_ = false;
};

}  // namespace hmloco::eds
