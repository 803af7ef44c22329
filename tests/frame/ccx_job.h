#pragma once
// A CalculiX (ccx) job for the frame tests: a fresh folder for its input, and the run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace forcegrid::testing {

//! An empty folder for the job called name, in the tests' temporary folder (one per process).
inline std::filesystem::path fresh_ccx_dir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / (name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

//! Runs ccx on dir/job.inp (results in dir/job.dat); a test failure naming the log when it fails.
inline void run_ccx(const std::filesystem::path& dir) {
  const std::string cmd = "cd " + dir.string() + " && ccx job > ccx.log 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "ccx failed; see " << (dir / "ccx.log");
}

}  // namespace forcegrid::testing
