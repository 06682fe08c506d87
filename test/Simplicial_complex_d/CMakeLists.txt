mr_add_gtest(test_simplicial_complex_d Simplicial_complex_d test_topology.cpp test_io.cpp test_sample_evidence.cpp)
if(TARGET CGAL::TBB_support)  # the parallel manifold report against the sequential one
  target_link_libraries(test_simplicial_complex_d PRIVATE CGAL::TBB_support)
endif()

# The command-line example on bundled data and on bad input.
add_test(NAME analyze_complex_on_bundled_torus
         COMMAND analyze_complex --input ${PROJECT_SOURCE_DIR}/data/complexes/torus_mesh.off)
set_tests_properties(analyze_complex_on_bundled_torus PROPERTIES LABELS fast
  PASS_REGULAR_EXPRESSION "Betti numbers \\(Z/2\\): 1 2 1\n.*combinatorial manifold: yes\n  orientable: yes")
add_test(NAME analyze_complex_on_bundled_klein_bottle
         COMMAND analyze_complex --input ${PROJECT_SOURCE_DIR}/data/complexes/klein_bottle_R4.sc)
set_tests_properties(analyze_complex_on_bundled_klein_bottle PROPERTIES LABELS fast
  PASS_REGULAR_EXPRESSION "points in R\\^4.*Betti numbers \\(Z/2\\): 1 2 1\n.*combinatorial manifold: yes\n  orientable: no")
add_test(NAME analyze_complex_rejects_point_cloud
         COMMAND analyze_complex --input ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off)
set_tests_properties(analyze_complex_rejects_point_cloud PROPERTIES LABELS fast WILL_FAIL ON)
mr_add_tool_error_test(analyze_complex analyze_complex_error_message
  "${CMAKE_CURRENT_SOURCE_DIR}/bad_input/off_missing_header.off:1: expected the header 'OFF' or 'nOFF', found '1.0'"
  --input ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/off_missing_header.off)
mr_add_tool_error_test(analyze_complex analyze_complex_usage_error
  "the option '--input' is required (see --help)" --intrinsic-dimension 2)
add_test(NAME homology_of_standard_triangulations COMMAND homology_of_standard_triangulations)
set_tests_properties(homology_of_standard_triangulations PROPERTIES LABELS fast
  PASS_REGULAR_EXPRESSION "torus \\(8 x 8 grid\\): Betti numbers 1 2 1, Euler characteristic 0, a combinatorial manifold, orientable\nKlein bottle \\(8 x 8 grid\\): Betti numbers 1 2 1, Euler characteristic 0, a combinatorial manifold, not orientable\n3-sphere \\(boundary of the 4-simplex\\): Betti numbers 1 0 0 1, Euler characteristic 0, a combinatorial manifold, orientable\nbowtie: Betti numbers 1 0 0, Euler characteristic 1, not a manifold")
