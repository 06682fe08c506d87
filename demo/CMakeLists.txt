# The Qt6 demo: a host with CGAL Lab's division of work (it links no
# algorithm package, reads and writes no file: plugins do), the file plugin,
# and the tangential and witness complex plugins. Built when Qt6 is found (Debian: qt6-base-dev,
# libqt6opengl6-dev).
find_package(Qt6 QUIET COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Test)
if(NOT Qt6_FOUND)
  message(STATUS "Qt6 not found: the demo (manifold_reconstruction_lab) is not built")
  return()
endif()
include(cmake/Lab_plugin.cmake)

# What the host and the plugins share: the interfaces and items (headers),
# the core package they are made of, Qt.
add_library(lab_interfaces INTERFACE)
target_include_directories(lab_interfaces INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/examples/common)
# No Qt keywords: TBB's headers use `emit` as a name.
target_compile_definitions(lab_interfaces INTERFACE QT_NO_KEYWORDS)
target_link_libraries(lab_interfaces INTERFACE CGAL::Simplicial_complex_d Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets)

# The host's code, in a library that the Qt tests link too.
add_library(lab_host STATIC host/Main_window.cpp host/Messages_panel.cpp host/Projection.cpp host/Scene.cpp host/Viewer.cpp)
set_target_properties(lab_host PROPERTIES AUTOMOC ON)
target_include_directories(lab_host PUBLIC host)
target_link_libraries(lab_host PUBLIC lab_interfaces)

# The plugins' dialogs (one per plugin) and widgets, Qt only, shared by the plugins and the tests.
add_library(lab_widgets STATIC plugins/Tangential_dialog.cpp plugins/Witness_dialog.cpp plugins/Betti_plot_widget.cpp)
set_target_properties(lab_widgets PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_include_directories(lab_widgets PUBLIC plugins)
target_link_libraries(lab_widgets PUBLIC Qt6::Widgets)
target_compile_definitions(lab_widgets PUBLIC QT_NO_KEYWORDS)

add_executable(manifold_reconstruction_lab host/main.cpp)
target_link_libraries(manifold_reconstruction_lab PRIVATE lab_host)

lab_add_plugin(point_file_io_plugin plugins/Point_file_io_plugin.cpp)
lab_add_plugin(tangential_complex_plugin plugins/Tangential_complex_plugin.cpp)
lab_add_plugin(witness_complex_plugin plugins/Witness_complex_plugin.cpp)
target_link_libraries(tangential_complex_plugin PRIVATE lab_widgets CGAL::Tangential_complex_reconstruction)
target_link_libraries(witness_complex_plugin PRIVATE lab_widgets CGAL::Witness_complex)

if(BUILD_TESTING)
  add_subdirectory(test)
endif()
