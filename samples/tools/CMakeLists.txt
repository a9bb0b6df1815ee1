# Standalone: builds the program that writes samples/segment/ (it needs OpenCV, OpenEXR, Eigen
# and nlohmann-json, not the skydome library).
#   cmake -S samples/tools -B build-tools -G Ninja && ninja -C build-tools
#   build-tools/make_sample_segment samples/segment
cmake_minimum_required(VERSION 3.25)
project(skydome_sample_tools LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
find_package(OpenEXR 3 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
add_executable(make_sample_segment make_sample_segment.cpp)
target_link_libraries(make_sample_segment PRIVATE ${OpenCV_LIBS} OpenEXR::OpenEXR Eigen3::Eigen
                      nlohmann_json::nlohmann_json)
