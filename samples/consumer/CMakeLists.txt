# A downstream project: it knows nothing of skydome's build, only the installed package.
cmake_minimum_required(VERSION 3.20)
project(skydome_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(skydome 0.1 REQUIRED)
add_executable(skydome_consumer main.cpp)
target_link_libraries(skydome_consumer PRIVATE skydome::skydome)
