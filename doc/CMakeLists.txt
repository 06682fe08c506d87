# `doc` target: the Doxygen reference of the three packages, with CGAL's
# Doxygen aliases defined in Doxyfile.in. The CTest test `doxygen_without_warnings`
# fails on any warning.
find_package(Doxygen)
if(NOT DOXYGEN_FOUND)
  message(STATUS "Doxygen not found: no `doc` target")
  return()
endif()
set(MR_DOC_OUTPUT ${CMAKE_BINARY_DIR}/doc)
configure_file(Doxyfile.in ${MR_DOC_OUTPUT}/Doxyfile @ONLY)
add_custom_target(doc COMMAND ${DOXYGEN_EXECUTABLE} ${MR_DOC_OUTPUT}/Doxyfile
                  WORKING_DIRECTORY ${MR_DOC_OUTPUT} COMMENT "Doxygen reference in ${MR_DOC_OUTPUT}/html")
if(BUILD_TESTING)
  add_test(NAME doxygen_without_warnings
           COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE} -DDOXYFILE=${MR_DOC_OUTPUT}/Doxyfile
                   -DLOG=${MR_DOC_OUTPUT}/warnings.log -P ${CMAKE_CURRENT_SOURCE_DIR}/check_doxygen.cmake
           WORKING_DIRECTORY ${MR_DOC_OUTPUT})
  set_tests_properties(doxygen_without_warnings PROPERTIES LABELS doc)
endif()
