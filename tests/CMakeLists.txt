find_package(GTest REQUIRED)
include(GoogleTest)

# forcegrid_test(NAME SOURCES... LIBS ...): one test executable per module, each test case a CTest test.
function(forcegrid_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  forcegrid_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 300)
endfunction()

forcegrid_test(core_tests SOURCES core/grid_test.cpp core/progress_test.cpp core/block_assembly_test.cpp LIBS forcegrid::core)
forcegrid_test(geometry_tests SOURCES geometry/face_test.cpp LIBS forcegrid::geometry)
forcegrid_test(meshing_tests
  SOURCES meshing/quality_test.cpp meshing/boundary_division_test.cpp meshing/surface_mesher_test.cpp
          meshing/guided_mesher_test.cpp meshing/alignment_test.cpp meshing/coverage_test.cpp
          meshing/boundary_selection_test.cpp meshing/optimize_test.cpp meshing/advancing_front_test.cpp
          meshing/principal_net_test.cpp support/test_shapes.cpp
  LIBS forcegrid::meshing forcegrid::io ${FORCEGRID_OCCT_LIBS})
target_include_directories(meshing_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_compile_options(meshing_tests PRIVATE -Wno-array-bounds)
forcegrid_test(io_tests
  SOURCES io/cad_files_test.cpp io/grid_files_test.cpp io/output_dir_test.cpp io/project_file_test.cpp io/field_readers_test.cpp
          io/catalogue_file_test.cpp
  LIBS forcegrid::io forcegrid::meshing ${FORCEGRID_OCCT_LIBS})
target_include_directories(io_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_compile_options(io_tests PRIVATE -Wno-array-bounds)
target_compile_definitions(io_tests PRIVATE FORCEGRID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
forcegrid_test(cli_tests SOURCES cli/cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE FORCEGRID_BIN="$<TARGET_FILE:forcegrid>"
                                            FORCEGRID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_tests forcegrid)
# The regressions of inputs that once gave a wrong answer, hung or failed, on faces the tests make.
forcegrid_test(input_checks_tests SOURCES cli/input_checks_test.cpp support/test_shapes.cpp
  LIBS nlohmann_json::nlohmann_json forcegrid::geometry ${FORCEGRID_OCCT_LIBS})
target_include_directories(input_checks_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_compile_options(input_checks_tests PRIVATE -Wno-array-bounds)
target_compile_definitions(input_checks_tests PRIVATE FORCEGRID_BIN="$<TARGET_FILE:forcegrid>"
                                                    FORCEGRID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(input_checks_tests forcegrid)

# Property tests over generated faces (the generator builds faces with OpenCASCADE).
forcegrid_test(property_tests SOURCES meshing/random_faces_test.cpp support/random_faces.cpp
  LIBS forcegrid::meshing forcegrid::geometry ${FORCEGRID_OCCT_LIBS})
target_include_directories(property_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_compile_options(property_tests PRIVATE -Wno-array-bounds)
forcegrid_test(pipeline_property_tests SOURCES pipeline/random_pipeline_test.cpp support/random_faces.cpp
  LIBS forcegrid::pipeline forcegrid::geometry ${FORCEGRID_OCCT_LIBS})
target_include_directories(pipeline_property_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_compile_options(pipeline_property_tests PRIVATE -Wno-array-bounds)

forcegrid_test(fem_tests SOURCES fem/shell_element_test.cpp fem/benchmarks_test.cpp LIBS forcegrid::fem)
forcegrid_test(pipeline_tests SOURCES pipeline/analyze_test.cpp pipeline/calculix_test.cpp pipeline/calculix_export_test.cpp pipeline/exchange_export_test.cpp pipeline/trace_job_test.cpp pipeline/grid_job_test.cpp pipeline/frame_job_test.cpp pipeline/quadgrid_job_test.cpp
  pipeline/principal_grid_test.cpp
  LIBS forcegrid::pipeline)
target_compile_definitions(pipeline_tests PRIVATE FORCEGRID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
forcegrid_test(trajectories_tests SOURCES trajectories/trace_test.cpp LIBS forcegrid::trajectories forcegrid::fem forcegrid::geometry)
forcegrid_test(frame_tests SOURCES frame/frame_test.cpp frame/local_buckling_test.cpp frame/buckling_test.cpp frame/sizing_test.cpp frame/calculix_frame_test.cpp frame/nonlinear_test.cpp frame/corotational_element_test.cpp frame/stiffening_test.cpp frame/stability_design_test.cpp frame/load_cases_test.cpp frame/serviceability_test.cpp frame/calculix_buckling_test.cpp frame/calculix_snap_through_test.cpp
  LIBS forcegrid::frame)
forcegrid_test(report_tests SOURCES report/browser_test.cpp LIBS nlohmann_json::nlohmann_json PkgConfig::CAIRO)
target_compile_definitions(report_tests PRIVATE FORCEGRID_BIN="$<TARGET_FILE:forcegrid>"
                                               FORCEGRID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(report_tests forcegrid)
forcegrid_test(quadgrid_tests SOURCES quadgrid/quadgrid_test.cpp quadgrid/planarize_test.cpp support/test_shapes.cpp
  LIBS forcegrid::quadgrid forcegrid::io ${FORCEGRID_OCCT_LIBS})
target_include_directories(quadgrid_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(quadgrid_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_compile_options(quadgrid_tests PRIVATE -Wno-array-bounds)
forcegrid_test(quadgrid_property_tests SOURCES quadgrid/random_quadgrid_test.cpp support/random_faces.cpp
  LIBS forcegrid::quadgrid forcegrid::geometry ${FORCEGRID_OCCT_LIBS})
target_include_directories(quadgrid_property_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_compile_options(quadgrid_property_tests PRIVATE -Wno-array-bounds)

# The committed style (.clang-format): every C++ file of the project as clang-format leaves it.
find_program(CLANG_FORMAT clang-format REQUIRED)
file(GLOB_RECURSE FORMATTED_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/src/*.h ${PROJECT_SOURCE_DIR}/apps/*.cpp
  ${PROJECT_SOURCE_DIR}/apps/*.h ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.h
  ${PROJECT_SOURCE_DIR}/bench/*.cpp ${PROJECT_SOURCE_DIR}/fuzz/*.cpp)
add_test(NAME Style.ClangFormat COMMAND ${CLANG_FORMAT} --dry-run -Werror ${FORMATTED_SOURCES})

# The Python module (python/): its pytest suite against the CLI, and the example that sweeps sizes.
if(TARGET forcegrid_python)
  set(FORCEGRID_PYTHON_ENV "PYTHONPATH=${PROJECT_BINARY_DIR}/python;FORCEGRID_SOURCE_DIR=${PROJECT_SOURCE_DIR};FORCEGRID_BIN=$<TARGET_FILE:forcegrid>")
  # One ctest entry per file, so that they run beside the other tests.
  set(PYTEST ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider)
  add_test(NAME Python.Module COMMAND ${PYTEST} ${PROJECT_SOURCE_DIR}/tests/python/test_forcegrid.py)
  add_test(NAME Python.Stages COMMAND ${PYTEST} ${PROJECT_SOURCE_DIR}/tests/python/test_stages.py)
  add_test(NAME Python.Exchange COMMAND ${PYTEST} ${PROJECT_SOURCE_DIR}/tests/python/test_exchange.py)
  add_test(NAME Python.SizeSweepExample
           COMMAND ${PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/size_sweep.py ${PROJECT_SOURCE_DIR}/examples/dome.toml 3.0 2.5)
  set_tests_properties(Python.Module Python.Stages Python.Exchange Python.SizeSweepExample PROPERTIES ENVIRONMENT "${FORCEGRID_PYTHON_ENV}" TIMEOUT 600)
endif()
