# The three header-only packages as INTERFACE targets CGAL::<Package>, and
# their installation with a CMake package configuration.

set(MR_PACKAGES Simplicial_complex_d Tangential_complex_reconstruction Witness_complex)

foreach(package IN LISTS MR_PACKAGES)
  add_library(${package} INTERFACE)
  add_library(CGAL::${package} ALIAS ${package})
  target_include_directories(${package} INTERFACE
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/${package}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${package} INTERFACE cxx_std_17)
  install(DIRECTORY ${package}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()

target_link_libraries(Simplicial_complex_d INTERFACE CGAL::CGAL CGAL::Eigen3_support)

# In this tree the core's heaviest functions (its principal component
# analysis and neighbor search: Eigen's solvers and CGAL's kd-tree) are
# compiled once and linked (see internal/Compiled_functions.h); installed,
# the package stays header-only.
add_library(simplicial_complex_d_functions STATIC Simplicial_complex_d/src/functions.cpp)
target_include_directories(simplicial_complex_d_functions PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/Simplicial_complex_d/include>)
target_link_libraries(simplicial_complex_d_functions PUBLIC CGAL::CGAL CGAL::Eigen3_support)
target_compile_definitions(simplicial_complex_d_functions PUBLIC CGAL_SIMPLICIAL_COMPLEX_D_FUNCTIONS_COMPILED)
target_compile_features(simplicial_complex_d_functions PUBLIC cxx_std_17)
set_target_properties(simplicial_complex_d_functions PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(Simplicial_complex_d INTERFACE $<BUILD_INTERFACE:simplicial_complex_d_functions>)
foreach(package Tangential_complex_reconstruction Witness_complex)
  target_link_libraries(${package} INTERFACE Simplicial_complex_d)
  if(TARGET CGAL::TBB_support)
    target_link_libraries(${package} INTERFACE CGAL::TBB_support)
  endif()
endforeach()

# In this tree the tangential complex's heaviest templates (its
# triangulations and the removal of inconsistencies, most of a translation
# unit's compile time) are compiled once and linked; installed, the package
# stays header-only.
add_library(tangential_instances STATIC Tangential_complex_reconstruction/src/instances.cpp)
target_include_directories(tangential_instances PRIVATE ${PROJECT_SOURCE_DIR}/Tangential_complex_reconstruction/include)
target_link_libraries(tangential_instances PUBLIC Simplicial_complex_d)
if(TARGET CGAL::TBB_support)
  target_link_libraries(tangential_instances PUBLIC CGAL::TBB_support)
endif()
target_compile_definitions(tangential_instances PUBLIC CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INSTANCES_COMPILED)
set_target_properties(tangential_instances PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(Tangential_complex_reconstruction INTERFACE $<BUILD_INTERFACE:tangential_instances>)
target_compile_definitions(Tangential_complex_reconstruction INTERFACE
  $<BUILD_INTERFACE:CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INSTANCES_COMPILED>)

set(MR_CONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Manifold_reconstruction)
install(TARGETS ${MR_PACKAGES} EXPORT Manifold_reconstruction_targets)
install(EXPORT Manifold_reconstruction_targets NAMESPACE CGAL::
        FILE Manifold_reconstructionTargets.cmake DESTINATION ${MR_CONFIG_DIR})

include(CMakePackageConfigHelpers)
set(MR_WITH_TBB OFF)
if(TARGET CGAL::TBB_support)
  set(MR_WITH_TBB ON)
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/Manifold_reconstructionConfig.cmake.in
  ${PROJECT_BINARY_DIR}/Manifold_reconstructionConfig.cmake INSTALL_DESTINATION ${MR_CONFIG_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/Manifold_reconstructionConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/Manifold_reconstructionConfig.cmake
              ${PROJECT_BINARY_DIR}/Manifold_reconstructionConfigVersion.cmake
        DESTINATION ${MR_CONFIG_DIR})
