// std::mt19937_64 (its output sequence is fixed by the C++ standard) with hand-written uniform and
// normal draws: std:: distributions differ between standard libraries, these do not, so a seed
// names the same terrain and the same sensor noise with any standard library. It stays apart
// from envs/random.h's Rng on purpose: every documented run's terrain shapes and sensor noise are
// this stream, and merging the two would leave none of them reproducible from its command.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace hmloco {

class UniformRng {
 public:
  explicit UniformRng(uint64_t seed = 0) : engine_(seed) {}

  void Seed(uint64_t seed) {
    engine_.seed(seed);
    has_spare_ = false;
  }

  // Uniform in [0, 1) from the top 53 bits.
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }

  // Standard normal by the Box-Muller transform; the second value is kept for the next call.
  double Normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - Uniform();  // (0, 1]: log stays finite
    const double u2 = Uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 6.283185307179586 * u2;
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// Mixes a seed with a stream index (SplitMix64 finalizer) so neighbouring streams are unrelated.
inline uint64_t MixSeed(uint64_t seed, uint64_t stream) {
  uint64_t z = seed * 0x9e3779b97f4a7c15ULL + stream + 0x632be59bd9b4e019ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace hmloco
