# The demo project is compiled in from examples/sun_valley.toml, so `forcegrid demo` and the example
# cannot drift apart.
set(DEMO_PROJECT_FILE ${PROJECT_SOURCE_DIR}/examples/sun_valley.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${DEMO_PROJECT_FILE})
file(READ ${DEMO_PROJECT_FILE} DEMO_PROJECT_TEXT)
configure_file(demo_project.h.in ${CMAKE_CURRENT_BINARY_DIR}/demo_project.h @ONLY)

add_executable(forcegrid main.cpp command_surfaces.cpp command_export_surface.cpp command_mesh.cpp
               command_quality.cpp command_demo.cpp command_analyze.cpp command_trace.cpp command_grid.cpp
               command_frame.cpp command_quadgrid.cpp summaries.cpp)
target_include_directories(forcegrid PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(forcegrid PRIVATE forcegrid::pipeline)
forcegrid_warnings(forcegrid)
