#include "experiment/results.h"

#include <algorithm>
#include <stdexcept>

namespace rawlog_reducer {

std::vector<double> SeededRuns::lls() const {
    std::vector<double> v;
    for (const ReducerRun& r : runs)
        v.push_back(r.log_likelihood);
    return v;
}

double SeededRuns::mean_size() const {
    double total = 0.0;
    for (const ReducerRun& r : runs)
        total += static_cast<double>(r.model.size());
    return total / static_cast<double>(runs.size());
}

const ReducerResults& results_of(const std::vector<ReducerResults>& all,
                                 samplemap::ReduceMethod reducer) {
    for (const ReducerResults& r : all)
        if (r.reducer == reducer) return r;
    throw std::logic_error(std::string("the experiment did not run ") +
                           samplemap::reduce_method_name(reducer));
}

double AnnealingRun::lowest() const {
    double low = result.initial_log_likelihood;
    for (const Eigen::Vector2d& p : curve)
        low = std::min(low, p.y());
    return low;
}

double AnnealingRun::at(double iteration) const {
    double ll = result.initial_log_likelihood;
    for (const Eigen::Vector2d& p : curve)
        if (p.x() <= iteration) ll = p.y();
    return ll;
}

const Start& Results::start(samplemap::ReduceMethod reducer, std::size_t size) const {
    for (const Start& s : starts)
        if (s.reducer == reducer && s.size == size) return s;
    throw std::logic_error(std::string("the experiment did not start from ") +
                           samplemap::reduce_method_name(reducer) + " at that size");
}

std::vector<const AnnealingRun*> Results::annealing_at(double p0) const {
    std::vector<const AnnealingRun*> runs;
    for (const AnnealingRun& a : annealing)
        if (a.acceptance == p0) runs.push_back(&a);
    return runs;
}

const AnnealingRun& Results::annealing_run(const std::string& start, double p0) const {
    for (const AnnealingRun& a : annealing)
        if (a.start == start && a.acceptance == p0) return a;
    throw std::logic_error("the experiment did not anneal from " + start + " at that p0");
}

}  // namespace rawlog_reducer
