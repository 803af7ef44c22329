add_executable(forcegrid main.cpp command_surfaces.cpp command_export_surface.cpp command_mesh.cpp
               command_quality.cpp command_demo.cpp command_analyze.cpp command_trace.cpp)
target_link_libraries(forcegrid PRIVATE forcegrid::pipeline)
forcegrid_warnings(forcegrid)
