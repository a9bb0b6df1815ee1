# One Google Benchmark executable per bench/*.cpp. Benchmarks are never tests.
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(source ${bench_sources})
  get_filename_component(stem ${source} NAME_WE)
  add_executable(bench_${stem} ${source})
  target_link_libraries(bench_${stem} PRIVATE skydome::skydome benchmark::benchmark TBB::tbb)
endforeach()
# The CGAL peer of the ray caster (issue 7) needs CGAL itself; nothing else in bench/ does.
target_link_libraries(bench_bench_ray_peers PRIVATE CGAL::CGAL)
# The Pareto plot of scripts/measure-presets draws with OpenCV (no plotting package is installed).
target_include_directories(bench_plot_pareto PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(bench_plot_pareto PRIVATE ${OpenCV_LIBS})
target_include_directories(bench_decode_images PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(bench_decode_images PRIVATE ${OpenCV_LIBS})
target_include_directories(bench_compare_domes PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(bench_compare_domes PRIVATE ${OpenCV_LIBS})
target_include_directories(bench_same_outputs PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(bench_same_outputs PRIVATE ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
# --blob-table reads the overexposed blobs with OpenCV.
target_include_directories(bench_geometry_masks PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(bench_geometry_masks PRIVATE ${OpenCV_LIBS})
