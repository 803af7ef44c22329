#pragma once
// A text file opened for writing that closes itself; writers format with printf (fast, locale-free).
// Internal to io/.
#include <cstdio>
#include <filesystem>

#include "forcegrid/core/errors.h"

namespace forcegrid {

struct TextFile {
  std::FILE* f;
  explicit TextFile(const std::filesystem::path& p) : f(std::fopen(p.c_str(), "w")) {
    if (!f) throw InvalidInput("cannot write '" + p.string() + "'");
  }
  ~TextFile() { std::fclose(f); }
  TextFile(const TextFile&) = delete;
  TextFile& operator=(const TextFile&) = delete;
};

}  // namespace forcegrid
