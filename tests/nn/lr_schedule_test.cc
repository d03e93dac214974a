// ReduceLrOnPlateau against sequences traced by hand through torch's rules (lr_schedule.h).
#include "policy/nn/lr_schedule.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace hmloco::nn {
namespace {

std::vector<double> StepAll(ReduceLrOnPlateau& s, const std::vector<double>& metrics) {
  std::vector<double> lrs;
  for (double m : metrics) lrs.push_back(s.Step(m));
  return lrs;
}

void ExpectLrs(const std::vector<double>& got, const std::vector<double>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) EXPECT_DOUBLE_EQ(got[i], want[i]) << "epoch " << i;
}

TEST(ReduceLrOnPlateauTest, RelativeThresholdAndPatience) {
  ReduceLrOnPlateau s(1.0, {.factor = 0.5, .patience = 2, .threshold = 0.1});
  // 9.5 and 9.2 and 9.1 are not below 10 * 0.9: three bad epochs > patience 2 -> halve. 8.0 is
  // below 9.0 (best 10 * 0.9): new best; then three more bad epochs -> halve again.
  ExpectLrs(StepAll(s, {10, 9.5, 9.2, 9.1, 8.0, 8.0, 8.0, 8.0}),
            {1, 1, 1, 0.5, 0.5, 0.5, 0.5, 0.25});
  EXPECT_DOUBLE_EQ(s.best(), 8.0);
  EXPECT_EQ(s.num_reductions(), 2);
}

TEST(ReduceLrOnPlateauTest, CooldownAndMinLr) {
  ReduceLrOnPlateau s(1.0, {.factor = 0.1,
                            .patience = 0,
                            .threshold = 0.0,
                            .threshold_mode = "abs",
                            .cooldown = 2,
                            .min_lr = 0.005});
  // Reductions at epochs 1, 4 and 7; two cooldown epochs after each; the fourth would go below
  // min_lr and equals the current rate, so it is no reduction.
  ExpectLrs(StepAll(s, {5, 5, 5, 5, 5, 4, 5, 5, 5, 5, 5}),
            {1, 0.1, 0.1, 0.1, 0.01, 0.01, 0.01, 0.005, 0.005, 0.005, 0.005});
  EXPECT_EQ(s.num_reductions(), 3);
  EXPECT_DOUBLE_EQ(s.best(), 4.0);
}

TEST(ReduceLrOnPlateauTest, ModeMaxAndStateRoundTrip) {
  ReduceLrOnPlateau s(
      0.1,
      {.mode = "max", .factor = 0.5, .patience = 1, .threshold = 0.0, .threshold_mode = "abs"});
  ExpectLrs(StepAll(s, {0.5, 0.6, 0.6, 0.55}), {0.1, 0.1, 0.1, 0.05});
  ReduceLrOnPlateau restored(1.0, s.options());
  restored.set_state(s.state());
  EXPECT_DOUBLE_EQ(restored.Step(0.6), s.Step(0.6));
  EXPECT_DOUBLE_EQ(restored.Step(0.6), s.Step(0.6));
  EXPECT_DOUBLE_EQ(restored.lr(), 0.025);
}

TEST(ReduceLrOnPlateauTest, RejectsBadOptions) {
  EXPECT_THROW(ReduceLrOnPlateau(1.0, {.mode = "lowest"}), std::invalid_argument);
  EXPECT_THROW(ReduceLrOnPlateau(1.0, {.factor = 1.0}), std::invalid_argument);
  EXPECT_THROW(ReduceLrOnPlateau(1.0, {.patience = -1}), std::invalid_argument);
  EXPECT_THROW(ReduceLrOnPlateau(1.0, {.threshold_mode = "pct"}), std::invalid_argument);
  EXPECT_THROW(ReduceLrOnPlateau(0.0), std::invalid_argument);
}

}  // namespace
}  // namespace hmloco::nn
