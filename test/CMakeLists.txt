find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per area keeps the number of translation units small.
function(mr_add_gtest name package)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE CGAL::${package} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    MR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MR_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fast)
endfunction()

add_subdirectory(Simplicial_complex_d)
add_subdirectory(Tangential_complex_reconstruction)
add_subdirectory(Witness_complex)
add_subdirectory(fuzz)

# cmake --install, then find_package(Manifold_reconstruction) from a user's project.
add_test(NAME install_and_find_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install_test
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install_consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run_install_test.cmake)
set_tests_properties(install_and_find_package PROPERTIES LABELS install)
