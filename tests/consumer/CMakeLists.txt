# A tiny program built against the *installed* fieldstar package (find_package), run by ctest.
cmake_minimum_required(VERSION 3.21)
project(fieldstar_consumer LANGUAGES CXX)
find_package(fieldstar 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE fieldstar::core fieldstar::assets)
