# The experiment command's module: the thesis's Chapter 5 measurements, run through the library's
# one translation of learning options into each stage's options, the claims judged on them and
# the report. The app's experiment command parses flags and calls it; tests link it directly.
add_library(rawlog_reducer_experiment STATIC
            thesis.cpp statistics.cpp verdict.cpp results.cpp stage_runs.cpp measurements.cpp
            claims.cpp claims_reducers.cpp claims_optimisers.cpp claims_annealing.cpp
            claims_memory_sigma.cpp
            charts.cpp report.cpp report_reducers.cpp report_optimisers.cpp report_annealing.cpp
            report_memory_sigma.cpp)
target_link_libraries(rawlog_reducer_experiment PUBLIC rawlog_reducer_support)
samplemap_warnings(rawlog_reducer_experiment)
