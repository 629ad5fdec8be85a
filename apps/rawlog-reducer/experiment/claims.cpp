#include "experiment/claims.h"

#include "experiment/claim_units.h"

namespace rawlog_reducer {

std::vector<Claim> claims(const Results& r, const ThesisDataset* thesis) {
    std::vector<Claim> out;
    for (const std::vector<ClaimUnit>* part :
         {&kReducerClaims, &kOptimiserClaims, &kAnnealingClaims, &kMemoryAndSigmaClaims})
        for (const ClaimUnit unit : *part)
            if (std::optional<Claim> c = unit(r, thesis)) out.push_back(std::move(*c));
    return out;
}

}  // namespace rawlog_reducer
