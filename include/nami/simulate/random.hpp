// The seeded random numbers of nami's simulations (the sea's amplitudes and phases, the sensors'
// noise), reproducible on every platform: mt19937_64 bits mapped by hand to [0, 1) and to normal
// deviates by Box-Muller, because the standard distributions' algorithms are implementation-defined.
#pragma once

#include <cstdint>
#include <random>

namespace nami::simulate {

class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : engine_(seed) {}
  /// Independent stream `index` of one seed (one per sensor channel): the seed mixed with the
  /// golden-ratio constant times index + 1.
  static SeededRandom stream(std::uint64_t seed, std::size_t index) {
    return SeededRandom(seed ^ (0x9E3779B97F4A7C15ULL * (index + 1)));
  }
  /// Uniform on [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Standard normal deviate (Box-Muller, one of the pair).
  double normal();

 private:
  std::mt19937_64 engine_;
};

}  // namespace nami::simulate
