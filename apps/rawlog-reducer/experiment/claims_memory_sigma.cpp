// Sec. 5.5 (memory), Sec. 2.1.1 (Fig. 2.3) and the σ of Sec. 5.2.
#include <algorithm>
#include <cmath>

#include "experiment/claim_units.h"
#include "printf_text.h"

namespace rawlog_reducer {
namespace {

std::optional<Claim> grids_can_be_smaller(const Results& r, const ThesisDataset*) {
    int smaller = 0;
    std::string numbers;
    for (std::size_t i = 0; i < r.grids.size(); ++i) {
        const double break_even =
            r.grids[i].counting_bytes() / static_cast<double>(samplemap::kDoublePointBytes);
        smaller += break_even < static_cast<double>(r.n);
        numbers += format("%g m: grid %.2f MB = a map of k = %.0f; ", r.resolutions[i],
                          r.grids[i].counting_bytes() / kMegabyte, break_even);
    }
    const double largest_map = static_cast<double>(r.sizes.back() * samplemap::kDoublePointBytes);
    const auto below_largest =
        std::count_if(r.grids.begin(), r.grids.end(),
                      [&](const GridMemory& g) { return g.counting_bytes() < largest_map; });
    return Claim{"5.5, Fig. 5.15",
                 "For some resolutions an occupancy grid (counting model, 8 B/cell) needs less "
                 "memory than a sample-based map (16 B/point).",
                 "The counting grid's bytes at every resolution of Sec. 6 against a map of all "
                 "samples: \"some\" holds when one resolution's grid is smaller.",
                 smaller > 0 ? Verdict::Agree : Verdict::Disagree,
                 numbers + format("the grid is smaller than a map of all n = %zu samples at %d of "
                                  "%zu resolutions, than the largest reference map (k = %zu) at %d",
                                  r.n, smaller, r.grids.size(), r.sizes.back(),
                                  static_cast<int>(below_largest)),
                 smaller > 0 ? ""
                             : "This environment's box is large for its samples: every grid "
                               "measured needs more than the map of all samples."};
}

std::optional<Claim> memory_follows_area_or_samples(const Results& r, const ThesisDataset*) {
    return Claim{"5.5",
                 "The memory of grid-based representations grows exponentially with the size "
                 "of the environment, that of sample-based maps linearly with the number of "
                 "samples.",
                 "By construction of both representations (cells over the bounding box, 16 B a "
                 "point); the numbers give the scale.",
                 Verdict::Partly,
                 format("counting grid at %g m: %.1f B per m² of the %.0f m² box; map: 16 B per "
                        "point",
                        r.resolutions.back(), r.grids.back().counting_bytes() / r.area, r.area),
                 "This corrects the thesis: a grid's cells, and so its memory, grow linearly "
                 "with the environment's area (quadratically with its side), not "
                 "exponentially; the part on samples holds."};
}

std::optional<Claim> extreme_sigmas_blur_models(const Results& r, const ThesisDataset*) {
    const auto rel = [&](std::size_t i) {
        return std::abs(r.sigma_ll[i].gbs - r.sigma_ll[i].fps) / std::abs(r.sigma_ll[i].gbs);
    };
    double peak = 0;
    for (std::size_t i = 0; i < r.sweep_sigmas.size(); ++i)
        peak = std::max(peak, rel(i));
    const double small = rel(0), large = rel(r.sweep_sigmas.size() - 1);
    return Claim{"2.1.1, Fig. 2.3",
                 "For σ near zero or too large, the likelihoods of two models become almost "
                 "identical.",
                 "|LL(gbs) - LL(fps)| / |LL(gbs)| at the ends of the σ sweep against its peak "
                 "over the sweep: almost identical below a fifth of the peak.",
                 small < 0.2 * peak && large < 0.2 * peak ? Verdict::Agree
                 : large < 0.2 * peak                     ? Verdict::Partly
                                                          : Verdict::Disagree,
                 format("|LL(gbs) - LL(fps)| / |LL(gbs)|: %.3f at σ = %g m, peak %.3f, %.3f at "
                        "σ = %g m",
                        small, r.sweep_sigmas.front(), peak, large, r.sweep_sigmas.back()),
                 "For large σ, yes. As σ -> 0 both LLs fall like -E/(2σ²) (E the squared error "
                 "of Eq. 2.8), so their ratio tends to the ratio of the errors, not to 1; the "
                 "thesis's plot may show an absolute scale on which both look alike."};
}

std::optional<Claim> intel_gains_fix_sigma(const Results& r, const ThesisDataset* thesis) {
    if (!thesis || std::string(thesis->key) != "intel") return std::nullopt;
    std::vector<double> g, f;
    for (const SigmaPoint& v : r.sigma_ll) {
        g.push_back(v.kmeans_gbs - v.gbs);
        f.push_back(v.kmeans_fps - v.fps);
    }
    const auto sg = sigma_where(r.sweep_sigmas, g, 23450),
               sf = sigma_where(r.sweep_sigmas, f, 49487);
    const auto text = [](const std::optional<double>& s) {
        return s ? format("%.3f m", *s) : std::string("not reached in the sweep");
    };
    // The two gains fix one σ when they give σs within 10 % of each other; the annealing
    // schedule's t0 (Sec. 5.4, Eq. 4.24 inverted) is a second witness of σ, as t0 follows the
    // size of LL differences.
    const Verdict gains = !sg || !sf                                        ? Verdict::Inconclusive
                          : std::abs(*sg - *sf) <= 0.1 * std::max(*sg, *sf) ? Verdict::Agree
                                                                            : Verdict::Disagree;
    const TemperatureRange implied = implied_initial_temperature(kThesisSchedule);
    double t0_lo = INFINITY, t0_hi = 0;
    for (const AnnealingRun* a : r.annealing_at(kThesisAcceptance)) {
        t0_lo = std::min(t0_lo, a->result.initial_temperature);
        t0_hi = std::max(t0_hi, a->result.initial_temperature);
    }
    const Verdict schedule =
        t0_lo > implied.low && t0_hi <= implied.high ? Verdict::Agree : Verdict::Disagree;
    return Claim{
        "5.2 (σ), 5.4",
        "The thesis's k-means gains on intel at k = 6970, 23450 from gbs and 49487 from "
        "fps, fix the σ it used (not stated).",
        "The σ at which our gain equals each of the thesis's (Fig. 2.3's sweep, log-linear "
        "between its points): one σ when the two lie within 10 % of each other; and our "
        "annealing t0 at that σ (p0 = 37 %) against the t0 the thesis's 382,500 iterations "
        "imply (Eq. 4.24).",
        combined({gains, schedule}),
        "σ at which our gain equals the thesis's: from gbs " + text(sg) + ", from fps " + text(sf) +
            format("; t0: ours %.1f-%.1f, the thesis's schedule implies (%.2f, %.2f]", t0_lo, t0_hi,
                   implied.low, implied.high),
        "Our smallest reference size differs from 6970 (Sec. 1 above); the normaliser "
        "cancels in differences. Annealing runs on Sieg Hall in the thesis, at k = 4500, and "
        "here on this dataset, so t0 is a weak witness."};
}

}  // namespace

const std::vector<ClaimUnit> kMemoryAndSigmaClaims = {
    grids_can_be_smaller, memory_follows_area_or_samples, extreme_sigmas_blur_models,
    intel_gains_fix_sigma};

}  // namespace rawlog_reducer
