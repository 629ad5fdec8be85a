// Learns a map from a CARMEN log with samplemap's core alone, writes it as a .samplemap file,
// reads the file back and prints "equal" when points, options, input and report survived.
// Usage: core_consumer LOG MAP_FILE
#include <cstdio>
#include <exception>

#include "samplemap/io/log_reader.h"
#include "samplemap/io/map_file.h"
#include "samplemap/learning/learn.h"

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: core_consumer LOG MAP_FILE\n");
        return 2;
    }
    try {
        samplemap::LearningOptions options;
        samplemap::set_learning_options(options, {{"resolution", "0.5"}, {"size", "2%"}});
        samplemap::validate(options);
        const samplemap::ScanLog log = samplemap::read_log(argv[1]);
        const samplemap::LearnedMap learned = samplemap::learn(log, options);

        samplemap::StoredMap map;
        map.points = learned.points();
        map.learning = options;
        map.input = {argv[1], learned.samples.size()};
        map.report = learned.report;
        samplemap::write_map_file(argv[2], map);

        const samplemap::StoredMap read = samplemap::read_map_file(argv[2]);
        const bool equal = read.points == map.points &&
                           samplemap::same_recorded_options(read.learning, map.learning) &&
                           read.input == map.input && read.likelihood == map.likelihood &&
                           read.report.stages.size() == map.report.stages.size() &&
                           read.report.parameter == map.report.parameter &&
                           read.report.log_likelihood == map.report.log_likelihood;
        std::printf("%zu points %s\n", read.points.size(), equal ? "equal" : "differ");
        return equal && !read.points.empty() ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "core_consumer: %s\n", e.what());
        return 1;
    }
}
