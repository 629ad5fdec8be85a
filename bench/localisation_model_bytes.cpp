// The bytes of the likelihood model CSampleBasedMap builds over a map's points, for
// bench/localisation_experiment, which gets the points from the map pf-localization saved
// ("x y" per line). The count is ScanLikelihood::memory_bytes(), the figure rawlog-reducer
// memory and scan_likelihood_bench report.
//
// Usage: localisation_model_bytes POINTS_TXT SIGMA [LATTICE_STEP]   (default: the library's)
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "localisation_points.h"
#include "samplemap/localisation/scan_likelihood.h"

int main(int argc, char** argv) {
    try {
        if (argc != 3 && argc != 4) throw std::invalid_argument("wrong number of arguments");
        const std::vector<Eigen::Vector2d> points = samplemap::bench::read_saved_points(argv[1]);
        samplemap::ScanLikelihoodOptions options;
        options.sigma = std::stod(argv[2]);
        if (argc == 4) options.lattice_step = std::stod(argv[3]);
        const samplemap::ScanLikelihood model(points, options);
        std::printf("%zu\n", model.memory_bytes());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "localisation_model_bytes: %s\n", e.what());
        std::fprintf(stderr, "usage: localisation_model_bytes POINTS_TXT SIGMA [LATTICE_STEP]\n");
        return 1;
    }
    return 0;
}
