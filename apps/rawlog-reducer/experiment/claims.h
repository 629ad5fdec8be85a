// The thesis's claims of Chapters 5 and 6, each with our numbers and a verdict on them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "experiment/results.h"
#include "experiment/thesis.h"
#include "experiment/verdict.h"

namespace rawlog_reducer {

/// A claim of the thesis (where it stands, what it says), the test our measurements put it to
/// (which sizes, which starts, what threshold and why), and what they say of it.
struct Claim {
    std::string where, claim, test;
    Verdict verdict = Verdict::Inconclusive;
    std::string numbers, why;
};

/// Every claim, in the report's order, judged on `r`; `thesis` may be nullptr.
std::vector<Claim> claims(const Results& r, const ThesisDataset* thesis);

}  // namespace rawlog_reducer
