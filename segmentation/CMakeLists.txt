skydome_add_module(segmentation)
if(TARGET skydome_segmentation)
  target_link_libraries(skydome_segmentation PUBLIC skydome_core PRIVATE ${OpenCV_LIBS} TBB::tbb)
endif()
