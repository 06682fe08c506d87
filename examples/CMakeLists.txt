find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3 REQUIRED)

add_executable(analyze_complex Simplicial_complex_d/analyze_complex.cpp)
target_link_libraries(analyze_complex PRIVATE CGAL::Simplicial_complex_d Boost::program_options nlohmann_json::nlohmann_json)

add_executable(homology_of_standard_triangulations Simplicial_complex_d/homology_of_standard_triangulations.cpp)
target_link_libraries(homology_of_standard_triangulations PRIVATE CGAL::Simplicial_complex_d)

add_executable(reconstruct_with_tangential_complex Tangential_complex_reconstruction/reconstruct_with_tangential_complex.cpp)
target_link_libraries(reconstruct_with_tangential_complex PRIVATE CGAL::Tangential_complex_reconstruction
                      Boost::program_options nlohmann_json::nlohmann_json)

foreach(example tangential_complex_of_a_torus reconstruct_from_a_file inspect_inconsistencies given_tangent_spaces
                sparsify_then_reconstruct)
  add_executable(${example} Tangential_complex_reconstruction/${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL::Tangential_complex_reconstruction)
endforeach()

add_executable(reconstruct_with_witness_complex Witness_complex/reconstruct_with_witness_complex.cpp)
target_link_libraries(reconstruct_with_witness_complex PRIVATE CGAL::Witness_complex
                      Boost::program_options nlohmann_json::nlohmann_json)

foreach(example multiscale_reconstruction_of_a_torus witness_complex_of_a_distance_matrix multiscale_step_by_step)
  add_executable(${example} Witness_complex/${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL::Witness_complex)
endforeach()
