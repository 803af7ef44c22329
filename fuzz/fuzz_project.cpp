// libFuzzer target: project files (TOML) through the project reader.
#include <cstdint>
#include <string>

#include "forcegrid/core/errors.h"
#include "forcegrid/io/project_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    forcegrid::parse_project(std::string(reinterpret_cast<const char*>(data), size), "/tmp/fuzz/project.toml");
  } catch (const forcegrid::InvalidInput&) {
  }
  return 0;
}
