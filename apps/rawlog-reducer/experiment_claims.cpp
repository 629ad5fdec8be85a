#include "experiment_claims.h"

#include "experiment_claims_sections.h"

namespace rawlog_reducer {

std::string verdict(const Claim& c) {
    if (!c.agree) return "partly";
    return *c.agree ? "agree" : "disagree";
}

std::vector<Claim> claims(const Results& r, const ThesisDataset* thesis) {
    std::vector<Claim> out;
    add_reducer_claims(r, out);
    add_optimiser_claims(r, thesis, out);
    add_annealing_claims(r, out);
    add_memory_and_sigma_claims(r, thesis, out);
    return out;
}

}  // namespace rawlog_reducer
