// libFuzzer target: .igs files through OpenCASCADE into a face (what `forcegrid mesh file.igs` does
// first), and the face's boundary evaluated.
#include <cstdint>

#include "forcegrid/core/errors.h"
#include "forcegrid/io/cad_files.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    forcegrid::Face f = forcegrid::load_surface(forcegrid::fuzz::input_file(data, size, ".igs"));
    (void)f.area();
    for (size_t l = 0; l < f.loops().size(); ++l)
      for (size_t k = 0; k < f.loops()[l].edges.size(); ++k)
        (void)f.edge_point(int(l), int(k), f.loops()[l].edges[k].t_start);
  } catch (const forcegrid::InvalidInput&) {
  }
  return 0;
}
