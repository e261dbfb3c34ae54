// The simulator's random numbers: a small, fully specified generator (SplitMix64 seeding a
// xoshiro256**) with its own uniform and normal draws. std::normal_distribution differs
// between standard libraries, so using it would make "the same seed gives the same dataset"
// true on one machine only.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace sign_hand::sim {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0);
  // A generator for a named sub-stream ("subject", 12): independent of how many numbers other
  // streams drew, so adding a subject or a noise source leaves the rest of a dataset unchanged.
  static Rng derive(std::uint64_t seed, const std::string& stream, std::uint64_t index = 0);

  std::uint64_t bits();
  double uniform();                      // [0, 1)
  double uniform(double lo, double hi);  // [lo, hi)
  double normal();                       // mean 0, sd 1
  double normal(double mean, double sd);
  // Normal, clamped to mean +- limit (for "about X, never beyond Y" parameters).
  double clampedNormal(double mean, double sd, double limit);
  bool chance(double probability);
  int uniformInt(int lo, int hi);  // [lo, hi]
  // Geometric count >= 1 with the given mean (run lengths).
  int geometric(double mean);

 private:
  std::array<std::uint64_t, 4> s_{};
  bool have_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace sign_hand::sim
