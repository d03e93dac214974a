// Deterministic random draws for initialization. The distributions are written out here (not
// std::uniform_real_distribution / std::normal_distribution) so that a seed gives the same
// weights with every standard library.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

// Uniform in [0, 1) with 53 random bits.
inline double UniformUnit(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Uniform in [lo, hi).
inline double Uniform(double lo, double hi, std::mt19937_64& rng) {
  return lo + (hi - lo) * UniformUnit(rng);
}

// Standard normal by Box-Muller (one draw per call; the second value is discarded so that the
// stream does not depend on hidden state).
inline double StandardNormal(std::mt19937_64& rng) {
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  const double u1 = 1.0 - UniformUnit(rng);  // (0, 1]: log stays finite
  const double u2 = UniformUnit(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
