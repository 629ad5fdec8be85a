add_executable(rawlog-reducer main.cpp command_line.cpp info_command.cpp)
target_link_libraries(rawlog-reducer PRIVATE samplemap::samplemap)
samplemap_warnings(rawlog-reducer)
install(TARGETS rawlog-reducer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
