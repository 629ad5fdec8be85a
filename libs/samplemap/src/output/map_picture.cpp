#include "samplemap/output/map_picture.h"

#include <algorithm>
#include <cmath>

#include "samplemap/geometry/bounding_box.h"
#include "samplemap/output/png_writer.h"

namespace samplemap {

std::string map_picture_png(const std::vector<Eigen::Vector2d>& background,
                            const std::vector<Eigen::Vector2d>& map, int max_side) {
    BoundingBox box = bounding_box(background.empty() ? map : background);
    if (!background.empty() && !map.empty()) {
        const BoundingBox map_box = bounding_box(map);
        box.lo = box.lo.cwiseMin(map_box.lo);
        box.hi = box.hi.cwiseMax(map_box.hi);
    }
    const Eigen::Vector2d lo = box.lo, hi = box.hi;
    const double margin = 4;  // pixels around the data
    const double pixel = std::max((hi - lo).maxCoeff() / (max_side - 2 * margin), 1e-6);
    const int width = static_cast<int>(std::ceil((hi.x() - lo.x()) / pixel + 2 * margin)) + 1;
    const int height = static_cast<int>(std::ceil((hi.y() - lo.y()) / pixel + 2 * margin)) + 1;
    RgbImage image(width, height, 255, 255, 255);
    const auto to_pixel = [&](const Eigen::Vector2d& p) {
        return Eigen::Vector2i(static_cast<int>((p.x() - lo.x()) / pixel + margin),
                               height - 1 - static_cast<int>((p.y() - lo.y()) / pixel + margin));
    };
    for (const auto& p : background) {
        const Eigen::Vector2i q = to_pixel(p);
        image.set(q.x(), q.y(), 200, 200, 200);
    }
    for (const auto& p : map) {  // 3x3 dots, so a sparse map stays visible
        const Eigen::Vector2i q = to_pixel(p);
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                image.set(q.x() + dx, q.y() + dy, 20, 20, 160);
    }
    return encode_png(image);
}

}  // namespace samplemap
