# A minimal downstream project: proves an installed samplemap is usable via find_package.
cmake_minimum_required(VERSION 3.25)
project(samplemap_consumer LANGUAGES CXX)
find_package(samplemap REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE samplemap::samplemap)
