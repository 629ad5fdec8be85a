// The thesis's claims of Chapters 5 and 6, each with our numbers and a verdict on them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "experiment/results.h"
#include "experiment/thesis.h"

namespace rawlog_reducer {

/// A claim of the thesis (where it stands, what it says) and what our measurements say of it.
struct Claim {
    std::string where, claim;
    std::optional<bool> agree;  ///< nullopt: partly
    std::string numbers, why;
};

/// "agree", "disagree" or "partly".
std::string verdict(const Claim& c);

/// Every claim, in the report's order, judged on `r`; `thesis` may be nullptr.
std::vector<Claim> claims(const Results& r, const ThesisDataset* thesis);

}  // namespace rawlog_reducer
