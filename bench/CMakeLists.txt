find_package(benchmark REQUIRED)
add_executable(bench_shell_solve shell_solve.cpp)
target_link_libraries(bench_shell_solve PRIVATE forcegrid::fem benchmark::benchmark)
target_include_directories(bench_shell_solve PRIVATE ${PROJECT_SOURCE_DIR}/tests)
