find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per area, its sources compiled as one translation unit
# (CMake's unity build): the package's headers are parsed and its templates
# instantiated once, not once per source. Measured 2026-12-18 (-O3, 2 cores):
# the three tangential sources 93 s together against 226 s apart. Helpers the
# sources share live in common/ so that their names do not collide.
function(mr_add_gtest name package)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  target_link_libraries(${name} PRIVATE CGAL::${package} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    MR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MR_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fast)
endfunction()

# Runs TOOL with the remaining arguments; it must exit with 2 and print
# exactly "TOOL: error: EXPECTED" on stderr.
function(mr_add_tool_error_test tool name expected)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:${tool}> "-DARGS=${ARGN}" -DEXPECTED_EXIT=2
            "-DEXPECTED_STDERR=${tool}: error: ${expected}\n"
            -P ${PROJECT_SOURCE_DIR}/cmake/check_command_output.cmake)
  set_tests_properties(${name} PROPERTIES LABELS fast)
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

# Each package's umbrella header includes every public header of the package.
add_test(NAME umbrella_headers_include_every_public_header
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 "-DPACKAGES=Simplicial_complex_d;Tangential_complex_reconstruction;Witness_complex"
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_umbrella_headers.cmake)
set_tests_properties(umbrella_headers_include_every_public_header PROPERTIES LABELS fast)

# Each package's PackageDescription.txt names every entity of its reference group.
foreach(entry "Simplicial_complex_d;PkgSimplicialComplexDRef"
              "Tangential_complex_reconstruction;PkgTangentialComplexReconstructionRef"
              "Witness_complex;PkgWitnessComplexRef")
  list(GET entry 0 package)
  list(GET entry 1 group)
  add_test(NAME package_description_names_everything_${package}
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DPACKAGE=${package} -DGROUP=${group}
                   -P ${PROJECT_SOURCE_DIR}/cmake/check_package_description.cmake)
  set_tests_properties(package_description_names_everything_${package} PROPERTIES LABELS fast)
endforeach()

# Each package's manual gives every message its headers throw as std::invalid_argument.
foreach(package Simplicial_complex_d Tangential_complex_reconstruction Witness_complex)
  add_test(NAME manual_gives_every_error_message_${package}
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DPACKAGE=${package}
                   -DMANUAL=doc/${package}/${package}.txt -P ${PROJECT_SOURCE_DIR}/cmake/check_errors_documented.cmake)
  set_tests_properties(manual_gives_every_error_message_${package} PROPERTIES LABELS fast)
endforeach()
