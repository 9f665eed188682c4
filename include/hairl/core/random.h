// Seeded random numbers whose streams are the same on every platform.
//
// std::uniform_real_distribution and std::normal_distribution are
// implementation-defined, so a run seeded here would differ between standard
// libraries; Rng derives its draws from the raw 64-bit engine output instead.
#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace hairl {

class Rng {
 public:
  explicit Rng(uint64_t seed = 0) { reseed(seed); }

  void reseed(uint64_t seed);

  // Uniform on [low, high).
  double uniform(double low, double high);
  // Normal with the given mean and standard deviation (Box-Muller).
  double normal(double mean, double stddev);
  uint64_t next_u64() { return engine_(); }

  // The full state, so a run can be checkpointed and resumed bit for bit.
  std::string state() const;
  void set_state(const std::string& state);

 private:
  std::mt19937_64 engine_;
  bool has_spare_normal_ = false;
  double spare_normal_ = 0.0;
};

// A well-mixed seed for the stream `index` of a run seeded with `seed`
// (SplitMix64), so that environment i of a batch differs from environment i+1
// of a run seeded one higher.
uint64_t derive_seed(uint64_t seed, uint64_t index);

}  // namespace hairl
