find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(octomap REQUIRED)  # the memory comparison measures OctoMap's OcTree
add_executable(rawlog-reducer main.cpp app_options.cpp info_command.cpp reduce_command.cpp
               size_command.cpp memory_command.cpp evaluate_command.cpp
               occupancy_grids.cpp memory_figures.cpp printf_text.cpp experiment_command.cpp
               experiment_thesis.cpp experiment_statistics.cpp experiment_measurements.cpp
               experiment_claims.cpp experiment_claims_reducers.cpp experiment_claims_optimisers.cpp
               experiment_claims_annealing.cpp experiment_claims_memory_sigma.cpp
               experiment_charts.cpp experiment_report.cpp experiment_report_reducers.cpp
               experiment_report_optimisers.cpp experiment_report_annealing.cpp
               experiment_report_memory_sigma.cpp
               map_exports.cpp)
target_include_directories(rawlog-reducer SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(rawlog-reducer PRIVATE samplemap::samplemap samplemap::output
                      samplemap_internal_headers CLI11::CLI11 nlohmann_json::nlohmann_json
                      ${OCTOMAP_LIBRARIES})
samplemap_warnings(rawlog-reducer)
install(TARGETS rawlog-reducer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
