skydome_add_module(fusion)
if(TARGET skydome_fusion)
  target_link_libraries(skydome_fusion
    PUBLIC skydome_core skydome_lidar
    PRIVATE ${OpenCV_LIBS} TBB::tbb spdlog::spdlog nlohmann_json::nlohmann_json)
  foreach(lower skydome_segmentation skydome_sky)
    if(TARGET ${lower})
      target_link_libraries(skydome_fusion PUBLIC ${lower})
    endif()
  endforeach()
endif()
if(TARGET skydome_fusion)
  target_compile_definitions(skydome_fusion PRIVATE SKYDOME_VERSION="${PROJECT_VERSION}")
endif()
