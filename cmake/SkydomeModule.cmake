# skydome_add_module(NAME) makes the library skydome_<NAME>, exported as skydome::<NAME>, from
# <NAME>/src/*.cpp with public headers under <NAME>/include/skydome/<NAME>/.
function(skydome_add_module name)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
  set(target skydome_${name})
  if(NOT sources)
    return()  # a module whose issue has not landed yet
  endif()
  add_library(${target} ${sources})
  add_library(skydome::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES
    EXPORT_NAME ${name}
    OUTPUT_NAME skydome_${name}
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set_property(GLOBAL APPEND PROPERTY SKYDOME_EXPORTED_TARGETS ${target})
  set_property(GLOBAL APPEND PROPERTY SKYDOME_MODULE_TARGETS ${target})
endfunction()

# skydome_add_tests(MODULE LIBS...) makes one GoogleTest executable per tests/<MODULE>/*.cpp.
function(skydome_add_tests module)
  file(GLOB test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp")
  foreach(source ${test_sources})
    get_filename_component(stem ${source} NAME_WE)
    set(target ${module}_${stem})
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
    target_include_directories(${target} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
    target_compile_definitions(${target} PRIVATE
      SKYDOME_SHARED_DATA_DIR="${SKYDOME_SHARED_DATA_DIR}"
      SKYDOME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      SKYDOME_BINARY_DIR="${PROJECT_BINARY_DIR}")
    # SKYDOME_FIXTURES_<target>, when set by the caller: ctest fixtures its tests require.
    set(fixture_properties)
    if(DEFINED SKYDOME_FIXTURES_${target})
      set(fixture_properties PROPERTIES FIXTURES_REQUIRED "${SKYDOME_FIXTURES_${target}}")
    endif()
    gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST TEST_PREFIX "${module}." ${fixture_properties})
  endforeach()
endfunction()
