# MRPT's stock apps with the plugin, and programs built against the installed package.
set_property(DIRECTORY PROPERTY LABELS mrpt-apps)
samplemap_test_program(samplemap_mrpt_app_tests)
samplemap_runs_rawlog_reducer(samplemap_mrpt_app_tests)

# Scripts and commands end with exit status 77 for a skip, which SAMPLEMAP_ALLOW_MISSING_DATA=1
# alone allows (tests/script_support.sh); with_data.sh gives a command that reads data the same.
set(with_data ${CMAKE_CURRENT_SOURCE_DIR}/with_data.sh)
set(malaga /usr/share/mrpt/datasets/malaga-cs-fac-building.simplemap.gz)

# find_package(samplemap) from an installed tree, as another project would use it:
# consumer/run.cmake installs the build into a scratch folder and builds `project` against it.
function(samplemap_installed_package_test name project)
  add_test(NAME InstalledPackage.${name}
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/${project}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/installed/${name}
                   ${ARGN} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
  set_tests_properties(InstalledPackage.${name} PROPERTIES TIMEOUT 600)
endfunction()
samplemap_installed_package_test(ConsumerBuildsAndRuns consumer -DINPUT=${malaga}
  -DEXPECTED=18506)
# A program that only uses MRPT's .ini API gets CSampleBasedMap, linked with --as-needed
# (Ubuntu's default) and --no-as-needed (Debian's).
samplemap_installed_package_test(IniConsumerGetsTheMapLinkedAsNeeded consumer -DCHECK=ini)
# A project using only samplemap::core configures, builds and runs where MRPT cannot be found:
# it learns a map from a CARMEN log, writes it, reads it back, and loads no MRPT library.
samplemap_installed_package_test(CoreConsumerWithoutMrpt core_consumer
  -DINPUT=${SAMPLEMAP_TEST_DATA_DIR}/carmen/aces-corrected.log.gz -DCHECK=core)
# The installed tree holds the public headers only, each self-contained.
samplemap_installed_package_test(HeadersArePublicAndSelfContained installed_headers
  -DCHECK=headers)

# Stock pf-localization on MRPT's localization_demo (pf_localization/), on MRPT's points
# map. The dataset has no ground truth; the expected pose is where MRPT's own demo configuration
# (pf-localization/localization_demo.ini, on an occupancy grid) ends, 15.91 -10.01 4.9 in all
# of 30 runs.
find_program(SAMPLEMAP_PF_LOCALIZATION pf-localization)
set(pf_dir ${CMAKE_CURRENT_SOURCE_DIR}/pf_localization)
set(pf_options --expect "15.91 -10.01 4.9")
if(SAMPLEMAP_PF_LOCALIZATION)
  list(APPEND pf_options --pf-localization ${SAMPLEMAP_PF_LOCALIZATION})
endif()
add_test(NAME PfLocalization.PointsMapConverges
         COMMAND ${pf_dir}/run_pf_localization.sh --map ${pf_dir}/points_map.ini
                 --work-dir ${CMAKE_CURRENT_BINARY_DIR}/pf_localization/points_map ${pf_options})
set_tests_properties(PfLocalization.PointsMapConverges PROPERTIES SKIP_RETURN_CODE 77
                     TIMEOUT 600)

# The same run on CSampleBasedMap, preloaded from the built plugin into pf-localization (which
# has no plugin option): both must converge and end within 0.3 m and 5 degrees of each other.
add_test(NAME PfLocalization.SampleBasedMapMatchesPointsMap
         COMMAND ${pf_dir}/compare_maps.sh --preload $<TARGET_FILE:samplemap::samplemap>
                 --work-dir ${CMAKE_CURRENT_BINARY_DIR}/pf_localization/comparison
                 --tolerance "0.3 5" ${pf_options})
set_tests_properties(PfLocalization.SampleBasedMapMatchesPointsMap PROPERTIES
                     SKIP_RETURN_CODE 77 TIMEOUT 900)

# The example configuration users are pointed to, as it is.
add_test(NAME PfLocalization.SharedExampleConverges
         COMMAND ${pf_dir}/run_pf_localization.sh
                 --config ${PROJECT_SOURCE_DIR}/share/samplemap/pf-localization-demo.ini
                 --preload $<TARGET_FILE:samplemap::samplemap>
                 --work-dir ${CMAKE_CURRENT_BINARY_DIR}/pf_localization/shared_example ${pf_options})
set_tests_properties(PfLocalization.SharedExampleConverges PROPERTIES SKIP_RETURN_CODE 77
                     TIMEOUT 600)

# Global localisation as shipped: init_PDF_mode=0, MRPT's uniform start over the free cells of
# the coarse grid beside the sample-based map. pf-localization seeds itself from
# std::random_device and has no seed option, so five runs, each its own process and folder,
# stand for five seeds; each must converge and end within 0.3 m and 5 degrees of the demo's
# final pose (docs/results.md, "Global localisation", counts the runs behind the ini's values).
foreach(run RANGE 1 5)
  add_test(NAME PfLocalization.GlobalStartEndsAtTheDemosPose_${run}
           COMMAND ${pf_dir}/run_pf_localization.sh
                   --config ${PROJECT_SOURCE_DIR}/share/samplemap/pf-localization-global.ini
                   --preload $<TARGET_FILE:samplemap::samplemap>
                   --work-dir ${CMAKE_CURRENT_BINARY_DIR}/pf_localization/global_${run}
                   ${pf_options})
  set_tests_properties(PfLocalization.GlobalStartEndsAtTheDemosPose_${run} PROPERTIES
                       SKIP_RETURN_CODE 77 TIMEOUT 600)
endforeach()

# file= with the usual map_file= (the loaded map is kept, not relearned from it) and without.
add_test(NAME PfLocalization.LoadedMapStaysWithMapFile
         COMMAND ${pf_dir}/loaded_map.sh --preload $<TARGET_FILE:samplemap::samplemap>
                 --reducer $<TARGET_FILE:rawlog-reducer>
                 --work-dir ${CMAKE_CURRENT_BINARY_DIR}/pf_localization/loaded_map ${pf_options})
set_tests_properties(PfLocalization.LoadedMapStaysWithMapFile PROPERTIES SKIP_RETURN_CODE 77
                     TIMEOUT 600)
add_test(NAME PfLocalization.LoadedMapWithoutMapFile
         COMMAND ${pf_dir}/loaded_map.sh --preload $<TARGET_FILE:samplemap::samplemap>
                 --reducer $<TARGET_FILE:rawlog-reducer> --map-file none
                 --work-dir ${CMAKE_CURRENT_BINARY_DIR}/pf_localization/loaded_map_alone
                 ${pf_options})
set_tests_properties(PfLocalization.LoadedMapWithoutMapFile PROPERTIES SKIP_RETURN_CODE 77
                     TIMEOUT 600)
# on_insert=append over the simplemap the file was learned from adds no point.
add_test(NAME PfLocalization.AppendingTheMapsOwnSimplemapAddsNoPoint
         COMMAND ${pf_dir}/loaded_map.sh --preload $<TARGET_FILE:samplemap::samplemap>
                 --reducer $<TARGET_FILE:rawlog-reducer> --on-insert append
                 --work-dir ${CMAKE_CURRENT_BINARY_DIR}/pf_localization/loaded_map_append
                 ${pf_options})
set_tests_properties(PfLocalization.AppendingTheMapsOwnSimplemapAddsNoPoint PROPERTIES
                     SKIP_RETURN_CODE 77 TIMEOUT 600)

# A CSampleBasedMap that cannot be used never aborts (an exception in one of pf-localization's
# threads) or hangs it: a learning refused by the memory budget leaves the map empty and runs
# on with one line (and the empty map's own notice); a map_file with a NaN pose ends the run
# with one line.
set(pf_program)
if(SAMPLEMAP_PF_LOCALIZATION)
  set(pf_program --pf-localization ${SAMPLEMAP_PF_LOCALIZATION})
endif()
add_test(NAME PfLocalization.RefusedLearningSaysSoInOneLine
         COMMAND ${pf_dir}/run_pf_localization.sh --map ${pf_dir}/memory_budget_refusal.ini
                 --preload $<TARGET_FILE:samplemap::samplemap>
                 --work-dir ${CMAKE_CURRENT_BINARY_DIR}/pf_localization/budget_refusal
                 --expect-error "CSampleBasedMap: cannot learn the map, it stays empty: memory_budget_mb: "
                 ${pf_program})
set_tests_properties(PfLocalization.RefusedLearningSaysSoInOneLine PROPERTIES
                     SKIP_RETURN_CODE 77 TIMEOUT 600)
# A map with nothing to localise on (no file=, no map_file= to learn from) says so once; the
# run goes on (MRPT has no way to hear of it) and ends by itself.
add_test(NAME PfLocalization.EmptyMapSaysSoInOneLine
         COMMAND ${pf_dir}/run_pf_localization.sh --map ${pf_dir}/sample_based_map.ini
                 --map-file none --preload $<TARGET_FILE:samplemap::samplemap>
                 --work-dir ${CMAKE_CURRENT_BINARY_DIR}/pf_localization/empty_map
                 --expect-error "CSampleBasedMap: the map is empty, nothing was learned or loaded into it"
                 ${pf_program})
set_tests_properties(PfLocalization.EmptyMapSaysSoInOneLine PROPERTIES
                     SKIP_RETURN_CODE 77 TIMEOUT 600)
add_executable(non_finite_pose_simplemap pf_localization/non_finite_pose_simplemap.cpp)
target_link_libraries(non_finite_pose_simplemap PRIVATE mrpt::obs)
samplemap_warnings(non_finite_pose_simplemap)
add_dependencies(samplemap_mrpt_app_tests non_finite_pose_simplemap)  # built with the tests
set(nan_map ${CMAKE_CURRENT_BINARY_DIR}/pf_localization/nan-pose.simplemap)
set(demo_map /usr/share/mrpt/datasets/localization_demo.simplemap.gz)
add_test(NAME PfLocalization.NonFiniteMapFileSaysSoInOneLine
         COMMAND ${with_data} ${demo_map} --
                 sh -c "mkdir -p \"$(dirname \"$2\")\" && \"$0\" \"$1\" \"$2\" && shift 2 && exec \"$@\""
                 $<TARGET_FILE:non_finite_pose_simplemap> ${demo_map} ${nan_map}
                 ${pf_dir}/run_pf_localization.sh --map ${pf_dir}/sample_based_map.ini
                 --map-file ${nan_map} --preload $<TARGET_FILE:samplemap::samplemap>
                 --work-dir ${CMAKE_CURRENT_BINARY_DIR}/pf_localization/nan_pose
                 --expect-error "CSampleBasedMap: cannot insert scan 1: robot pose is not finite"
                 ${pf_program})
set_tests_properties(PfLocalization.NonFiniteMapFileSaysSoInOneLine PROPERTIES
                     SKIP_RETURN_CODE 77 TIMEOUT 600)

# A map that cannot be saved (a full disk; for observations2map a read-only one too): the
# CSampleBasedMap's save, made in pf-localization's worker thread, fails in one line and the run
# ends as on MRPT's own CSimplePointsMap. The disks are small tmpfs mounts, which need root.
add_test(NAME PfLocalization.UnsaveableMapEndsAsOnAPointsMap_full
         COMMAND ${pf_dir}/unwritable_outputs.sh --disk full
                 --preload $<TARGET_FILE:samplemap::samplemap>
                 --work-dir ${CMAKE_CURRENT_BINARY_DIR}/pf_localization/unsaveable_full
                 ${pf_program})
set_tests_properties(PfLocalization.UnsaveableMapEndsAsOnAPointsMap_full PROPERTIES
                     SKIP_RETURN_CODE 77 TIMEOUT 900)
foreach(disk full read-only)
  string(REPLACE "-" "_" disk_dir ${disk})
  add_test(NAME Observations2Map.UnsaveableMapEndsAsOnAPointsMap_${disk_dir}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/observations2map/unwritable_outputs.sh
                   --disk ${disk} --preload $<TARGET_FILE:samplemap::samplemap>
                   --work-dir ${CMAKE_CURRENT_BINARY_DIR}/observations2map/unsaveable_${disk_dir})
  set_tests_properties(Observations2Map.UnsaveableMapEndsAsOnAPointsMap_${disk_dir}
                       PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endforeach()

# rawlog-edit -p loads the plugin, which registers the class its .samplemap archives hold.
add_test(NAME RawlogEdit.PluginReadsMaps
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rawlog_edit/plugin_reads_maps.sh
                 $<TARGET_FILE:rawlog-reducer> $<TARGET_FILE:samplemap::samplemap>
                 ${CMAKE_CURRENT_BINARY_DIR}/rawlog_edit)
set_tests_properties(RawlogEdit.PluginReadsMaps PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# observations2map with the shipped .ini and the plugin preloaded writes a .samplemap.
add_test(NAME Observations2Map.ShippedIniWritesASampleMap
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/observations2map/writes_sample_map.sh
                 $<TARGET_FILE:rawlog-reducer> $<TARGET_FILE:samplemap::samplemap>
                 ${PROJECT_SOURCE_DIR}/share/samplemap/observations2map.ini
                 ${CMAKE_CURRENT_BINARY_DIR}/observations2map)
set_tests_properties(Observations2Map.ShippedIniWritesASampleMap PROPERTIES SKIP_RETURN_CODE 77
                     TIMEOUT 300)

# A script meets missing data as a failure unless SAMPLEMAP_ALLOW_MISSING_DATA=1 makes it skip.
add_test(NAME MissingData.ScriptFailsUnlessAllowedToSkip
         COMMAND ${PROJECT_SOURCE_DIR}/tests/expect_missing_data.sh
                 "${CMAKE_CURRENT_BINARY_DIR}/no_data/malaga.simplemap.gz not found" --
                 ${with_data} ${CMAKE_CURRENT_BINARY_DIR}/no_data/malaga.simplemap.gz -- true)
