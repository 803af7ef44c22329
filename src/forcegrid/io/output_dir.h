#pragma once
// All-or-nothing output: files are written into a hidden staging folder inside DIR and moved into
// DIR only by commit(). If the run fails before that, the staging folder (and DIR, when this run
// created it) is removed, so nothing partial is left behind.
#include <filesystem>
#include <string>

namespace forcegrid {

class StagedOutput {
 public:
  //! dir: the output folder (created if missing). Throws InvalidInput if it cannot be created.
  explicit StagedOutput(const std::filesystem::path& dir);
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  //! Where to write the file called name (a plain file name, no folders).
  std::filesystem::path path(const std::string& name) const { return staging_ / name; }
  const std::filesystem::path& dir() const { return dir_; }
  //! Moves every staged file into dir, replacing files of the same name.
  void commit();

 private:
  std::filesystem::path dir_, staging_;
  bool created_dir_ = false, committed_ = false;
};

}  // namespace forcegrid
