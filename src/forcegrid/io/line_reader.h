#pragma once
// Line-by-line reading of text files that names file and line in every error.
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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

//! The comma-separated cells of a CSV line, blanks trimmed (no quoting: forcegrid's CSV files have none).
inline std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream s(line);
  while (std::getline(s, cell, ',')) {
    size_t a = cell.find_first_not_of(" \t"), b = cell.find_last_not_of(" \t");
    out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

}  // namespace forcegrid
