# samplemap::core — the algorithms, MRPT-free (Eigen, zlib).
# samplemap::samplemap — the MRPT side (readers of MRPT files, metric map); a shared library
# because MRPT's class registration runs when the library is loaded.
file(GLOB core_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(samplemap_core SHARED ${core_sources})
add_library(samplemap::core ALIAS samplemap_core)
set_target_properties(samplemap_core PROPERTIES OUTPUT_NAME samplemap-core EXPORT_NAME core
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(samplemap_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(samplemap_core PUBLIC Eigen3::Eigen PRIVATE ZLIB::ZLIB OpenMP::OpenMP_CXX)
samplemap_warnings(samplemap_core)

file(GLOB mrpt_sources CONFIGURE_DEPENDS src/mrpt/*.cpp)
add_library(samplemap_mrpt SHARED ${mrpt_sources})
add_library(samplemap::samplemap ALIAS samplemap_mrpt)
set_target_properties(samplemap_mrpt PROPERTIES OUTPUT_NAME samplemap EXPORT_NAME samplemap
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_link_libraries(samplemap_mrpt PUBLIC samplemap_core mrpt::obs mrpt::maps PRIVATE ZLIB::ZLIB)
samplemap_warnings(samplemap_mrpt)

install(TARGETS samplemap_core samplemap_mrpt EXPORT samplemapTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/samplemap DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
