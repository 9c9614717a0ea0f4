cmake_minimum_required(VERSION 3.16)
project(my_solvers LANGUAGES CXX)
find_package(kuka_kdl REQUIRED)
add_library(my_solvers MODULE lma_plugin.cpp)  # MODULE: a library to dlopen(), not to link
target_compile_features(my_solvers PRIVATE cxx_std_17)
target_link_libraries(my_solvers PRIVATE kuka_kdl::kuka_kdl)
