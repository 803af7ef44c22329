#include "forcegrid/io/output_dir.h"

#include <unistd.h>

#include "forcegrid/core/errors.h"

namespace forcegrid {

namespace fs = std::filesystem;

StagedOutput::StagedOutput(const fs::path& dir) : dir_(dir) {
  std::error_code ec;
  if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec))
    throw InvalidInput("output '" + dir_.string() + "' exists and is not a folder");
  if (!fs::exists(dir_, ec)) {
    if (!fs::create_directories(dir_, ec) || ec)
      throw InvalidInput("cannot create output folder '" + dir_.string() + "': " + ec.message());
    created_dir_ = true;
  }
  staging_ = dir_ / (".forcegrid-staging-" + std::to_string(::getpid()));
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec) || ec)
    throw InvalidInput("cannot write into output folder '" + dir_.string() + "': " + ec.message());
}

StagedOutput::~StagedOutput() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
  if (!committed_ && created_dir_) fs::remove(dir_, ec);  // only removes it if empty
}

void StagedOutput::commit() {
  for (const auto& entry : fs::directory_iterator(staging_)) {
    std::error_code ec;
    fs::rename(entry.path(), dir_ / entry.path().filename(), ec);
    if (ec)
      throw InvalidInput("cannot move '" + entry.path().filename().string() + "' into '" + dir_.string() +
                         "': " + ec.message());
  }
  committed_ = true;
}

}  // namespace forcegrid
