#include "hairl/core/random.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hairl {

namespace {
uint64_t splitmix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// 53 random bits scaled to [0, 1).
double unit_interval(uint64_t bits) { return (bits >> 11) * 0x1.0p-53; }
}  // namespace

uint64_t derive_seed(uint64_t seed, uint64_t index) {
  return splitmix64(splitmix64(seed) ^
                    splitmix64(index + 0x632be59bd9b4e019ULL));
}

void Rng::reseed(uint64_t seed) {
  engine_.seed(splitmix64(seed));
  has_spare_normal_ = false;
}

double Rng::uniform(double low, double high) {
  return low + (high - low) * unit_interval(engine_());
}

double Rng::normal(double mean, double stddev) {
  if (has_spare_normal_) {
    has_spare_normal_ = false;
    return mean + stddev * spare_normal_;
  }
  // 1 - u keeps the logarithm's argument in (0, 1].
  const double u1 = 1.0 - unit_interval(engine_());
  const double u2 = unit_interval(engine_());
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * M_PI * u2;
  spare_normal_ = radius * std::sin(angle);
  has_spare_normal_ = true;
  return mean + stddev * radius * std::cos(angle);
}

std::string Rng::state() const {
  std::ostringstream out;
  out << engine_ << ' ' << has_spare_normal_ << ' ' << std::hexfloat
      << spare_normal_;
  return out.str();
}

void Rng::set_state(const std::string& state) {
  std::istringstream in(state);
  std::mt19937_64 engine;
  bool has_spare = false;
  double spare = 0.0;
  in >> engine >> has_spare;
  std::string spare_text;
  in >> spare_text;
  if (in.fail()) {
    throw std::invalid_argument("random generator state is malformed");
  }
  spare = std::strtod(spare_text.c_str(), nullptr);
  engine_ = engine;
  has_spare_normal_ = has_spare;
  spare_normal_ = spare;
}

}  // namespace hairl
