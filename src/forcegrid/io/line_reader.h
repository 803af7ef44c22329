#pragma once
// Line-by-line reading of text files that names file and line in every error.
#include <fstream>
#include <string>

#include "forcegrid/core/errors.h"

namespace forcegrid {

//! Line-by-line reader that names file and line in every error.
class Lines {
 public:
  explicit Lines(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw InvalidInput("cannot read '" + path + "': no such file or not readable");
  }
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  std::string next_required(const char* what) {
    std::string line;
    if (!next(line)) fail(std::string("file ends before ") + what);
    return line;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InvalidInput(path_ + ":" + std::to_string(number_) + ": " + what);
  }

 private:
  std::string path_;
  std::ifstream in_;
  long number_ = 0;
};

}  // namespace forcegrid
