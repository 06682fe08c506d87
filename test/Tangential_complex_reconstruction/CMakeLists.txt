mr_add_gtest(test_tangential_complex_reconstruction Tangential_complex_reconstruction
             test_tangential_complex.cpp test_intrinsic_dimension.cpp test_inconsistency_removal.cpp test_removal_building_blocks.cpp
             test_manifolds_with_boundary.cpp)

# The command-line tool: results in its JSON report, outputs, errors.
set(tc_tool $<TARGET_FILE:reconstruct_with_tangential_complex>)
set(tc_out ${CMAKE_CURRENT_BINARY_DIR})
# Runs the tool with ARGS and checks values of its JSON report (see
# check_json_report.cmake); an optional fifth argument gives its LESS checks.
function(tc_tool_report name args checks files)
  add_test(NAME tangential_tool_${name}
    COMMAND ${CMAKE_COMMAND} -DCOMMAND=${tc_tool} "-DARGS=${args};--quiet;--report;${tc_out}/${name}.json"
            -DREPORT=${tc_out}/${name}.json "-DCHECKS=${checks}" "-DFILES=${files}" "-DLESS=${ARGV4}"
            -P ${PROJECT_SOURCE_DIR}/cmake/check_json_report.cmake)
endfunction()
tc_tool_report(torus_report
  "--input;${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off;-k;2;--output;${tc_out}/torus.off"
  "betti_numbers_z2=[1,2,1];is_manifold=ON;is_pseudomanifold=ON;inconsistent_simplices=0;input/points=1307;input/ambient_dimension=3;intrinsic_dimension/source=given;f_vector/0=1307"
  ${tc_out}/torus.off)
# A sphere without 12 caps 2.8 spacings in radius (3000 points, rims about
# 18 spacings long): the stars close them all; the simplices across 3 of
# them, every vertex on a rim and longer than 3 local spacings, are cut
# (until 2026-12-25 the answer was a closed sphere, warned of by the rims
# the sample shows, which a closed answer still is). The closed torus shows
# none (sample_boundary/chains 0), and with --closed nothing is looked for
# (sample_boundary null).
tc_tool_report(closed_over_holes
  "--input;${PROJECT_SOURCE_DIR}/test/Witness_complex/data/sphere_12_holes_3000.txt"
  "betti_numbers_z2=[1,3,0];is_manifold=ON;has_boundary=ON;boundary/components=4;long_simplices=0;cut_out/long_simplices=10"
  "")
tc_tool_report(torus_without_rims
  "--input;${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off"
  "betti_numbers_z2=[1,2,1];sample_boundary/chains=0" "")
tc_tool_report(closed_over_holes_with_closed
  "--input;${PROJECT_SOURCE_DIR}/test/Witness_complex/data/sphere_12_holes_3000.txt;--closed"
  "betti_numbers_z2=[1,0,1];sample_boundary=" "")
set_tests_properties(tangential_tool_closed_over_holes tangential_tool_torus_without_rims tangential_tool_closed_over_holes_with_closed
                     PROPERTIES LABELS fast)
# Removal: the grid-like Klein bottle has 3331 inconsistent simplices before.
tc_tool_report(klein_removal
  "--input;${PROJECT_SOURCE_DIR}/data/gudhi/Kl.off;-k;2;--time-limit;0;--max-rounds;200"
  "strategy=automatic;points_used=10000;inconsistent_simplices_before=3331;inconsistent_simplices=0;inconsistent_configurations=0;betti_numbers_z2=[1,2,1];is_manifold=ON;removal/time_limit_reached=OFF;quality/simplices=20000;sparsification_radius=0.0"
  "")
# Repair: weights leave SO(3) inconsistent; the repair makes it a manifold
# (RP^3: Z/2 Betti numbers 1 1 1 1). Without it, one round leaves a non-manifold.
tc_tool_report(so3_repair
  "--input;${PROJECT_SOURCE_DIR}/data/gudhi/SO3_10000.off;-k;3;--time-limit;0"
  "inconsistent_simplices_before=3190;inconsistent_simplices=0;inconsistent_configurations=0;betti_numbers_z2=[1,1,1,1];is_manifold=ON;repair/enabled=ON;repair/added_simplices=0;f_vector/0=10000"
  "")
tc_tool_report(so3_without_repair
  "--input;${PROJECT_SOURCE_DIR}/data/gudhi/SO3_10000.off;-k;3;--no-repair;--max-rounds;1"
  "inconsistent_simplices_before=3190;inconsistent_simplices=1358;complete=OFF;is_manifold=ON;repair/enabled=OFF;repair/regions=0;removal/rounds=1"
  "")
tc_tool_report(sparsified_sphere
  "--input;${PROJECT_SOURCE_DIR}/data/gudhi/sphere3D_2646.off;-k;2;--sparsify;auto;--strategy;skyline-weights"
  "strategy=skyline-weights;input/points=2646;betti_numbers_z2=[1,0,1];is_manifold=ON;inconsistent_simplices=0"
  "")
tc_tool_report(smoothed_sphere
  "--input;${PROJECT_SOURCE_DIR}/data/gudhi/sphere3D_2646.off;-k;2;--smooth;2"
  "smoothing_passes=2;betti_numbers_z2=[1,0,1];is_manifold=ON;inconsistent_simplices=0"
  "")
add_test(NAME tangential_tool_sparsify_keeps_fewer_points
  COMMAND reconstruct_with_tangential_complex --input ${PROJECT_SOURCE_DIR}/data/gudhi/sphere3D_2646.off -k 2 --sparsify 0.05)
set_tests_properties(tangential_tool_sparsify_keeps_fewer_points PROPERTIES
  PASS_REGULAR_EXPRESSION "2646 points in R\\^3, [0-9]+ kept by sparsification\n.*manifold: yes")
add_test(NAME tangential_tool_output_reads_back
  COMMAND analyze_complex --input ${tc_out}/torus.off)
set_tests_properties(tangential_tool_output_reads_back PROPERTIES DEPENDS tangential_tool_torus_report
  PASS_REGULAR_EXPRESSION "1307 points in R\\^3.*Betti numbers \\(Z/2\\): 1 2 1\n.*combinatorial manifold: yes")
tc_tool_report(three_sphere_auto_dimension
  "--input;${PROJECT_SOURCE_DIR}/data/gudhi/S3_in_R4_2k_uniform.off;-k;auto;--threads;2;--output;${tc_out}/s3.txt"
  "betti_numbers_z2=[1,0,0,1];is_manifold=ON;intrinsic_dimension/value=3;intrinsic_dimension/source=estimated;threads=2"
  ${tc_out}/s3.txt)
add_test(NAME tangential_tool_summary
  COMMAND reconstruct_with_tangential_complex --input ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off -k 2)
set_tests_properties(tangential_tool_summary PROPERTIES
  PASS_REGULAR_EXPRESSION "intrinsic dimension: 2 \\(given\\)\nsmoothing: 0 passes \\(auto, normal spread 0\\.0[0-2][0-9]*\\)\ntangent spaces: local PCA \\(the file gives no normals\\)\ninconsistent simplices: 0 before removal, 0 after \\(automatic, 0 rounds\\)\n.*Betti numbers \\(Z/2\\): 1 2 1\n.*manifold: yes")

function(tc_tool_error name expected)
  mr_add_tool_error_test(reconstruct_with_tangential_complex tangential_tool_error_${name} "${expected}" ${ARGN})
endfunction()
tc_tool_error(k_not_below_D "the intrinsic dimension k = 3 must be smaller than the ambient dimension D = 3"
              --input ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off -k 3)
tc_tool_error(k_zero "--intrinsic-dimension must be a whole number of at least 1, or 'auto', got '0' (see --help)"
              --input ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off -k 0)
tc_tool_error(bad_file "${PROJECT_SOURCE_DIR}/test/Simplicial_complex_d/bad_input/off_nan.off:4: coordinate 'nan' is not finite"
              --input ${PROJECT_SOURCE_DIR}/test/Simplicial_complex_d/bad_input/off_nan.off -k 2)
tc_tool_error(too_few_points "a tangential complex of dimension 2 needs at least 4 points, got 3"
              --input ${CMAKE_CURRENT_SOURCE_DIR}/data/three_points.xyz -k 2)
tc_tool_error(output_extension "unknown output format '.obj' for ${tc_out}/x.obj: use .off or .ply (complexes of dimension 2 at most) or .txt (any dimension) (see --help)"
              --input ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off -k 2 --output ${tc_out}/x.obj)
tc_tool_error(bad_strategy "unknown inconsistency removal strategy 'anneal' (expected automatic, skyline-weights, perturb-weights or perturb-positions) (see --help)"
              --input ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off -k 2 --strategy anneal)
tc_tool_error(bad_sparsify "--sparsify must be a positive radius or 'auto', got '-1'"
              --input ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off -k 2 --sparsify -1)
tc_tool_error(bad_time_limit "--time-limit must be a number of seconds, at least 0 (see --help)"
              --input ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off -k 2 --time-limit -3)
tc_tool_error(bad_star_reach "--star-reach must be positive (see --help)"
              --input ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off -k 2 --star-reach 0)
tc_tool_error(sparsify_too_much "the sparsification radius 100.000000 keeps 1 points, fewer than k + 2"
              --input ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off -k 2 --sparsify 100)
tc_tool_error(bad_smooth "--smooth must be 'auto' or a number of passes, at least 0, got 'lots' (see --help)"
              --input ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off -k 2 --smooth lots)
tc_tool_error(off_for_3_manifold "--output ${tc_out}/s3.off: OFF and PLY files hold complexes of dimension at most 2, not 3: use .txt (see --help)"
              --input ${PROJECT_SOURCE_DIR}/data/gudhi/S3_in_R4_2k_uniform.off -k 3 --quiet --output ${tc_out}/s3.off)

# Hostile and degenerate input: a specific error, or the right result.
set(tc_bad ${PROJECT_SOURCE_DIR}/test/degenerate_input)
tc_tool_error(empty_file "${PROJECT_SOURCE_DIR}/test/Simplicial_complex_d/bad_input/off_empty.off: the file is empty or holds only comments"
              --input ${PROJECT_SOURCE_DIR}/test/Simplicial_complex_d/bad_input/off_empty.off -k 2)
tc_tool_error(all_identical "all 5 points are identical: nothing to reconstruct" --input ${tc_bad}/all_identical.off -k 2)
tc_tool_error(duplicates "points 4 and 12 are identical: remove duplicate points first" --input ${tc_bad}/duplicates.off -k 2)
tc_tool_error(collinear "the points are collinear: their affine span has dimension 1, smaller than the intrinsic dimension k = 2"
              --input ${tc_bad}/collinear.off -k 2)
tc_tool_error(tiny_coordinates "points 0 and 1 differ, but their squared distance underflows to 0 in double precision: rescale the points"
              --input ${tc_bad}/tiny_coordinates.off -k 2)
tc_tool_error(huge_coordinates "point 0 has the coordinate 1e+300: squared distances overflow beyond 5.7735e+149; rescale the points"
              --input ${tc_bad}/huge_coordinates.off -k 2)
tc_tool_report(collinear_curve "--input;${tc_bad}/collinear.off;-k;1"
  "betti_numbers_z2=[1,0];is_manifold=ON;inconsistent_simplices=0;f_vector=[30,29]" "")
# Every square of the grid is cocircular; the disk has a boundary, outside the
# theory, where the removal moves points (the report's quality says how far).
tc_tool_report(planar_grid "--input;${tc_bad}/planar_grid.off;-k;2"
  "betti_numbers_z2=[1,0,0];is_manifold=ON;inconsistent_simplices=0;f_vector/0=64" "")
set_tests_properties(tangential_tool_collinear_curve tangential_tool_planar_grid PROPERTIES LABELS fast)

# A sample with boundary: a disk, its boundary a circle, reported as such; the
# stars of boundary points are partial and stay local.
tc_tool_report(hemisphere_boundary
  "--input;${CMAKE_CURRENT_SOURCE_DIR}/data/hemisphere_2000.txt;-k;2"
  "betti_numbers_z2=[1,0,0];is_manifold=ON;has_boundary=ON;boundary/components=1;boundary/betti_numbers_z2=[1,1];inconsistent_simplices=0;repair/retriangulated_regions=0;warnings=[];f_vector/0=2000"
  "")
tc_tool_report(torus_has_no_boundary
  "--input;${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off;-k;2"
  "has_boundary=OFF;boundary/facets=0;boundary/betti_numbers_z2=[];stars/truncated_stars=0;warnings=[]"
  "")
set_tests_properties(tangential_tool_hemisphere_boundary tangential_tool_torus_has_no_boundary PROPERTIES LABELS fast)

# The report's timings cover the whole run: every phase is there, and the
# phases add up to the total (nothing left unaccounted).
set(tc_phases read dimension_estimate smoothing neighbors tangent_spaces stars inconsistency_detection
    reconstruction_setup inconsistency_removal tangent_space_retry complex homology_and_checks quality write_complex report)
set(tc_phase_checks "0<timings_seconds/total;-0.000001<timings_seconds/unaccounted;timings_seconds/unaccounted<0.000001")
foreach(phase IN LISTS tc_phases)
  list(APPEND tc_phase_checks "-0.000001<timings_seconds/${phase}")
endforeach()
tc_tool_report(timings_cover_the_run
  "--input;${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off;--output;${tc_out}/timed_torus.txt"
  "betti_numbers_z2=[1,2,1]" "${tc_out}/timed_torus.txt" "${tc_phase_checks}")
set_tests_properties(tangential_tool_timings_cover_the_run PROPERTIES LABELS fast)

# A sample too sparse for k = 3 (2000 points of the flat 3-torus): the
# inconsistent simplices left form one region over most of the points, and
# the warnings say that a denser sample, not more time, is what helps.
tc_tool_report(sparse_3_torus_warns
  "--input;${CMAKE_CURRENT_SOURCE_DIR}/data/sparse_flat_3_torus_2000.txt;-k;3;--max-rounds;2;--time-limit;0;--no-repair"
  "complete=OFF;cut_out/regions=1;inconsistent_simplices=5987;inconsistent_regions/left=1;inconsistent_regions/largest_vertices=1832;warnings/2=oneinconsistentregionspans1832ofthe2000points,toowidetorepair:thesampleisprobablytoosparseforitsintrinsicdimension(moretimefortheremovalrarelyhelps,adensersampledoes)"
  "")
set_tests_properties(tangential_tool_sparse_3_torus_warns PROPERTIES LABELS fast)

# The intrinsic dimension is estimated when it is not given.
tc_tool_report(dimension_by_default "--input;${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off"
  "intrinsic_dimension/source=estimated;intrinsic_dimension/value=2;betti_numbers_z2=[1,2,1];is_manifold=ON" "")
set_tests_properties(tangential_tool_dimension_by_default PROPERTIES LABELS fast)

# Noise by default: a noisy sphere (Gaussian, sigma 0.01) is smoothed by one
# pass, which it needs; the dimension is estimated first, on the input.
set(tc_noisy ${CMAKE_CURRENT_SOURCE_DIR}/data/noisy_sphere_3000.txt)
tc_tool_report(noisy_sphere_smoothed "--input;${tc_noisy};-k;auto"
  "smoothing/mode=auto;smoothing/passes=1;smoothing_passes=1;intrinsic_dimension/value=2;betti_numbers_z2=[1,0,1];is_manifold=ON;inconsistent_simplices=0;has_boundary=OFF;f_vector/0=3000"
  "")
tc_tool_report(noisy_sphere_not_smoothed "--input;${tc_noisy};-k;2;--smooth;0;--no-repair;--max-rounds;2"
  "smoothing/mode=given;smoothing_passes=0;smoothing/normal_spreads=[];complete=OFF;is_manifold=ON" "")
add_test(NAME tangential_tool_noisy_sphere_summary COMMAND reconstruct_with_tangential_complex --input ${tc_noisy} -k 2)
set_tests_properties(tangential_tool_noisy_sphere_summary PROPERTIES
  PASS_REGULAR_EXPRESSION "smoothing: 1 pass \\(auto, normal spread 0\\.1[0-9]*\\)\n.*manifold: yes, closed\nwarning: the sample looked noisy \\(its points spread across the manifold by 0\\.1[0-9]+ times the local spacing\\): it was denoised by 1 pass of projection onto local PCA planes, which took the inconsistent simplices from [0-9]+ to [0-9]+ \\(spread 0\\.0[0-2][0-9]\\); the complex's vertices are the denoised points \\(--smooth 0 keeps the input\\)\ntime:")
set_tests_properties(tangential_tool_noisy_sphere_smoothed tangential_tool_noisy_sphere_not_smoothed
  tangential_tool_noisy_sphere_summary PROPERTIES LABELS fast)

# Files with normals (CGAL's .xyz: x y z nx ny nz) are points of R^3 with
# normals, never points of R^6. By default the stars are computed from the
# normals and by PCA, and the tangent spaces whose stars disagree less are
# kept: a torus's exact normals win, a cube's face normals, which jump at the
# creases, lose; forced, they leave the cube partial.
set(tc_torus_normals ${CMAKE_CURRENT_SOURCE_DIR}/data/torus_normals_700.xyz)
set(tc_cube_normals ${CMAKE_CURRENT_SOURCE_DIR}/data/cube_face_normals_2000.xyz)
tc_tool_report(smooth_normals_kept "--input;${tc_torus_normals}"
  "input/format=XYZ;input/normals=ON;input/ambient_dimension=3;intrinsic_dimension/value=2;tangent_spaces/source=normals;tangent_spaces/normals_mode=auto;betti_numbers_z2=[1,2,1];is_manifold=ON;complete=ON"
  "" "tangent_spaces/inconsistent_simplices/normals<tangent_spaces/inconsistent_simplices/pca")
tc_tool_report(crease_normals_left "--input;${tc_cube_normals}"
  "input/normals=ON;input/ambient_dimension=3;tangent_spaces/source=pca;tangent_spaces/retried=OFF;betti_numbers_z2=[1,0,1];is_manifold=ON;complete=ON"
  "" "tangent_spaces/inconsistent_simplices/pca<tangent_spaces/inconsistent_simplices/normals")
# Normals of local PCA on 15 points (as files of other software hold): their
# stars disagree less than ours, but their removal leaves inconsistencies;
# ours, tried too, leave none and are kept.
tc_tool_report(normals_retried "--input;${CMAKE_CURRENT_SOURCE_DIR}/data/cube_pca15_normals_2000.xyz"
  "tangent_spaces/source=pca;tangent_spaces/retried=ON;tangent_spaces/inconsistent_simplices_left/pca=0;betti_numbers_z2=[1,0,1];is_manifold=ON;complete=ON"
  "" "tangent_spaces/inconsistent_simplices/normals<tangent_spaces/inconsistent_simplices/pca;0<tangent_spaces/inconsistent_simplices_left/normals")
# Forced, the face normals are used whatever they leave; whether their last
# region is repaired depends on where the moves stop, which is timed (fail
# fast: 4 s without progress), so complete or partial depends on the
# machine's speed (partial here, complete under the sanitizers): not checked.
tc_tool_report(crease_normals_forced "--input;${tc_cube_normals};--normals;use"
  "tangent_spaces/source=normals;tangent_spaces/normals_mode=use;tangent_spaces/retried=OFF;is_manifold=ON" "")
tc_tool_report(normals_ignored "--input;${tc_torus_normals};--normals;ignore"
  "input/normals=ON;tangent_spaces/source=pca;tangent_spaces/why=--normalsignore;betti_numbers_z2=[1,2,1]" "")
tc_tool_report(no_normals_in_the_file "--input;${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off"
  "input/normals=OFF;tangent_spaces/source=pca;tangent_spaces/why=thefilegivesnonormals" "")
set_tests_properties(tangential_tool_smooth_normals_kept tangential_tool_crease_normals_left tangential_tool_normals_retried
  tangential_tool_crease_normals_forced tangential_tool_normals_ignored tangential_tool_no_normals_in_the_file
  PROPERTIES LABELS fast)
tc_tool_error(xyz_of_four_columns "${PROJECT_SOURCE_DIR}/test/Simplicial_complex_d/bad_input/xyz_four_columns.xyz:1: expected 3 numbers a row (x y z) or 6 (x y z nx ny nz), as in CGAL's .xyz and .pwn files, found 4: points of another dimension go in a .txt, .csv or .tsv file"
              --input ${PROJECT_SOURCE_DIR}/test/Simplicial_complex_d/bad_input/xyz_four_columns.xyz)
tc_tool_error(normals_required_but_none "--normals use: the file gives no normals"
              --input ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off --normals use)
tc_tool_error(normals_of_a_curve "--normals use: normals give the tangent spaces of a hypersurface only (k = D - 1), here k = 1 in R^3"
              --input ${tc_torus_normals} -k 1 --normals use)
tc_tool_error(bad_normals_mode "--normals must be 'auto', 'use' or 'ignore', got 'maybe' (see --help)"
              --input ${tc_torus_normals} --normals maybe)

add_test(NAME tangential_complex_of_a_torus COMMAND tangential_complex_of_a_torus)

# The examples of one task each print the results the manual gives.
add_test(NAME example_reconstruct_from_a_file
  COMMAND reconstruct_from_a_file ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off 2 ${tc_out}/example_torus.off)
set_tests_properties(example_reconstruct_from_a_file PROPERTIES LABELS fast
  PASS_REGULAR_EXPRESSION "^1307 points, 2614 simplices of dimension 2, Z/2 Betti numbers 1 2 1, manifold: yes\n$")
add_test(NAME example_inspect_inconsistencies COMMAND inspect_inconsistencies ${PROJECT_SOURCE_DIR}/data/gudhi/Kl.off)
set_tests_properties(example_inspect_inconsistencies PROPERTIES LABELS fast
  PASS_REGULAR_EXPRESSION "^stars computed: 3331 inconsistent triangles, 950 inconsistent configurations\nafter 3 rounds of weights and moves: [1-9][0-9]* inconsistent triangles in [1-9][0-9]* regions\n  for instance the triangle [0-9]+ [0-9]+ [0-9]+\nwith the repair: consistent, [1-9][0-9]* of [1-9][0-9]* regions repaired\nmanifold: yes, orientable: no\n$")
add_test(NAME example_given_tangent_spaces COMMAND given_tangent_spaces)
set_tests_properties(example_given_tangent_spaces PROPERTIES LABELS fast
  PASS_REGULAR_EXPRESSION "^1800 points, 0 inconsistent triangles left, Z/2 Betti numbers 1 2 1\n$")
add_test(NAME example_sparsify_then_reconstruct COMMAND sparsify_then_reconstruct)
set_tests_properties(example_sparsify_then_reconstruct PROPERTIES LABELS fast
  PASS_REGULAR_EXPRESSION "^[0-9]+ of 20000 points kept; Z/2 Betti numbers 1 0 1; every input point within 0\\.0[01][0-9]* of the complex \\(radius 0\\.02[0-9]*\\); smallest thickness 0\\.[0-9]+\n$")
set_tests_properties(tangential_tool_klein_removal tangential_tool_sparsified_sphere tangential_tool_smoothed_sphere tangential_tool_sparsify_keeps_fewer_points
  PROPERTIES LABELS fast)
set_tests_properties(tangential_complex_of_a_torus tangential_tool_torus_report tangential_tool_output_reads_back
  tangential_tool_three_sphere_auto_dimension tangential_tool_summary PROPERTIES LABELS fast)
set_tests_properties(tangential_complex_of_a_torus PROPERTIES
  PASS_REGULAR_EXPRESSION "1600 points in R\\^64, inconsistent simplices: 0\nBetti numbers: 1 2 1\nmanifold: yes")

# The same input gives byte-identical output with 1 and 2 threads.
add_test(NAME tangential_tool_one_thread
  COMMAND reconstruct_with_tangential_complex --input ${PROJECT_SOURCE_DIR}/data/gudhi/SO3_10000.off -k 3 --quiet
          --threads 1 --max-rounds 6 --time-limit 0 --output ${tc_out}/so3_1.txt)
add_test(NAME tangential_tool_two_threads
  COMMAND reconstruct_with_tangential_complex --input ${PROJECT_SOURCE_DIR}/data/gudhi/SO3_10000.off -k 3 --quiet
          --threads 2 --max-rounds 6 --time-limit 0 --output ${tc_out}/so3_2.txt)
add_test(NAME tangential_tool_four_threads  # more threads than this machine's cores
  COMMAND reconstruct_with_tangential_complex --input ${PROJECT_SOURCE_DIR}/data/gudhi/SO3_10000.off -k 3 --quiet
          --threads 4 --max-rounds 6 --time-limit 0 --output ${tc_out}/so3_4.txt)
add_test(NAME tangential_tool_threads_give_identical_files
  COMMAND ${CMAKE_COMMAND} -E compare_files ${tc_out}/so3_1.txt ${tc_out}/so3_2.txt)
add_test(NAME tangential_tool_four_threads_give_identical_files
  COMMAND ${CMAKE_COMMAND} -E compare_files ${tc_out}/so3_1.txt ${tc_out}/so3_4.txt)
set_tests_properties(tangential_tool_threads_give_identical_files PROPERTIES
  DEPENDS "tangential_tool_one_thread;tangential_tool_two_threads")
set_tests_properties(tangential_tool_four_threads_give_identical_files PROPERTIES
  DEPENDS "tangential_tool_one_thread;tangential_tool_four_threads")
set_tests_properties(tangential_tool_two_threads PROPERTIES LABELS fast)
# The runs on 1 and 4 threads and the comparisons check determinism, not
# memory: the sanitizer run (scripts/run_sanitizer_tests.sh) leaves them out
# (label thread_count; 140 s under ASan) and keeps the 2-thread run.
set_tests_properties(tangential_tool_one_thread tangential_tool_four_threads
  tangential_tool_threads_give_identical_files tangential_tool_four_threads_give_identical_files PROPERTIES LABELS "fast;thread_count")

# Ctrl-C stops a run cleanly and writes nothing (the run takes several seconds).
add_test(NAME tangential_tool_interrupted
  COMMAND ${PROJECT_SOURCE_DIR}/cmake/check_interrupted_run.sh 1 "${tc_out}/so3_interrupted.txt;${tc_out}/so3_interrupted.json"
          ${tc_tool} --input ${PROJECT_SOURCE_DIR}/data/gudhi/SO3_10000.off -k 3 --quiet --threads 1 --time-limit 0
          --output ${tc_out}/so3_interrupted.txt --report ${tc_out}/so3_interrupted.json)
# A band 0.02 wide with k left to the estimate: k = 1, the estimate at 20
# neighbors, and the warning that 10 neighbors see a surface.
tc_tool_report(thin_band_dimension_warning
  "--input;${CMAKE_CURRENT_SOURCE_DIR}/data/thin_annulus_2000.txt"
  "intrinsic_dimension/value=1;intrinsic_dimension/source=estimated;intrinsic_dimension/by_neighbors/10=2;intrinsic_dimension/by_neighbors/40=1;warnings/0=theestimateddimensiondiffersbetweenscales:2with10neighbors,1with20,1with40(k=1,theestimateat20neighbors,isused)"
  "")
set_tests_properties(tangential_tool_thin_band_dimension_warning PROPERTIES LABELS fast)
