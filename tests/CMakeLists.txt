# Shared rendered segments (ctest fixtures): made once, read by the tests that name them.
set(SKYDOME_FIXTURES_fusion_test_evaluation_fixture synth_clear_small)
set(SKYDOME_FIXTURES_simulation_test_segment_synthesizer synth_clear_small)
set(SKYDOME_FIXTURES_apps_test_synth_command synth_clear_small)
set(SKYDOME_FIXTURES_fusion_test_geometry_masks_synth synth_clear_small)
set(SKYDOME_FIXTURES_apps_test_geometry_run synth_clear_small)
# One name only (gtest discovery passes a single value); run_clear_small itself requires the segment.
set(SKYDOME_FIXTURES_apps_test_run_command run_clear_small)
set(SKYDOME_FIXTURES_apps_test_run_downsample run_clear_small)
set(SKYDOME_FIXTURES_simulation_test_street_light synth_clear_small)
set(SKYDOME_FIXTURES_apps_test_eval_light synth_clear_small)
set(SKYDOME_FIXTURES_apps_test_run_extremes run_extremes)
set(SKYDOME_FIXTURES_apps_test_run_clipped_sky synth_overcast_sample)
skydome_add_tests(core skydome::core ${OpenCV_LIBS} GeographicLib::GeographicLib OpenEXR::OpenEXR
  nlohmann_json::nlohmann_json)
# bench/'s header-only helpers (no library needed).
skydome_add_tests(bench)
skydome_add_tests(lidar skydome::lidar embree GeographicLib::GeographicLib TBB::tbb)
# Test folders mirror the source folders; skydome/ holds the target skydome::sky.
foreach(pair segmentation:segmentation skydome:sky fusion:fusion simulation:simulation)
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 folder)
  list(GET pair 1 module)
  if(TARGET skydome_${module})
    skydome_add_tests(${folder} skydome::${module} ${OpenCV_LIBS} OpenEXR::OpenEXR TBB::tbb
      nlohmann_json::nlohmann_json)
  endif()
endforeach()
# The Perez fit's cost functions (an internal header) derive from Ceres' CostFunction.
if(TARGET skydome_test_perez_costs)
  target_link_libraries(skydome_test_perez_costs PRIVATE Ceres::ceres)
endif()
if(SKYDOME_BUILD_APPS)
  skydome_add_tests(apps skydome::skydome nlohmann_json::nlohmann_json ${OpenCV_LIBS} OpenEXR::OpenEXR)
  file(GLOB app_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp")
  foreach(source ${app_tests})
    get_filename_component(stem ${source} NAME_WE)
    add_dependencies(apps_${stem} skydome_cli)
    target_compile_definitions(apps_${stem} PRIVATE SKYDOME_CLI="$<TARGET_FILE:skydome_cli>")
  endforeach()
endif()
if(SKYDOME_BUILD_APPS AND TARGET skydome_simulation)
  set(synth_fixture_dir "${CMAKE_BINARY_DIR}/fixtures/clear_small")
  add_test(NAME fixture.synth_clear_small
    COMMAND $<TARGET_FILE:skydome_cli> synth --out "${synth_fixture_dir}" --preset clear --size small --seed 1)
  set_tests_properties(fixture.synth_clear_small PROPERTIES FIXTURES_SETUP synth_clear_small)
  # `skydome run` on it, with 1 and 2 threads (tests/apps/test_run_command.cpp compares them).
  foreach(run_threads 1 2)
    set(run_name run_clear_small)
    if(run_threads EQUAL 2)
      set(run_name run_clear_small_t2)
    endif()
    add_test(NAME fixture.${run_name}
      COMMAND $<TARGET_FILE:skydome_cli> run "${synth_fixture_dir}/segment.json"
              -o "${CMAKE_BINARY_DIR}/fixtures/${run_name}" --threads ${run_threads})
    set_tests_properties(fixture.${run_name} PROPERTIES
      FIXTURES_SETUP run_clear_small FIXTURES_REQUIRED synth_clear_small)
  endforeach()
  # Issue 6's extremes through the whole pipeline (tests/apps/test_run_extremes.cpp): two small
  # segments at sites no preset reaches, synthesised once and run once each. The equator one sits
  # on the antimeridian at the equinox noon: the sun at the zenith, UTM 60S northings of ~1e7 m.
  set(extremes_dir "${CMAKE_BINARY_DIR}/fixtures/extremes")
  foreach(site equator polar)
    if(site STREQUAL "equator")
      set(site_args --lat -0.00005 --lon 179.99995 --time 2016-03-20T00:07:00Z)
    else()
      set(site_args --lat 78.2232 --lon 15.6267 --time 2016-06-21T22:57:00Z)
    endif()
    add_test(NAME fixture.synth_extremes_${site}
      COMMAND $<TARGET_FILE:skydome_cli> synth --out "${extremes_dir}/${site}" --preset clear --size sample
              --seed 4 ${site_args})
    set_tests_properties(fixture.synth_extremes_${site} PROPERTIES FIXTURES_SETUP synth_extremes)
    add_test(NAME fixture.run_extremes_${site}
      COMMAND $<TARGET_FILE:skydome_cli> run "${extremes_dir}/${site}/segment.json"
              -o "${extremes_dir}/${site}_run" --preset fast --threads 2)
    set_tests_properties(fixture.run_extremes_${site} PROPERTIES
      FIXTURES_SETUP run_extremes FIXTURES_REQUIRED synth_extremes)
  endforeach()
  # An overcast sample-size segment (tests/apps/test_run_clipped_sky.cpp clips its deck).
  add_test(NAME fixture.synth_overcast_sample
    COMMAND $<TARGET_FILE:skydome_cli> synth --out "${CMAKE_BINARY_DIR}/fixtures/overcast_sample" --preset overcast
            --size sample --seed 4)
  set_tests_properties(fixture.synth_overcast_sample PROPERTIES FIXTURES_SETUP synth_overcast_sample)
  # The bundled sample with colour masks: what the rewritten (EXR, 8-bit) copies of it are held to.
  add_test(NAME fixture.run_extremes_sample
    COMMAND $<TARGET_FILE:skydome_cli> run "${PROJECT_SOURCE_DIR}/samples/street-clear/segment.json"
            -o "${extremes_dir}/sample_run" --preset fast --threads 2 --masks colour)
  set_tests_properties(fixture.run_extremes_sample PROPERTIES FIXTURES_SETUP run_extremes)
endif()
