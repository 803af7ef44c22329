# libFuzzer targets (clang, -DFORCEGRID_FUZZ=ON; `make fuzz` builds and runs them): every reader of
# files a user can hand forcegrid, built with AddressSanitizer and UndefinedBehaviorSanitizer.
foreach(target project grid_obj grid_msh csv cad_step cad_igs)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE forcegrid::io forcegrid::meshing)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
