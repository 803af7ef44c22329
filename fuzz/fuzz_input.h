#pragma once
// Shared by the fuzz targets: the readers take files, so each input is written to a file of its
// own in /dev/shm (or /tmp) first. Only InvalidInput (bad input, exit 2) may come out of a reader;
// anything else — a crash, a sanitizer report, another exception — is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

namespace forcegrid::fuzz {

inline std::string input_file(const uint8_t* data, size_t size, const char* extension) {
  static const std::string dir = std::filesystem::exists("/dev/shm") ? "/dev/shm" : "/tmp";
  std::string path = dir + "/forcegrid_fuzz_" + std::to_string(::getpid()) + extension;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  return path;
}

}  // namespace forcegrid::fuzz
