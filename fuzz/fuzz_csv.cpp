// libFuzzer target: the CSV readers (principal-direction fields and section catalogues).
#include <cstdint>

#include "forcegrid/core/errors.h"
#include "forcegrid/io/catalogue_file.h"
#include "forcegrid/io/field_readers.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = forcegrid::fuzz::input_file(data, size, ".csv");
  try {
    forcegrid::read_principal_directions(path);
  } catch (const forcegrid::InvalidInput&) {
  }
  try {
    forcegrid::read_catalogue(path);
  } catch (const forcegrid::InvalidInput&) {
  }
  return 0;
}
