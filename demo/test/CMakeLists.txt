# The demo's tests: Qt Test cases of the dialogs, items and file loading,
# and scripted runs of both plugins (under Xvfb, by cmake/run_under_xvfb.sh:
# the "offscreen" platform has no OpenGL) whose summaries and screenshots are
# checked; the runs under Xvfb take turns (lighter on 2 cores).
set(lab_test_environment "XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/runtime")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/runtime)
file(CHMOD ${CMAKE_CURRENT_BINARY_DIR}/runtime DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

add_executable(test_lab test_lab.cpp)
set_target_properties(test_lab PROPERTIES AUTOMOC ON)
target_link_libraries(test_lab PRIVATE lab_host lab_widgets Qt6::Test)
target_compile_definitions(test_lab PRIVATE MR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           LAB_PLUGIN_DIR="$<TARGET_FILE_DIR:tangential_complex_plugin>")
add_dependencies(test_lab point_file_io_plugin tangential_complex_plugin witness_complex_plugin)
add_test(NAME lab_qt_test COMMAND test_lab)
set_tests_properties(lab_qt_test PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;${lab_test_environment}" LABELS demo)

find_program(XVFB Xvfb)
if(NOT XVFB)
  message(STATUS "Xvfb not found (Debian: xvfb): the demo's scripted-run tests are not added")
  return()
endif()
add_executable(check_screenshot check_screenshot.cpp)
target_link_libraries(check_screenshot PRIVATE Qt6::Gui)

set(xvfb ${PROJECT_SOURCE_DIR}/cmake/run_under_xvfb.sh)
set(lab ${xvfb} $<TARGET_FILE:manifold_reconstruction_lab>)
set(data ${PROJECT_SOURCE_DIR}/data/gudhi)

# lab_run_test(NAME PLUGIN FILE REGEX): the scripted run of PLUGIN on FILE
# prints a summary matching REGEX and writes NAME.png, which must not be blank.
function(lab_run_test name plugin file regex)
  set(png ${CMAKE_CURRENT_BINARY_DIR}/${name}.png)
  add_test(NAME ${name} COMMAND ${lab} --run-plugin ${plugin} --screenshot ${png} ${file})
  set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}.*screenshot written to" FAIL_REGULAR_EXPRESSION "error:"
                       ENVIRONMENT "${lab_test_environment}" LABELS demo FIXTURES_SETUP ${name}_png RESOURCE_LOCK xvfb)
  add_test(NAME ${name}_screenshot COMMAND check_screenshot ${png} 40 0.1)
  set_tests_properties(${name}_screenshot PROPERTIES FIXTURES_REQUIRED ${name}_png LABELS demo)
endfunction()

lab_run_test(lab_tangential_torus tangential ${data}/tore3D_1307.off
  "tangential complex of tore3D_1307.off \\(k = 2\\): 1307 of 1307 points used, 0 inconsistent simplices \\([0-9]+ before removal, strategy automatic\\), f-vector 1307 3921 2614, Z/2 Betti numbers 1 2 1, manifold: yes")
lab_run_test(lab_tangential_klein_bottle_R5 tangential ${data}/Kl.off
  "tangential complex of Kl.off \\(k = 2\\): [0-9]+ of [0-9]+ points used, 0 inconsistent simplices .* Z/2 Betti numbers 1 2 1, manifold: yes")
# Noise by default: the plugin smooths a noisy sphere (sigma 0.01) by one pass, as the tool does.
lab_run_test(lab_tangential_noisy_sphere tangential ${PROJECT_SOURCE_DIR}/test/Tangential_complex_reconstruction/data/noisy_sphere_3000.txt
  "tangential complex of noisy_sphere_3000.txt \\(k = 2\\): 3000 of 3000 points used, 0 inconsistent simplices .* Z/2 Betti numbers 1 0 1, manifold: yes, boundary: none, [0-9.]+ s, smoothing passes: 1")
# A file with normals: the plugin keeps them with the points and, as the
# tool, takes them as tangent spaces when their stars disagree less than PCA's.
lab_run_test(lab_tangential_normals tangential ${PROJECT_SOURCE_DIR}/test/Tangential_complex_reconstruction/data/torus_normals_700.xyz
  "torus_normals_700.xyz: 700 points in R\\^3 with their normals.*tangential complex of torus_normals_700.xyz \\(k = 2\\): 700 of 700 points used, 0 inconsistent simplices .* Z/2 Betti numbers 1 2 1, manifold: yes.*tangent spaces: the file's normals \\(the file's normals were compared with local PCA, and their stars disagree less")
# What reaches the screen: the marked (inconsistent) simplices red and the
# boundary facets blue over the surface, counted in the framebuffer's pixels.
# lab_pixel_test(NAME FILE REGEX CHECKS [LAB_ARGS...]): the tangential plugin's
# scripted run on FILE (with LAB_ARGS) prints REGEX, and its screenshot has
# the red and blue that CHECKS (of check_screenshot) ask for.
function(lab_pixel_test name file regex checks)
  set(png ${CMAKE_CURRENT_BINARY_DIR}/${name}.png)
  add_test(NAME ${name} COMMAND ${lab} --run-plugin tangential ${ARGN} --screenshot ${png} ${file})
  set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}.*screenshot written to" FAIL_REGULAR_EXPRESSION "error:"
                       ENVIRONMENT "${lab_test_environment}" LABELS demo FIXTURES_SETUP ${name}_png RESOURCE_LOCK xvfb)
  add_test(NAME ${name}_pixels COMMAND check_screenshot ${png} 10 0.02 ${checks})
  set_tests_properties(${name}_pixels PROPERTIES FIXTURES_REQUIRED ${name}_png LABELS demo)
endfunction()
set(tc_data ${PROJECT_SOURCE_DIR}/test/Tangential_complex_reconstruction/data)
lab_pixel_test(lab_pixels_closed_torus ${data}/tore3D_1307.off "0 inconsistent simplices .*boundary: none" "no-red;no-blue")
lab_pixel_test(lab_pixels_disk ${tc_data}/hemisphere_2000.txt "0 inconsistent simplices .*boundary: [0-9]+ facets" "no-red;blue")
# A torus with a hole 13 spacings across: inconsistencies are left on its rim.
lab_pixel_test(lab_pixels_punctured_torus ${tc_data}/punctured_torus_3000.txt
  "[1-9][0-9]* inconsistent simplices .*boundary: [0-9]+ facets.*1 region where the stars disagree \\(simplices each: [0-9]+\\), the largest around" "red;blue")
# The punctured torus keeps inconsistent simplices on its hole's rim, a few
# pixels in the whole view: framed, they fill the picture. Shown alone over
# the faded rest, they are seen through the surface.
lab_pixel_test(lab_pixels_problems_framed ${tc_data}/punctured_torus_3000.txt "[1-9][0-9]* inconsistent simplices" "red;problems"
  --frame-problems)
lab_pixel_test(lab_pixels_only_problems ${tc_data}/punctured_torus_3000.txt "[1-9][0-9]* inconsistent simplices" "red;blue;problems"
  --only-problems)
# A mesh opens as its vertices, and is sampled by area on request.
add_test(NAME lab_sample_mesh_by_area
  COMMAND ${lab} --sample-by-area 3000 --run-plugin tangential ${CMAKE_CURRENT_SOURCE_DIR}/data/icosphere_320.off)
set_tests_properties(lab_sample_mesh_by_area PROPERTIES
  PASS_REGULAR_EXPRESSION "icosphere_320.off sampled by area \\(3000 points, seed 1\\): on the 320 faces of the mesh.*tangential complex of icosphere_320.off sampled by area \\(3000 points, seed 1\\) \\(k = 2\\): 3000 of 3000 points used, 0 inconsistent simplices .* Z/2 Betti numbers 1 0 1, manifold: yes"
  FAIL_REGULAR_EXPRESSION "error:" ENVIRONMENT "${lab_test_environment}" LABELS demo RESOURCE_LOCK xvfb)

# For k = 2 the surface at the plateau's landmarks is shown, as the tool writes it.
lab_run_test(lab_witness_sphere witness ${data}/sphere3D_2646.off
  "witness complex of sphere3D_2646.off: weak, k = 2, 200 landmarks, [0-9]+ scales recorded, plateau Z/2 Betti numbers 1 0 1 from.*surface of sphere3D_2646.off at the plateau's 200 landmarks: f-vector 200 594 396, Z/2 Betti numbers 1 0 1, a combinatorial 2-manifold, boundary: none")
# tore3D_1307 (tube radius 0.3, 1307 points): the longest run is the coarse
# 1 1 0 (the solid torus's), the finer torus 1 2 1 60% as long; the demo
# takes the finest long plateau, as the tool does, says so, and shows the
# torus's surface.
# A sphere without 12 small caps: the plateau is the closed sphere's, and the
# warning the tool gives says that the sample shows the rims of holes.
lab_run_test(lab_witness_closed_over_holes witness ${PROJECT_SOURCE_DIR}/test/Witness_complex/data/sphere_12_holes_3000.txt
  "plateau Z/2 Betti numbers 1 0 1 from .*warning: witness complex of sphere_12_holes_3000.txt: the reconstruction is closed \\(Betti numbers 1 0 1\\) but the sample shows the rims of holes \\(7 chains of boundary points")
lab_run_test(lab_witness_torus witness ${data}/tore3D_1307.off
  "witness complex of tore3D_1307.off: weak, k = 2, 200 landmarks, [0-9]+ scales recorded, plateau Z/2 Betti numbers 1 2 1 from [0-9]+ to [0-9]+ landmarks \\(length [0-9.]+ in log scale\\), runner-up 1 1 0 from .*warning: witness complex of tore3D_1307.off: two plateaus with different Betti numbers, the finer taken, 60% as long as the coarser: 1 2 1 \\(landmarks 93 to 200, length 0.40\\) and 1 1 0 \\(landmarks 10 to 55, length 0.67\\).*surface of tore3D_1307.off at the plateau's [0-9]+ landmarks: f-vector [0-9 ]+, Z/2 Betti numbers 1 2 1, a combinatorial 2-manifold, boundary: none")

# A band 0.02 wide: k = 1 is estimated and the dimension warning shown, as in
# the tools (no screenshot check: a curve's complex is not shaded).
add_test(NAME lab_witness_dimension_warning
  COMMAND ${lab} --run-plugin witness --screenshot ${CMAKE_CURRENT_BINARY_DIR}/lab_witness_dimension_warning.png
          ${PROJECT_SOURCE_DIR}/test/Tangential_complex_reconstruction/data/thin_annulus_2000.txt)
set_tests_properties(lab_witness_dimension_warning PROPERTIES
  PASS_REGULAR_EXPRESSION "witness complex of thin_annulus_2000.txt: weak, k = 1, .*warning: witness complex of thin_annulus_2000.txt: the estimated dimension differs between scales: 2 with 10 neighbors, 1 with 20, 1 with 40.*screenshot written to"
  FAIL_REGULAR_EXPRESSION "error:" ENVIRONMENT "${lab_test_environment}" LABELS demo RESOURCE_LOCK xvfb)

# Failures: exit code 1 and exactly one line on stderr.
function(lab_error_test name expected)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DCOMMAND=${xvfb} "-DARGS=$<TARGET_FILE:manifold_reconstruction_lab>;${ARGN}"
            -DEXPECTED_EXIT=1 "-DEXPECTED_STDERR=manifold_reconstruction_lab: error: ${expected}\n"
            -P ${PROJECT_SOURCE_DIR}/cmake/check_command_output.cmake)
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${lab_test_environment}" LABELS demo RESOURCE_LOCK xvfb)
endfunction()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/empty.off "")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/line.txt "0\n1\n2\n3\n4\n5\n")
lab_error_test(lab_error_empty_file "${CMAKE_CURRENT_BINARY_DIR}/empty.off: the file is empty or holds only comments"
               --run-plugin tangential ${CMAKE_CURRENT_BINARY_DIR}/empty.off)
lab_error_test(lab_error_unknown_plugin "no plugin 'mesh' (expected tangential or witness) in $<TARGET_FILE_DIR:manifold_reconstruction_lab>/lab_plugins"
               --run-plugin mesh ${data}/tore3D_1307.off)
lab_error_test(lab_error_k_not_below_d "tangential complex of line.txt: the intrinsic dimension k = 1 must be smaller than the ambient dimension D = 1"
               --run-plugin tangential ${CMAKE_CURRENT_BINARY_DIR}/line.txt)
lab_error_test(lab_error_no_file "--run-plugin needs a point file" --run-plugin witness)
lab_error_test(lab_error_sample_no_mesh "sample by area: select a point set read from a mesh (a file with faces)"
               --sample-by-area 100 ${data}/tore3D_1307.off)
lab_error_test(lab_error_sample_count "--sample-by-area needs a number of points, at least 1, got 'many'"
               --sample-by-area many ${data}/tore3D_1307.off)
