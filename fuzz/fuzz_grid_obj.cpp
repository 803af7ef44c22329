// libFuzzer target: grid files (.obj) through the grid reader, and the grid it returns through the
// quality measures (what `forcegrid quality` does with a stranger's file).
#include <cstdint>

#include "forcegrid/core/errors.h"
#include "forcegrid/io/grid_readers.h"
#include "forcegrid/meshing/quality.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    forcegrid::Grid g = forcegrid::read_grid(forcegrid::fuzz::input_file(data, size, ".obj"));
    forcegrid::measure_quality(g, {});
  } catch (const forcegrid::InvalidInput&) {
  }
  return 0;
}
