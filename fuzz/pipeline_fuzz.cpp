// The whole pipeline on small decoded inputs: a few scans whose poses, bearings and ranges come
// from the bytes (non-finite and huge values included), then learn() with a reducer, size and
// optimisers chosen by the bytes. Bad scans must be refused by the checks every reader applies;
// good ones must learn a map of distinct samples, or fail with OptionError / invalid_argument.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <set>
#include <stdexcept>

#include "fuzz_input.h"
#include "io/scan_checks.h"
#include "samplemap/learning/learn.h"

namespace {

class Bytes {
  public:
    Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
    double real() {
        double v = 0.0;
        if (at_ + sizeof v <= size_) std::memcpy(&v, data_ + at_, sizeof v);
        at_ += sizeof v;
        return v;
    }
    /// Mostly plain numbers of a building's scale, sometimes whatever the bytes say.
    double coordinate(double scale) {
        const std::uint8_t kind = byte();
        return kind < 200 ? (static_cast<double>(byte()) - 128.0) / 128.0 * scale : real();
    }

  private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t at_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Bytes in(data, size);
    samplemap::ScanLog log;
    log.source = "fuzz";
    const int scans = 1 + in.byte() % 6;
    for (int s = 0; s < scans; ++s) {
        samplemap::Scan scan;
        scan.robot_pose = {in.coordinate(20), in.coordinate(20), in.coordinate(4)};
        const int beams = 1 + in.byte() % 24;
        for (int b = 0; b < beams; ++b) {
            scan.angles.push_back(-1.5 + 3.0 * b / beams);
            scan.ranges.push_back(std::abs(in.coordinate(12)));
        }
        log.scans.push_back(scan);
    }
    bool checked = true;
    for (const samplemap::Scan& scan : log.scans)
        checked = checked && samplemap::scan_problem(scan).empty();
    if (!checked) return 0;  // a reader refuses it; the pipeline never sees such a scan

    samplemap::LearningOptions options;
    const char* reducers[] = {"none", "gbs", "ogs", "ic", "fps"};
    const char* chains[] = {"", "kmeans", "fuzzy", "sa", "kmeans,fuzzy,sa"};
    try {
        samplemap::set_learning_option(options, "reducer", reducers[in.byte() % 5]);
        samplemap::set_learning_option(options, "optimisers", chains[in.byte() % 5]);
        if (options.reducer) options.size = std::to_string(1 + in.byte() % 40);
        options.resolution = 0.01 + in.byte() / 100.0;
        options.radius = 0.01 + in.byte() / 100.0;
        options.sa_iterations = 200;
        options.seed = in.byte();
        samplemap::validate(options);
        const samplemap::LearnedMap map = samplemap::learn(log, options);
        std::set<samplemap::SampleIndex> distinct(map.model.begin(), map.model.end());
        if (distinct.size() != map.model.size()) std::abort();
        for (const samplemap::SampleIndex i : map.model)
            if (i >= map.samples.size()) std::abort();
        if (!std::isfinite(map.report.log_likelihood) && !map.model.empty()) std::abort();
    } catch (const samplemap::OptionError&) {
    } catch (const std::invalid_argument&) {
    }
    return 0;
}
