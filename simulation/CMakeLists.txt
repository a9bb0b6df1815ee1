skydome_add_module(simulation)
if(TARGET skydome_simulation)
  target_link_libraries(skydome_simulation
    PUBLIC skydome_core skydome_lidar
    PRIVATE embree ${OpenCV_LIBS} OpenEXR::OpenEXR TBB::tbb spdlog::spdlog nlohmann_json::nlohmann_json)
  if(TARGET skydome_sky)
    target_link_libraries(skydome_simulation PUBLIC skydome_sky)
  endif()
endif()
