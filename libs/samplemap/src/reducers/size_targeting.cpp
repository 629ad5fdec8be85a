#include "reducers/size_targeting.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace samplemap {

SizeSearchResult search_parameter_for_size(const std::function<std::size_t(double)>& size_of,
                                           std::size_t target, const SizeSearchOptions& options) {
    if (!(options.initial > 0)) throw std::invalid_argument("size search: initial must be > 0");
    SizeSearchResult best;
    const auto distance = [target](std::size_t size) {
        return size > target ? size - target : target - size;
    };
    const auto evaluate = [&](double parameter) {
        const std::size_t size = size_of(parameter);
        ++best.evaluations;
        if (best.evaluations == 1 || distance(size) < distance(best.size) ||
            (distance(size) == distance(best.size) && parameter > best.parameter)) {
            best.parameter = parameter;
            best.size = size;
        }
        if (options.progress) options.progress(best.evaluations, parameter, size);
        return size;
    };

    // Bracket: lo gives at least the target, hi at most.
    double lo = options.initial, hi = options.initial;
    std::size_t size = evaluate(options.initial);
    if (size == target) return best;
    const bool grow = size > target;  // too many samples: coarser cells / larger radius
    while (best.evaluations < options.max_evaluations &&
           (grow ? hi < options.largest : lo > options.smallest)) {
        (grow ? hi : lo) =
            grow ? std::min(hi * 2.0, options.largest) : std::max(lo / 2.0, options.smallest);
        size = evaluate(grow ? hi : lo);
        if (size == target) return best;
        if (grow ? size < target : size > target) break;
        (grow ? lo : hi) = (grow ? hi : lo);
    }
    while (best.evaluations < options.max_evaluations && best.size != target &&
           hi - lo > options.relative_width * hi) {
        const double mid = std::sqrt(lo * hi);
        (evaluate(mid) > target ? lo : hi) = mid;
    }
    return best;
}

std::optional<std::size_t> parse_map_size(const std::string& text, std::size_t n) {
    const bool percent = !text.empty() && text.back() == '%';
    const std::string number = percent ? text.substr(0, text.size() - 1) : text;
    char* end = nullptr;
    const double v = std::strtod(number.c_str(), &end);
    if (number.empty() || *end != '\0' || !std::isfinite(v)) return std::nullopt;
    // Counts beyond 2^53 are not exact in a double (nor any real map size).
    if (percent ? !(v > 0 && v <= 100) : !(v >= 1 && v == std::floor(v) && v <= 9007199254740992.0))
        return std::nullopt;
    return percent ? std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(v / 100 * n)))
                   : static_cast<std::size_t>(v);
}

}  // namespace samplemap
