# Installs the build tree into a fresh prefix, then configures, builds and runs
# a consumer project against that prefix alone.
set(prefix ${WORK}/prefix)
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} RESULT_VARIABLE code OUTPUT_QUIET)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "cmake --install failed")
endif()
if(EXISTS ${prefix}/include/CGAL/Simplicial_complex_d/internal/Simplex_table.h AND
   EXISTS ${prefix}/include/CGAL/Tangential_complex_reconstruction/version.h)
  message(STATUS "headers installed")
else()
  message(FATAL_ERROR "headers missing from the install prefix")
endif()
# Unoptimized (no build type): the test is about finding and compiling the
# installed headers, and -O3 would add 20 s to the longest test of the suite.
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK}/build -DCMAKE_PREFIX_PATH=${prefix}
                        -DCMAKE_BUILD_TYPE= RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "configuring the consumer failed:\n${out}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/build RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "building the consumer failed:\n${out}")
endif()
execute_process(COMMAND ${WORK}/build/consumer RESULT_VARIABLE code OUTPUT_VARIABLE out)
if(NOT code EQUAL 0 OR NOT out STREQUAL "1 2 1 1 1 100\n")
  message(FATAL_ERROR "the consumer printed [${out}], expected [1 2 1 1 1 100]")
endif()
