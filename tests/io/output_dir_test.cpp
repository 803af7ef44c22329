#include "forcegrid/io/output_dir.h"

#include <gtest/gtest.h>

#include <fstream>

namespace forcegrid {
namespace {

namespace fs = std::filesystem;

TEST(StagedOutput, NothingAppearsUntilCommit) {
  fs::path dir = fs::path(::testing::TempDir()) / "staged_ok";
  fs::remove_all(dir);
  {
    StagedOutput out(dir);
    std::ofstream(out.path("a.txt")) << "a";
    EXPECT_FALSE(fs::exists(dir / "a.txt"));
    out.commit();
  }
  EXPECT_TRUE(fs::exists(dir / "a.txt"));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1) << "the staging folder is gone";
}

TEST(StagedOutput, FailureLeavesNoTrace) {
  fs::path dir = fs::path(::testing::TempDir()) / "staged_fail";
  fs::remove_all(dir);
  {
    StagedOutput out(dir);
    std::ofstream(out.path("half.txt")) << "partial";
  }  // no commit: as when a stage throws
  EXPECT_FALSE(fs::exists(dir)) << "a folder this run created is removed again";
}

}  // namespace
}  // namespace forcegrid
