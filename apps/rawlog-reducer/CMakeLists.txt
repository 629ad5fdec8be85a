find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(octomap REQUIRED)  # the memory comparison measures OctoMap's OcTree

# What several commands share beyond their flags: printf-style text and the memory of grids.
add_library(rawlog_reducer_support STATIC printf_text.cpp occupancy_grids.cpp memory_figures.cpp)
target_include_directories(rawlog_reducer_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(rawlog_reducer_support SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(rawlog_reducer_support PUBLIC samplemap::samplemap samplemap::output
                      samplemap_internal_headers
                      PRIVATE ${OCTOMAP_LIBRARIES})
samplemap_warnings(rawlog_reducer_support)

add_subdirectory(experiment)

add_executable(rawlog-reducer main.cpp app_options.cpp info_command.cpp log_quality.cpp reduce_command.cpp
               size_command.cpp memory_command.cpp evaluate_command.cpp experiment_command.cpp
               score_poses_command.cpp map_exports.cpp)
target_include_directories(rawlog-reducer SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(rawlog-reducer PRIVATE rawlog_reducer_experiment rawlog_reducer_support
                      samplemap::samplemap samplemap::output samplemap_internal_headers CLI11::CLI11
                      nlohmann_json::nlohmann_json ${OCTOMAP_LIBRARIES})
samplemap_warnings(rawlog-reducer)
install(TARGETS rawlog-reducer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
