#include "experiment_claims_sections.h"

#include <algorithm>
#include <cmath>

#include "experiment_statistics.h"
#include "printf_text.h"

namespace rawlog_reducer {

void add_optimiser_claims(const Results& r, const ThesisDataset* thesis, std::vector<Claim>& out) {
    const int sizes = static_cast<int>(r.sizes.size());
    const int last = sizes - 1;
    // Sec. 5.2
    {
        int improved = 0;
        std::string worse;
        for (const Start& s : r.starts) {
            improved += s.kmeans.gain() > 0;
            if (s.kmeans.gain() <= 0)
                worse += format("; %s k = %zu: %.1f", reducer_name(s.reducer), s.model.size(),
                                s.kmeans.gain());
        }
        out.push_back(
            {"5.2, Fig. 5.7", "k-means improves the likelihood of every starting model.",
             improved == static_cast<int>(r.starts.size()),
             format("improved %d of %zu starts", improved, r.starts.size()) + worse,
             improved == static_cast<int>(r.starts.size())
                 ? ""
                 : "k-means lowers the squared error (Eq. 2.8), not the likelihood: where the "
                   "start is already close to the samples (large ic models), moving each "
                   "mean to its cell's centroid and snapping it back to a sample can cost "
                   "likelihood."});
        int matches = 0;
        for (int i = 0; i < sizes; ++i) {
            int lowest = 0, largest = 0;
            for (int red = 1; red < kReducerCount; ++red) {
                if (r.start(red, i).ll < r.start(lowest, i).ll) lowest = red;
                if (r.start(red, i).kmeans.gain() > r.start(largest, i).kmeans.gain())
                    largest = red;
            }
            matches += lowest == largest;
        }
        out.push_back({"5.2", "The improvement is in general larger for lower-likelihood starts.",
                       matches * 2 >= sizes,
                       format("at %d of %d sizes the lowest-LL start gained most", matches, sizes),
                       ""});
        bool shrinking = true;
        std::string numbers;
        for (int i = 0; i < sizes; ++i) {
            numbers += format("%.1f at k = %zu; ", r.start(1, i).kmeans.gain(), r.sizes[i]);
            if (i > 0)
                shrinking =
                    shrinking && r.start(1, i).kmeans.gain() < r.start(1, i - 1).kmeans.gain();
        }
        out.push_back({"5.2, Fig. 5.8",
                       "The gain of k-means (from ic starts) falls as the model size grows.",
                       shrinking, "k-means gain from ic: " + without_last_separator(numbers), ""});
        const Start& g = r.start(0, 0);
        const Start& f = r.start(2, 0);
        const double ratio = f.kmeans.gain() / g.kmeans.gain();
        out.push_back(
            {"5.2",
             "At the smallest size (intel 6970), k-means from gbs and from fps takes as many "
             "iterations (54, 54), yet from fps gains more than twice as much (49487 vs 23450): "
             "iterations do not characterise the improvement.",
             ratio > 2.0,
             format(
                 "k = %zu: gbs %llu iterations, gain %.1f; fps %llu iterations, gain %.1f; ratio "
                 "%.2f",
                 r.sizes.front(), static_cast<unsigned long long>(g.kmeans.iterations),
                 g.kmeans.gain(), static_cast<unsigned long long>(f.kmeans.iterations),
                 f.kmeans.gain(), ratio),
             std::string(thesis && std::string(thesis->key) == "intel"
                             ? ""
                             : "The thesis gives these numbers for intel; here the same "
                               "comparison at this dataset's smallest size. ") +
                 "The gains scale with σ (Fig. 2.3 below); ours are at the σ of the header."});
        std::vector<double> its, gains;
        for (const Start& s : r.starts) {
            its.push_back(static_cast<double>(s.kmeans.iterations));
            gains.push_back(s.kmeans.gain());
        }
        const double rho = rank_correlation(its, gains);
        out.push_back({"5.2", "Larger improvements go in general with more iterations.", rho > 0,
                       format("Spearman correlation of iterations and gain over the %zu starts: "
                              "%.2f",
                              r.starts.size(), rho),
                       ""});
        int falling = 0;
        for (int red = 0; red < kReducerCount; ++red)
            falling += r.start(red, 0).kmeans.iterations > r.start(red, last).kmeans.iterations;
        out.push_back(
            {"5.2, Tables 5.1-5.2", "k-means needs fewer iterations for larger models.",
             falling == kReducerCount,
             format("fewer at the largest than at the smallest size for %d of 4 reducers", falling),
             ""});
        int same = 0;
        for (int i = 0; i < sizes; ++i) {
            int most_its = 0, most_time = 0;
            for (int red = 1; red < kReducerCount; ++red) {
                if (r.start(red, i).kmeans.iterations > r.start(most_its, i).kmeans.iterations)
                    most_its = red;
                if (r.start(red, i).kmeans.seconds > r.start(most_time, i).kmeans.seconds)
                    most_time = red;
            }
            same += most_its == most_time;
        }
        out.push_back(
            {"5.2, Fig. 5.9",
             "For a size, the longest k-means runs are those with the most iterations.",
             same * 2 >= sizes,
             format("at %d of %d sizes the run with the most iterations took longest", same, sizes),
             same == sizes ? ""
                           : "Our k-means skips samples whose nearest mean cannot change "
                             "(Hamerly's bounds), so late iterations are cheap and times follow "
                             "iterations loosely; timings are noisy on a shared machine."});
    }
    // Sec. 5.3
    {
        int improved = 0, better = 0, ogs_kmeans_better = 0;
        for (const Start& s : r.starts) {
            improved += s.fuzzy.gain() > 0;
            better += s.fuzzy.after > s.kmeans.after;
            if (s.reducer == 3) ogs_kmeans_better += s.kmeans.after > s.fuzzy.after;
        }
        out.push_back({"5.3, Fig. 5.10",
                       "Fuzzy k-means improves the likelihood of every starting model.",
                       improved == static_cast<int>(r.starts.size()),
                       format("improved %d of %zu starts", improved, r.starts.size()), ""});
        out.push_back({"5.3, Fig. 5.11; Ch. 6",
                       "Fuzzy k-means gives better models than k-means in most cases.",
                       better * 2 > static_cast<int>(r.starts.size()),
                       format("fuzzy above k-means for %d of %zu starts", better, r.starts.size()),
                       ""});
        out.push_back(
            {"5.3, Fig. 5.11", "k-means can beat fuzzy k-means when starting from ogs models.",
             ogs_kmeans_better > 0,
             format("k-means above fuzzy for %d of %d ogs starts", ogs_kmeans_better, sizes),
             ogs_kmeans_better > 0
                 ? ""
                 : "Our ogs models are far below the others (Table R): to reach a size the "
                   "search takes very fine grids, whose occupancy test drops many cells. Both "
                   "optimisers gain mostly by pulling points into the dropped areas, and "
                   "fuzzy k-means, whose every mean feels all nearby samples, does that at "
                   "least as well."});
        const double adv_small = mean({r.start(0, 0).fuzzy.after - r.start(0, 0).kmeans.after,
                                       r.start(1, 0).fuzzy.after - r.start(1, 0).kmeans.after,
                                       r.start(2, 0).fuzzy.after - r.start(2, 0).kmeans.after});
        const double adv_large =
            mean({r.start(0, last).fuzzy.after - r.start(0, last).kmeans.after,
                  r.start(1, last).fuzzy.after - r.start(1, last).kmeans.after,
                  r.start(2, last).fuzzy.after - r.start(2, last).kmeans.after});
        out.push_back({"Ch. 6",
                       "Fuzzy k-means's advantage over k-means is largest for larger models.",
                       adv_large > adv_small,
                       format("mean LL(fuzzy) - LL(k-means) over gbs, ic, fps: %.1f at k = %zu, "
                              "%.1f at k = %zu",
                              adv_small, r.sizes.front(), adv_large, r.sizes.back()),
                       adv_large > adv_small
                           ? ""
                           : "In absolute LL the advantage follows the likelihood's own scale, "
                             "which flattens for large models (Fig. 5.8)."});
        double ratio_min = INFINITY, ratio_max = 0, fuzzy_max = 0;
        for (const Start& s : r.starts) {
            const double ratio = s.fuzzy.seconds / std::max(s.kmeans.seconds, 1e-6);
            ratio_min = std::min(ratio_min, ratio);
            ratio_max = std::max(ratio_max, ratio);
            fuzzy_max = std::max(fuzzy_max, s.fuzzy.seconds);
        }
        out.push_back({"5.3; Ch. 6",
                       "Fuzzy k-means is far slower than k-means: from a minute to over an hour, "
                       "where k-means takes a little more than 10 s.",
                       ratio_min > 1 ? std::nullopt : std::optional<bool>(false),
                       format("fuzzy / k-means time %.1f-%.1fx; slowest fuzzy run %.1f s",
                              ratio_min, ratio_max, fuzzy_max),
                       std::string(ratio_min > 1 ? "Slower than k-means, yes, but not by hours"
                                                 : "Not always slower here") +
                           ": our E-step sums only the components within the truncation radius "
                           "(O(n·m), not O(nk)), and the ε of the header stops it after few "
                           "iterations."});
    }
    // Ch. 6: local optima
    out.push_back(
        {"Ch. 6",
         "k-means and fuzzy k-means results are local maxima: applying them again "
         "gives no further improvement.",
         std::abs(r.kmeans_again.gain()) < 1e-6 * std::abs(r.kmeans_again.before) &&
             std::abs(r.fuzzy_again.gain()) < 1e-3 * std::abs(r.fuzzy_again.before),
         format("again from gbs k = %zu: k-means %llu iterations, gain %.1f; fuzzy %llu "
                "iterations, gain %.1f",
                r.sizes.front(), static_cast<unsigned long long>(r.kmeans_again.iterations),
                r.kmeans_again.gain(), static_cast<unsigned long long>(r.fuzzy_again.iterations),
                r.fuzzy_again.gain()),
         "Snapping the means to distinct samples at the end moves them off the optimum, "
         "so a second run finds a little more; it stays small next to the first run's "
         "gain."});
}

}  // namespace rawlog_reducer
