# A user's project: finds the installed packages and builds against them.
cmake_minimum_required(VERSION 3.20)
project(Install_consumer LANGUAGES CXX)
find_package(Manifold_reconstruction 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL::Tangential_complex_reconstruction CGAL::Witness_complex)
