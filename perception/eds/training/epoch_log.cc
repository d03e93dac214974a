#include "perception/eds/training/epoch_log.h"

#include <stdexcept>

namespace hmloco::eds {

EpochCsv::EpochCsv(const std::string& path, bool heightmap_errors)
    : heightmap_errors_(heightmap_errors) {
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) throw std::runtime_error(path + ": cannot create the metrics file");
  std::fprintf(file_, "epoch,train_loss,val_loss,lr,seconds%s\n",
               heightmap_errors_ ? ",val_mae_cm,val_rmse_cm" : "");
  std::fflush(file_);
}

EpochCsv::~EpochCsv() {
  if (file_ != nullptr) std::fclose(file_);
}

void EpochCsv::Write(const EpochStats& s) {
  std::fprintf(file_, "%d,%.9g,%.9g,%.6g,%.3f", s.epoch, s.train_loss, s.val_loss, s.lr, s.seconds);
  if (heightmap_errors_) std::fprintf(file_, ",%.6g,%.6g", 100 * s.val_mae, 100 * s.val_rmse);
  std::fprintf(file_, "\n");
  std::fflush(file_);
}

}  // namespace hmloco::eds
