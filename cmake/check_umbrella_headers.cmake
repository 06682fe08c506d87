# Checks that the umbrella header <CGAL/PACKAGE.h> of each package in
# PACKAGES (a ;-list) includes every public header of the package: those in
# include/CGAL/PACKAGE/ and include/CGAL/PACKAGE/IO/, but not internal/ and
# not the headers that compile the package once (they refuse to be included
# without their macro). Run with cmake -DSOURCE_DIR=... -DPACKAGES=... -P.
cmake_minimum_required(VERSION 3.20)
set(compile_once Function_definitions.h Explicit_instantiations.h)
set(missing "")
foreach(package IN LISTS PACKAGES)
  set(root ${SOURCE_DIR}/${package}/include/CGAL)
  file(READ ${root}/${package}.h umbrella)
  file(GLOB headers RELATIVE ${root} ${root}/${package}/*.h ${root}/${package}/IO/*.h)
  foreach(header IN LISTS headers)
    get_filename_component(name ${header} NAME)
    if(name IN_LIST compile_once)
      continue()
    endif()
    string(FIND "${umbrella}" "#include <CGAL/${header}>" at)
    if(at EQUAL -1)
      list(APPEND missing "<CGAL/${package}.h> does not include <CGAL/${header}>")
    endif()
  endforeach()
endforeach()
include(${CMAKE_CURRENT_LIST_DIR}/fail_if_missing.cmake)
fail_if_missing("umbrella headers that miss a public header of their package:" "${missing}")
