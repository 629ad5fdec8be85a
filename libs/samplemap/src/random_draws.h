// Seeded random draws that are the same with every standard library: the annealer's moves
// (Alg. 4.3) and the poses drawn over free space.
#pragma once

#include <cstdint>
#include <random>

namespace samplemap {

/// One std::mt19937_64, whose output the standard fixes, turned into integers and reals by the
/// formulas below rather than by std::uniform_*_distribution, whose algorithms each standard
/// library chooses. So the draws are the same everywhere.
class Random {
  public:
    explicit Random(std::uint64_t seed) : engine_(seed) {}

    /// Uniform in [0, n) for n > 0: outputs below 2^64 mod n are rejected, so that the others
    /// fall into the n residues equally often.
    std::uint64_t below(std::uint64_t n) {
        const std::uint64_t rejected = (std::uint64_t{0} - n) % n;
        for (;;) {
            const std::uint64_t x = engine_();
            if (x >= rejected) return x % n;
        }
    }

    /// Uniform in [0, 1) on the multiples of 2^-53.
    double unit() { return static_cast<double>(engine_() >> 11) * 0x1p-53; }

  private:
    std::mt19937_64 engine_;
};

}  // namespace samplemap
