#include "geometry/distinct_points.h"

#include <cstdint>
#include <cstring>
#include <functional>
#include <unordered_set>
#include <utility>

namespace samplemap {
namespace {

using PointBits = std::pair<std::uint64_t, std::uint64_t>;

std::uint64_t bits(double v) {
    v += 0.0;  // -0 becomes +0, so that equal coordinates have equal bits
    std::uint64_t b = 0;
    std::memcpy(&b, &v, sizeof b);
    return b;
}

struct PointBitsHash {
    std::size_t operator()(const PointBits& p) const {
        return std::hash<std::uint64_t>()(p.first * 0x9E3779B97F4A7C15ull ^ p.second);
    }
};

}  // namespace

std::size_t append_new_points(std::vector<Eigen::Vector2d>& held,
                              const std::vector<Eigen::Vector2d>& candidates) {
    std::unordered_set<PointBits, PointBitsHash> seen;
    seen.reserve(held.size() + candidates.size());
    for (const Eigen::Vector2d& p : held)
        seen.emplace(bits(p.x()), bits(p.y()));
    const std::size_t before = held.size();
    for (const Eigen::Vector2d& p : candidates)
        if (seen.emplace(bits(p.x()), bits(p.y())).second) held.push_back(p);
    return held.size() - before;
}

}  // namespace samplemap
