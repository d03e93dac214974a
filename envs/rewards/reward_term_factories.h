// Factories of every reward term, grouped by the file that defines them; RewardRegistry() maps
// the YAML names to these. Each reads config.params / config.string_params with defaults and
// throws ConfigError("rewards.<name>.<param>", ...) for bad or unknown parameters.
#pragma once

#include <memory>

#include "envs/rewards/reward_term.h"

namespace hmloco {

// base_terms.cc: velocity tracking, base motion, orientation, height, termination.
std::unique_ptr<RewardTerm> MakeTrackLinVelXyExp(const RewardTermConfig& c, const RewardSetup& s);
std::unique_ptr<RewardTerm> MakeTrackAngVelZExp(const RewardTermConfig& c, const RewardSetup& s);
std::unique_ptr<RewardTerm> MakeLinVelZL2(const RewardTermConfig& c, const RewardSetup& s);
std::unique_ptr<RewardTerm> MakeAngVelXyL2(const RewardTermConfig& c, const RewardSetup& s);
std::unique_ptr<RewardTerm> MakeFlatOrientationL2(const RewardTermConfig& c, const RewardSetup& s);
std::unique_ptr<RewardTerm> MakeBaseHeightL2(const RewardTermConfig& c, const RewardSetup& s);
std::unique_ptr<RewardTerm> MakeTermination(const RewardTermConfig& c, const RewardSetup& s);
std::unique_ptr<RewardTerm> MakeUndesiredContacts(const RewardTermConfig& c, const RewardSetup& s);

// joint_terms.cc: joint effort, smoothness, limits and posture.
std::unique_ptr<RewardTerm> MakeDofTorquesL2(const RewardTermConfig& c, const RewardSetup& s);
std::unique_ptr<RewardTerm> MakeDofAccL2(const RewardTermConfig& c, const RewardSetup& s);
std::unique_ptr<RewardTerm> MakeActionRateL2(const RewardTermConfig& c, const RewardSetup& s);
std::unique_ptr<RewardTerm> MakeDofPosLimits(const RewardTermConfig& c, const RewardSetup& s);
std::unique_ptr<RewardTerm> MakeJointDeviation(const RewardTermConfig& c, const RewardSetup& s);
std::unique_ptr<RewardTerm> MakeStandStill(const RewardTermConfig& c, const RewardSetup& s);

// foot_terms.cc: gait.
std::unique_ptr<RewardTerm> MakeFeetAirTime(const RewardTermConfig& c, const RewardSetup& s);
std::unique_ptr<RewardTerm> MakeFeetAirTimeSymmetry(const RewardTermConfig& c,
                                                    const RewardSetup& s);
std::unique_ptr<RewardTerm> MakeFeetSlide(const RewardTermConfig& c, const RewardSetup& s);
std::unique_ptr<RewardTerm> MakeFeetStumble(const RewardTermConfig& c, const RewardSetup& s);
std::unique_ptr<RewardTerm> MakeFeetEdge(const RewardTermConfig& c, const RewardSetup& s);
std::unique_ptr<RewardTerm> MakeFeetSwingHeight(const RewardTermConfig& c, const RewardSetup& s);
std::unique_ptr<RewardTerm> MakeFeetGait(const RewardTermConfig& c, const RewardSetup& s);

}  // namespace hmloco
