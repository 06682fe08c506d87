# A user's project: finds the installed packages and builds against them,
# with the tangential complex's heaviest templates compiled once
# (instances.cpp) and extern elsewhere, as the manual recommends.
cmake_minimum_required(VERSION 3.20)
project(Install_consumer LANGUAGES CXX)
find_package(Manifold_reconstruction 0.1 REQUIRED)
add_executable(consumer consumer.cpp instances.cpp)
target_link_libraries(consumer PRIVATE CGAL::Tangential_complex_reconstruction CGAL::Witness_complex)
target_compile_definitions(consumer PRIVATE CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INSTANCES_COMPILED)
