# lab_add_plugin(NAME source...): a plugin of manifold_reconstruction_lab, a
# MODULE library put in bin/lab_plugins, where the host looks at start-up.
function(lab_add_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE lab_interfaces)
  set_target_properties(${name} PROPERTIES AUTOMOC ON PREFIX ""
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/lab_plugins)
  add_dependencies(manifold_reconstruction_lab ${name})
endfunction()
