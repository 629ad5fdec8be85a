// The one memory budget for the working memory whose size follows the options and the data's
// extent: the cell grids of grid sampling, occupancy grid sampling and incremental clustering
// (Ch. 3), occupancy grid sampling's cell bitmap and the likelihood lattice. Each estimates
// its bytes and asks before it allocates. The log and its samples are not counted here: their
// size is bounded where the file is read (the input limit).
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace samplemap {

/// An allocation the budget does not allow; learn() reports it as an OptionError of the
/// learning option memory_budget_mb, the one to raise.
class MemoryBudgetError : public std::length_error {
  public:
    using std::length_error::length_error;
};

struct MemoryBudget {
    /// 4 GiB: well above what the grids of building-sized logs need, and within an ordinary
    /// machine's memory.
    static constexpr std::uint64_t kDefaultMiB = 4096;
    std::uint64_t bytes = kDefaultMiB << 20;

    static MemoryBudget mebibytes(std::uint64_t mib) { return {mib << 20}; }

    /// `need` bytes (in double, so that an estimate cannot overflow) fit.
    bool allows(double need) const { return need <= static_cast<double>(bytes); }

    /// Throws MemoryBudgetError "WHAT would need N MiB, more than the memory budget of B MiB"
    /// unless allows(need).
    void require(double need, const std::string& what) const {
        if (allows(need)) return;
        const double mib = std::ceil(need / (1 << 20));
        const std::string amount = mib < 1e15 ? std::to_string(static_cast<std::uint64_t>(mib))
                                              : std::string("more than 10^15");
        throw MemoryBudgetError(what + " would need " + amount +
                                " MiB, more than the memory budget of " +
                                std::to_string(bytes >> 20) + " MiB");
    }
};

}  // namespace samplemap
