add_executable(rawlog-reducer main.cpp command_line.cpp input_options.cpp info_command.cpp
               reduce_command.cpp size_command.cpp map_exports.cpp)
target_link_libraries(rawlog-reducer PRIVATE samplemap::samplemap samplemap::output)
samplemap_warnings(rawlog-reducer)
install(TARGETS rawlog-reducer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
