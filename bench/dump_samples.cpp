// Writes a log's samples as raw little-endian float64 pairs (x, y), so that the Python peers
// in bench/peers.py run on exactly the points samplemap uses; with K and a second file, also
// the grid-sampling model of size K that the k-means benchmarks start from.
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "optimisers/snapping.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/learning/stage_options.h"
#include "samplemap/mrpt/log_reader.h"
#include "samplemap/reducers/reduce.h"

namespace {

void write_points(const char* path, const std::vector<Eigen::Vector2d>& points) {
    std::FILE* out = std::fopen(path, "wb");
    if (!out) throw std::runtime_error(std::string("cannot write ") + path);
    for (const auto& p : points)
        std::fwrite(p.data(), sizeof(double), 2, out);
    std::fclose(out);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3 && argc != 5) {
        std::fprintf(stderr, "usage: dump_samples LOG OUT.f64 [K|P%% MODEL.f64]\n");
        return 2;
    }
    try {
        samplemap::LearningOptions learning;  // gbs, the thesis's usual start
        if (argc == 5) samplemap::set_learning_option(learning, "size", argv[3]);
        samplemap::validate(learning);
        const auto log = samplemap::mrpt_adapter::read_log(argv[1]);
        const auto samples = samplemap::project(log, samplemap::projection_options(learning));
        write_points(argv[2], samples.points);
        if (argc == 5) {
            const auto model =
                samplemap::reduce(log, samples, samplemap::reduce_options(learning, samples.points))
                    .model;
            write_points(argv[4], samplemap::model_points(samples.points, model));
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "dump_samples: %s\n", e.what());
        return 1;
    }
    return 0;
}
