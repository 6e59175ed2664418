# A project outside bagnold that finds its installed rooms (tests/install).
cmake_minimum_required(VERSION 3.20)
project(bagnold_consumer LANGUAGES C CXX)
find_package(bagnold REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE bagnold::analysis bagnold::ed)
