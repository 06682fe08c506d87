mr_add_gtest(test_witness_complex Witness_complex test_landmarks.cpp test_weak_witness_complex.cpp test_multiscale.cpp test_plateau.cpp
             test_witness_filtration.cpp
             test_weighted_witness_complex.cpp test_witness_surface.cpp test_tangent_plane_witnesses.cpp)

# The command-line tool: its JSON report, diagram files and errors.
set(wc_tool $<TARGET_FILE:reconstruct_with_witness_complex>)
set(wc_out ${CMAKE_CURRENT_BINARY_DIR})
# wc_tool_report(NAME [FAST] INPUT FILE [ARGS ...] CHECKS ... [LESS ...] [FILES ...]):
# the tool on FILE with ARGS, --quiet and --report NAME.json; the report must
# hold each "path=value" of CHECKS and "path<path" of LESS, and each file of
# FILES must exist (cmake/check_json_report.cmake). FAST: labelled fast.
function(wc_tool_report name)
  cmake_parse_arguments(PARSE_ARGV 1 T "FAST" "INPUT" "ARGS;CHECKS;LESS;FILES")
  set(json ${wc_out}/${name}.json)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DCOMMAND=${wc_tool} "-DARGS=--input;${T_INPUT};${T_ARGS};--quiet;--report;${json}"
            -DREPORT=${json} "-DCHECKS=${T_CHECKS}" "-DLESS=${T_LESS}" "-DFILES=${T_FILES}"
            -P ${PROJECT_SOURCE_DIR}/cmake/check_json_report.cmake)
  if(T_FAST)
    set_tests_properties(${name} PROPERTIES LABELS fast)
  endif()
endfunction()
# The sphere: the complex written is the surface extracted from the witness
# filtration at the plateau's 200 landmarks, a closed 2-manifold (V - E + F = 2).
# (With the sample alone as witnesses the plateau ended at 119 landmarks: the
# witnesses added on the tangent planes keep finer landmarks a sphere.)
wc_tool_report(witness_tool_sphere_report
  INPUT ${PROJECT_SOURCE_DIR}/data/gudhi/sphere3D_2646.off
  ARGS -k 2 --max-landmarks 200 --growth 0.02 --betti-csv ${wc_out}/sphere.csv --betti-plot ${wc_out}/sphere.svg --output ${wc_out}/sphere.txt
  CHECKS "plateau/betti_numbers_z2=[1,0,1]" "landmarks=200" "input/points=2646" "input/ambient_dimension=3" "intrinsic_dimension/source=given" "complex/kind=weak" "complex/relaxed=ON" "reconstruction/betti_numbers_z2=[1,0,1]" "reconstruction/is_manifold=ON" "reconstruction/f_vector=[200,594,396]" "surface/is_the_output=ON" "surface/unused_landmarks=0" "surface/has_boundary=OFF" "witnesses/sample=2646" "witnesses/added_per_point=7" "witnesses/total=21168"
  FILES "${wc_out}/sphere.csv" "${wc_out}/sphere.svg" "${wc_out}/sphere.txt")
# CGAL's .xyz with normals: points of R^3 (not R^6), the normals reported.
wc_tool_report(witness_tool_xyz_with_normals FAST
  INPUT ${PROJECT_SOURCE_DIR}/test/Tangential_complex_reconstruction/data/torus_normals_700.xyz
  ARGS --max-landmarks 100
  CHECKS "input/format=XYZ" "input/normals=ON" "input/ambient_dimension=3" "intrinsic_dimension/value=2")
# A slab whose thickness the sample resolves looks 3-dimensional in R^3: the
# estimate is capped at D - 1 = 2 with a warning, as in the tangential tool
# (CGAL's cheese.off was refused with "k = 3 must be smaller than D = 3").
# The slab was made by: numpy's default_rng(11), 1500 points uniform in [0,1]^2 x [0,0.4].
wc_tool_report(witness_tool_dimension_capped FAST
  INPUT ${CMAKE_CURRENT_SOURCE_DIR}/data/slab_1500.txt
  ARGS --max-landmarks 100
  CHECKS "intrinsic_dimension/value=2" "intrinsic_dimension/uncapped_value=3" "warnings/0=theestimateddimensionis3,atmost2ispossiblehere:k=2isused(apartwhosethicknessthesampleresolveslooksfull-dimensional)")
# A sphere without 12 caps of 2.8 spacings in radius (made by
# data/make_sphere_with_holes.py): the plateau is the closed sphere's 1 0 1,
# but the rims of the holes are chains of boundary points, and a warning says so.
wc_tool_report(witness_tool_closed_over_holes FAST
  INPUT ${CMAKE_CURRENT_SOURCE_DIR}/data/sphere_12_holes_3000.txt
  CHECKS "reconstruction/betti_numbers_z2=[1,0,1]" "sample_boundary/chains=7" "sample_boundary/chain_sizes/0=22" "warnings/0=thereconstructionisclosed(Bettinumbers101)butthesampleshowstherimsofholes(7chainsofboundarypoints,thelargestof22,18,17points,whosenearestneighborsleaveanangulargapononeside):holesnarrowerthanthelandmarks'spacingmayhavebeenclosed(adensersamplemayresolvethem)")
# A closed torus: its sample shows no rim, no such warning (sample_boundary/chains 0).
wc_tool_report(witness_tool_closed_without_rims FAST
  INPUT ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off
  CHECKS "reconstruction/betti_numbers_z2=[1,2,1]" "sample_boundary/chains=0")
# The intrinsic dimension is estimated when it is not given.
wc_tool_report(witness_tool_dimension_by_default FAST
  INPUT ${PROJECT_SOURCE_DIR}/data/gudhi/sphere3D_2646.off
  ARGS --max-landmarks 200 --growth 0.02
  CHECKS "intrinsic_dimension/source=estimated" "intrinsic_dimension/value=2" "plateau/betti_numbers_z2=[1,0,1]")
# A band 0.02 wide: the estimate at 20 neighbors (a curve) is used, and the
# first warning says that 10 neighbors see a surface.
wc_tool_report(witness_tool_dimension_warning FAST
  INPUT ${PROJECT_SOURCE_DIR}/test/Tangential_complex_reconstruction/data/thin_annulus_2000.txt
  ARGS --max-landmarks 200
  CHECKS "intrinsic_dimension/value=1" "intrinsic_dimension/by_neighbors/20=1" "warnings/0=theestimateddimensiondiffersbetweenscales:2with10neighbors,1with20,1with40(k=1,theestimateat20neighbors,isused)")
# --weighted at the sphere's plateau: the weights remove slivers from the
# weighted witness complex, and the file written is the surface from the
# weighted witness filtration, a closed 2-manifold on the 200 landmarks.
wc_tool_report(witness_tool_sphere_weighted
  INPUT ${PROJECT_SOURCE_DIR}/data/gudhi/sphere3D_2646.off
  ARGS -k 2 --max-landmarks 200 --growth 0.02 --weighted --output ${wc_out}/sphere_weighted.txt
  CHECKS "plateau/betti_numbers_z2=[1,0,1]" "complex/weighted=ON" "weighted/passes=3" "plateau/landmarks_to=200" "weighted/landmarks=200" "reconstruction/f_vector/0=200" "reconstruction/betti_numbers_z2=[1,0,1]" "reconstruction/is_manifold=ON" "reconstruction/complex=surfacefromtheweightedwitnessfiltrationattheplateau'slandmarks" "surface/weighted=ON" "surface/is_the_output=ON" "surface/tried/0/weighted=ON"
  LESS "weighted/slivers<weighted/slivers_without_weights"
  FILES "${wc_out}/sphere_weighted.txt")
# The planar grid's 12 landmarks give a closed pillow (1 0 1) for a disk:
# the weighted surface disagrees with the plateau's 1 0 0, the tool warns
# and hands out the plateau's complex (the sample alone witnessing: with the
# added witnesses the grid has a fine plateau, witness_tool_planar_grid_disk).
add_test(NAME witness_tool_weighted_warns
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=${wc_tool}
          "-DARGS=--input;${PROJECT_SOURCE_DIR}/test/degenerate_input/planar_grid.off;-k;2;--quiet;--weighted;--added-witnesses;0" -DEXPECTED_EXIT=0
          "-DEXPECTED_STDERR=reconstruct_with_witness_complex: warning: the plateau's complexes are nearly cones over one landmark (cone fraction at least 0.50), and the finer steps hold no plateau: the landmarks are too few to sample the manifold (allow more, or give a denser sample)\nreconstruct_with_witness_complex: warning: the plateau holds 12 landmarks only\nreconstruct_with_witness_complex: warning: the surface extracted from the weighted witness filtration at the plateau's landmarks has the Betti numbers 1 0 1 (a manifold), not the plateau's 1 0 0: the complex handed out is the plateau's\n"
          -P ${PROJECT_SOURCE_DIR}/cmake/check_command_output.cmake)
# GUDHI's tore3D_1307.off: the longest run is the solid torus's (1 1 0,
# landmarks 10 to 55), the finer torus 1 2 1 (92 to 278) 83% as long: the
# finest plateau is the torus, its surface handed out (a closed 2-manifold,
# V - E + F = 0), the solid torus the runner-up, and a warning says so.
wc_tool_report(witness_tool_torus_finest_plateau FAST
  INPUT ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off
  ARGS -k 2
  CHECKS "plateau/betti_numbers_z2=[1,2,1]" "plateau/rule=finest" "plateau/taken_by_surfaces=OFF" "plateau/landmarks_from=92" "plateau/landmarks_to=278" "runner_up/betti_numbers_z2=[1,1,0]" "runner_up/landmarks_to=55" "reconstruction/f_vector=[278,834,556]" "reconstruction/is_manifold=ON" "surface/is_the_output=ON" "warnings/0=twoplateauswithdifferentBettinumbers,thefinertaken,83%aslongasthecoarser:121(landmarks92to278,length0.56)and110(landmarks10to55,length0.67)")
# With --plateau longest the plateau is the solid torus's 1 1 0; the surfaces
# at its landmarks and at the runner-up's are tori, so the runner-up 1 2 1 is
# taken and its surface handed out; the report and a warning say so.
wc_tool_report(witness_tool_torus_runner_up_taken FAST
  INPUT ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off
  ARGS -k 2 --plateau longest
  CHECKS "plateau/betti_numbers_z2=[1,2,1]" "plateau/taken_by_surfaces=ON" "plateau/landmarks_to=278" "runner_up/betti_numbers_z2=[1,1,0]" "runner_up/landmarks_to=55" "reconstruction/f_vector=[278,834,556]" "reconstruction/is_manifold=ON" "surface/is_the_output=ON" "warnings/1=thelongestplateau,110(landmarks10to55),isnoclosedsurface'sandhasnosurfacewithitsBettinumbers:thesurfaceatitslandmarksisaclosed2-manifoldwiththerunner-up's121,andsoistheoneattherunner-up'slandmarks(92to278),takenastheplateau")
set_tests_properties(witness_tool_weighted_warns PROPERTIES LABELS fast)
# For k = 3 --weighted hands out the weighted witness complex: on the
# 3-sphere at the plateau's 26 landmarks it has the Betti numbers 1 0 0 1,
# with fewer slivers than without weights but some left, and the warning
# says that the witnesses are too few for the theory's guarantee (the sample
# alone witnessing: with the added witnesses the plateau runs to 93
# landmarks, where the weighted complex, witnessed by the sample, fails and
# a warning says so).
wc_tool_report(witness_tool_three_sphere_weighted
  INPUT ${PROJECT_SOURCE_DIR}/data/gudhi/S3_in_R4_2k_uniform.off
  ARGS -k 3 --max-landmarks 100 --weighted --added-witnesses 0
  CHECKS "plateau/betti_numbers_z2=[1,0,0,1]" "reconstruction/complex=weightedwitnesscomplexattheplateau'slandmarks" "reconstruction/betti_numbers_z2=[1,0,0,1]" "weighted/landmarks=26" "warnings/1=theweightedwitnesscomplexkeeps187ofthe292sliverstherearewithoutweights:theguaranteeofBoissonnat,GuibasandOudotneedswitnessesmuchdenserthanthe76perlandmarkhere"
  LESS "weighted/slivers<weighted/slivers_without_weights")
# The strong and lazy complexes on the same sphere: the same plateau.
foreach(kind strong lazy)
  wc_tool_report(witness_tool_sphere_${kind} FAST
    INPUT ${PROJECT_SOURCE_DIR}/data/gudhi/sphere3D_2646.off
    ARGS -k 2 --max-landmarks 200 --growth 0.02 --complex ${kind} --relaxation 0.1
    CHECKS "plateau/betti_numbers_z2=[1,0,1]" "complex/kind=${kind}" "reconstruction/betti_numbers_z2/2=1")
endforeach()
# The 3-sphere (2000 points in R^4): the strong complex relaxed by 0.6 of the scale.
wc_tool_report(witness_tool_three_sphere_strong FAST
  INPUT ${PROJECT_SOURCE_DIR}/data/gudhi/S3_in_R4_2k_uniform.off
  ARGS -k 3 --max-landmarks 300 --growth 0.02 --complex strong --relaxation 0.6
  CHECKS "plateau/betti_numbers_z2=[1,0,0,1]" "complex/kind=strong")
# SO(3) = RP^3 in R^9: the relaxed weak complex (the default) finds Betti numbers 1 1 1 1.
# SO(3) in R^9 and the 3-sphere in R^4 with the file alone: the dimension
# estimated, the defaults' plateau (the coarse steps, nearly cones, left out).
wc_tool_report(witness_tool_so3
  INPUT ${PROJECT_SOURCE_DIR}/data/gudhi/SO3_10000.off
  CHECKS "plateau/betti_numbers_z2=[1,1,1,1]" "intrinsic_dimension/value=3" "input/ambient_dimension=9" "reconstruction/betti_numbers_z2=[1,1,1,1]" "complex/relaxed=ON" "landmarks=1000" "warnings=[]"
  LESS "runner_up/length_log_scale<plateau/length_log_scale")
wc_tool_report(witness_tool_three_sphere FAST
  INPUT ${PROJECT_SOURCE_DIR}/data/gudhi/S3_in_R4_2k_uniform.off
  CHECKS "plateau/betti_numbers_z2=[1,0,0,1]" "intrinsic_dimension/value=3" "scales/1/coarse=ON" "scales/30/coarse=OFF")
# The Klein bottle in R^5 (Kl.off, 10^4 points of a 100 x 100 grid): relaxed by
# a whole scale, 1 2 1 from about 1450 landmarks on, without --closed (the
# contractible start, 2 to 20 landmarks, is made of coarse steps). With the
# defaults (relaxation 0.1, 1000 landmarks) this grid gives 1 0 1: the manual
# says so.
wc_tool_report(witness_tool_klein_bottle
  INPUT ${PROJECT_SOURCE_DIR}/data/gudhi/Kl.off
  ARGS -k 2 --max-landmarks 6000 --growth 0.02 --relaxation 1
  CHECKS "plateau/betti_numbers_z2=[1,2,1]" "plateau/closed_manifold_betti=ON" "complex/closed=OFF" "input/ambient_dimension=5" "reconstruction/betti_numbers_z2=[1,2,1]"
  LESS "plateau/landmarks_from<plateau/landmarks_to")
# The planar grid (64 points), witnessed by its points alone, has no fine
# plateau: the coarse start is the plateau, and the warnings say so.
add_test(NAME witness_tool_warnings
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=${wc_tool}
          "-DARGS=--input;${PROJECT_SOURCE_DIR}/test/degenerate_input/planar_grid.off;-k;2;--quiet;--added-witnesses;0" -DEXPECTED_EXIT=0
          "-DEXPECTED_STDERR=reconstruct_with_witness_complex: warning: the plateau's complexes are nearly cones over one landmark (cone fraction at least 0.50), and the finer steps hold no plateau: the landmarks are too few to sample the manifold (allow more, or give a denser sample)\nreconstruct_with_witness_complex: warning: the plateau holds 12 landmarks only\nreconstruct_with_witness_complex: warning: the surfaces extracted from the witness filtration at the plateau's steps (and with sliver-removing weights) have the Betti numbers 1 0 1 (a manifold) at 12 landmarks, 1 0 1 (a manifold) at 7 landmarks, 1 0 1 (a manifold) at 12 landmarks with weights, not the plateau's 1 0 0: the complex handed out is the plateau's\n"
          -P ${PROJECT_SOURCE_DIR}/cmake/check_command_output.cmake)
set_tests_properties(witness_tool_warnings PROPERTIES LABELS fast)
# With the default witnesses added on the tangent planes (9 a point) the
# same grid has a fine plateau, a disk: the surface at its last step (40
# landmarks) is no manifold, the one at its first (24) is the disk, handed out.
wc_tool_report(witness_tool_planar_grid_disk FAST
  INPUT ${PROJECT_SOURCE_DIR}/test/degenerate_input/planar_grid.off
  ARGS -k 2
  CHECKS "witnesses/added_per_point=9" "witnesses/total=640" "plateau/betti_numbers_z2=[1,0,0]" "plateau/landmarks_from=24" "plateau/landmarks_to=40" "reconstruction/betti_numbers_z2=[1,0,0]" "reconstruction/is_manifold=ON" "surface/is_the_output=ON" "surface/tried/0/landmarks=40" "surface/tried/0/is_manifold=OFF" "surface/tried/1/landmarks=24" "surface/has_boundary=ON")
# Collinear points have no step with duality in dimension 2: a warning, and the longest run.
add_test(NAME witness_tool_closed_without_dual_step
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=${wc_tool}
          "-DARGS=--input;${PROJECT_SOURCE_DIR}/test/degenerate_input/collinear.off;-k;2;--closed;--quiet" -DEXPECTED_EXIT=0
          "-DEXPECTED_STDERR=reconstruct_with_witness_complex: warning: --closed: no step has Betti numbers satisfying Z/2 Poincare duality; the plateau is chosen among the runs of any Betti numbers\n"
          -P ${PROJECT_SOURCE_DIR}/cmake/check_command_output.cmake)
set_tests_properties(witness_tool_closed_without_dual_step PROPERTIES LABELS fast)
# The same input gives byte-identical files with 1 and 2 threads.
foreach(t 1 2)
  add_test(NAME witness_tool_threads_${t}
    COMMAND reconstruct_with_witness_complex --input ${PROJECT_SOURCE_DIR}/data/gudhi/SO3_10000.off -k 3 --quiet
            --max-landmarks 300 --growth 0.02 --threads ${t} --output ${wc_out}/so3_threads_${t}.txt
            --betti-csv ${wc_out}/so3_threads_${t}.csv)
endforeach()
foreach(file txt csv)
  add_test(NAME witness_tool_threads_give_identical_${file}
    COMMAND ${CMAKE_COMMAND} -E compare_files ${wc_out}/so3_threads_1.${file} ${wc_out}/so3_threads_2.${file})
  set_tests_properties(witness_tool_threads_give_identical_${file} PROPERTIES
    DEPENDS "witness_tool_threads_1;witness_tool_threads_2")
endforeach()
add_test(NAME witness_tool_output_reads_back COMMAND analyze_complex --input ${wc_out}/sphere.txt)
set_tests_properties(witness_tool_output_reads_back PROPERTIES DEPENDS witness_tool_sphere_report
  PASS_REGULAR_EXPRESSION "Betti numbers \\(Z/2\\): 1 0 1")
set_tests_properties(witness_tool_sphere_report witness_tool_output_reads_back PROPERTIES LABELS fast)

function(wc_tool_error name expected)
  mr_add_tool_error_test(reconstruct_with_witness_complex witness_tool_error_${name} "${expected}" ${ARGN})
endfunction()
wc_tool_error(unknown_complex "unknown --complex 'alpha' (expected weak, strong or lazy) (see --help)"
              --input ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off -k 2 --complex alpha)
wc_tool_error(unknown_plateau "unknown --plateau 'middle' (expected finest or longest) (see --help)"
              --input ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off -k 2 --plateau middle)
wc_tool_error(strong_unrelaxed "--complex strong needs --relaxation above 0 (without one it has only vertices) (see --help)"
              --input ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off -k 2 --complex strong --relaxation 0)
wc_tool_error(weighted_strong "--weighted goes with --complex weak (the weighted witness complex is a relaxed weak one) (see --help)"
              --input ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off -k 2 --weighted --complex strong --relaxation 0.1)
# Degenerate input: a specific error each, never an empty result.
set(wc_bad ${PROJECT_SOURCE_DIR}/test/degenerate_input)
wc_tool_error(all_identical "all 5 points are at distance 0 from each other (identical, or too close for squared distances in double precision): nothing to reconstruct"
              --input ${wc_bad}/all_identical.off -k 1)
wc_tool_error(tiny_coordinates "all 4 points are at distance 0 from each other (identical, or too close for squared distances in double precision): nothing to reconstruct"
              --input ${wc_bad}/tiny_coordinates.off -k 2)
wc_tool_error(huge_coordinates "point 0 has the coordinate 1e+300: squared distances overflow beyond 5.7735e+149; rescale the points"
              --input ${wc_bad}/huge_coordinates.off -k 2)
wc_tool_error(empty_file "${PROJECT_SOURCE_DIR}/test/Simplicial_complex_d/bad_input/off_empty.off: the file is empty or holds only comments"
              --input ${PROJECT_SOURCE_DIR}/test/Simplicial_complex_d/bad_input/off_empty.off -k 2)
wc_tool_error(k_zero "--intrinsic-dimension must be a whole number of at least 1, or 'auto', got '0' (see --help)"
              --input ${wc_bad}/duplicates.off -k 0)
# Only distances matter: collinear points and a planar grid (every square
# cocircular) give contractible plateaus, a duplicate is never a second
# landmark.
function(wc_tool_degenerate name file checks)
  add_test(NAME witness_tool_degenerate_${name}
    COMMAND ${CMAKE_COMMAND} -DCOMMAND=${wc_tool} "-DARGS=--input;${wc_bad}/${file};-k;2;--quiet;--report;${wc_out}/degenerate_${name}.json"
            -DREPORT=${wc_out}/degenerate_${name}.json "-DCHECKS=${checks}" -P ${PROJECT_SOURCE_DIR}/cmake/check_json_report.cmake)
  set_tests_properties(witness_tool_degenerate_${name} PROPERTIES LABELS fast)
endfunction()
wc_tool_degenerate(collinear collinear.off "plateau/betti_numbers_z2=[1,0,0];landmarks=30")
wc_tool_degenerate(planar_grid planar_grid.off "plateau/betti_numbers_z2=[1,0,0];landmarks=64")
# The duplicates' 12 distinct points zigzag around a circle: its loop.
wc_tool_degenerate(duplicates duplicates.off "plateau/betti_numbers_z2=[1,1,0];landmarks=12;input/points=13")
wc_tool_error(dimension_not_below_ambient "the intrinsic dimension k = 3 must be smaller than the ambient dimension D = 3"
              --input ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off -k 3)
add_test(NAME witness_tool_more_landmarks_than_points
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=${wc_tool}
          "-DARGS=--input;${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off;-k;2;-m;5000;--growth;0.05;--quiet" -DEXPECTED_EXIT=0
          "-DEXPECTED_STDERR=reconstruct_with_witness_complex: warning: --max-landmarks 5000 is more than the 1307 points: at most 1307 landmarks\nreconstruct_with_witness_complex: warning: two plateaus with different Betti numbers, the finer taken, 83% as long as the coarser: 1 2 1 (landmarks 92 to 273, length 0.55) and 1 1 0 (landmarks 10 to 53, length 0.66)\n"
          -P ${PROJECT_SOURCE_DIR}/cmake/check_command_output.cmake)
set_tests_properties(witness_tool_more_landmarks_than_points PROPERTIES LABELS fast)
wc_tool_error(bad_added_witnesses "--added-witnesses must be 'auto' or a whole number at least 0, got '-1' (see --help)"
              --input ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off -k 2 --added-witnesses -1)
wc_tool_error(bad_time_limit "--time-limit must be a number of seconds, at least 0 (see --help)"
              --input ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off -k 2 --time-limit -1)
# The time limit stops the insertions; the steps so far give the plateau and the files.
wc_tool_report(witness_tool_time_limit
  INPUT ${PROJECT_SOURCE_DIR}/data/gudhi/SO3_10000.off
  ARGS -k 3 --max-landmarks 10000 --time-limit 1 --output ${wc_out}/so3_limited.txt
  CHECKS "time_limit/reached=ON" "time_limit/seconds=1.0"
  LESS "landmarks<input/points"
  FILES "${wc_out}/so3_limited.txt")
# The same input gives byte-identical files, run to run.
foreach(run a b)
  add_test(NAME witness_tool_determinism_${run}
    COMMAND reconstruct_with_witness_complex --input ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off -k 2 -m 300
            --weighted --quiet --output ${wc_out}/torus_${run}.txt --betti-csv ${wc_out}/torus_${run}.csv)
endforeach()
add_test(NAME witness_tool_determinism_same_complex
  COMMAND ${CMAKE_COMMAND} -E compare_files ${wc_out}/torus_a.txt ${wc_out}/torus_b.txt)
add_test(NAME witness_tool_determinism_same_diagram
  COMMAND ${CMAKE_COMMAND} -E compare_files ${wc_out}/torus_a.csv ${wc_out}/torus_b.csv)
set_tests_properties(witness_tool_determinism_same_complex witness_tool_determinism_same_diagram PROPERTIES
  DEPENDS "witness_tool_determinism_a;witness_tool_determinism_b")
set_tests_properties(witness_tool_time_limit witness_tool_determinism_a witness_tool_determinism_b
  witness_tool_determinism_same_complex witness_tool_determinism_same_diagram PROPERTIES LABELS fast)
wc_tool_error(missing_input "the option '--input' is required (see --help)" -k 2)
wc_tool_error(bad_file "${PROJECT_SOURCE_DIR}/test/Simplicial_complex_d/bad_input/off_nan.off:4: coordinate 'nan' is not finite"
              --input ${PROJECT_SOURCE_DIR}/test/Simplicial_complex_d/bad_input/off_nan.off -k 2)
wc_tool_error(bad_relaxation "--relaxation must be at least 0 (see --help)"
              --input ${PROJECT_SOURCE_DIR}/data/gudhi/tore3D_1307.off -k 2 --relaxation -1)

# The reference examples print what the manual says they print.
add_test(NAME multiscale_reconstruction_of_a_torus COMMAND multiscale_reconstruction_of_a_torus)
set_tests_properties(multiscale_reconstruction_of_a_torus PROPERTIES LABELS fast
  PASS_REGULAR_EXPRESSION "steps up to 500 landmarks\nplateau: Betti numbers 1 2 1 from [0-9]+ to [0-9]+ landmarks\ncomplex: 1 2 1\n")
add_test(NAME example_multiscale_step_by_step COMMAND multiscale_step_by_step)
set_tests_properties(example_multiscale_step_by_step PROPERTIES LABELS fast
  PASS_REGULAR_EXPRESSION "^100 landmarks: plateau 1 0 1 from [0-9]+ to 100 landmarks\n200 landmarks: plateau 1 0 1 from [0-9]+ to [0-9]+ landmarks\n300 landmarks: plateau 1 0 1 from [0-9]+ to [0-9]+ landmarks\nthe plateau's first step: [0-9]+ landmarks, Betti numbers 1 0 1\n$")
add_test(NAME witness_complex_of_a_distance_matrix COMMAND witness_complex_of_a_distance_matrix)
set_tests_properties(witness_complex_of_a_distance_matrix PROPERTIES LABELS fast
  PASS_REGULAR_EXPRESSION "40 landmarks.*\nweak witness complex: 40 edges, Betti numbers 1 1\nweighted witness complex: slivers 28 without weights, 3 with; Betti numbers 1 1 0\n")

# Ctrl-C stops a run cleanly and writes nothing (the run takes several seconds).
add_test(NAME witness_tool_interrupted
  COMMAND ${PROJECT_SOURCE_DIR}/cmake/check_interrupted_run.sh 1
          "${wc_out}/so3_interrupted.txt;${wc_out}/so3_interrupted.json;${wc_out}/so3_interrupted.csv;${wc_out}/so3_interrupted.svg"
          ${wc_tool} --input ${PROJECT_SOURCE_DIR}/data/gudhi/SO3_10000.off -k 3 --max-landmarks 1000 --quiet
          --output ${wc_out}/so3_interrupted.txt --report ${wc_out}/so3_interrupted.json
          --betti-csv ${wc_out}/so3_interrupted.csv --betti-plot ${wc_out}/so3_interrupted.svg)
