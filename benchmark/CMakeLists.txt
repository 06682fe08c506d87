# Benchmarks, side by side with GUDHI when its headers are found (Debian
# libgudhi-dev). Not built by default: scripts/run_benchmarks.sh builds and runs them.
find_path(GUDHI_INCLUDE_DIR gudhi/Simplex_tree.h)

function(mr_add_benchmark name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  if(GUDHI_INCLUDE_DIR)
    target_include_directories(${name} PRIVATE ${GUDHI_INCLUDE_DIR})
    # Without GUDHI_USE_TBB GUDHI runs sequentially even with Parallel_tag.
    target_compile_definitions(${name} PRIVATE MR_WITH_GUDHI GUDHI_USE_TBB)
    if(TARGET CGAL::TBB_support)
      target_link_libraries(${name} PRIVATE CGAL::TBB_support)
    endif()
  endif()
endfunction()

mr_add_benchmark(benchmark_homology Simplicial_complex_d/benchmark_homology.cpp CGAL::Simplicial_complex_d)

mr_add_benchmark(benchmark_tangential_complex Tangential_complex_reconstruction/benchmark_tangential_complex.cpp
                 CGAL::Tangential_complex_reconstruction)
target_compile_definitions(benchmark_tangential_complex PRIVATE MR_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

mr_add_benchmark(benchmark_witness_complex Witness_complex/benchmark_witness_complex.cpp CGAL::Witness_complex)

# The tool's whole process against GUDHI's (reading, complex, fix, persistence).
find_package(nlohmann_json 3 REQUIRED)
mr_add_benchmark(benchmark_whole_process Tangential_complex_reconstruction/benchmark_whole_process.cpp
                 CGAL::Simplicial_complex_d nlohmann_json::nlohmann_json)
add_dependencies(benchmark_whole_process reconstruct_with_tangential_complex)
target_compile_definitions(benchmark_whole_process PRIVATE
                           MR_TANGENTIAL_TOOL="$<TARGET_FILE:reconstruct_with_tangential_complex>")

# The peers on one real-shape sample (GUDHI's tangential complex, CGAL's
# Advancing Front), for benchmark/real_shapes/run_real_shapes.py.
mr_add_benchmark(benchmark_real_shape_peers Tangential_complex_reconstruction/benchmark_real_shape_peers.cpp
                 CGAL::Simplicial_complex_d)
