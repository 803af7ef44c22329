// What a run tells its user on stderr: warnings once each, kept for report.json; progress in a log.
#include "forcegrid/core/progress.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace forcegrid {
namespace {

TEST(Progress, WarningsAreKeptOnceAndPrintedWhenAsked) {
  Progress silent;
  ::testing::internal::CaptureStderr();
  silent.warn("a load is left out");
  silent.warn("a load is left out");
  silent.warn("no membrane force");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  ASSERT_EQ(silent.warnings().size(), 2u);
  EXPECT_EQ(silent.warnings()[1], "no membrane force");

  Progress loud(Progress::Display::none, true);  // -q: no progress, warnings all the same
  ::testing::internal::CaptureStderr();
  loud.warn("a load is left out");
  loud.warn("a load is left out");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "forcegrid: warning: a load is left out\n");
}

TEST(Progress, ALogShowsOnlyStagesThatRunLongerThanAFewSeconds) {
  Progress log(Progress::Display::log, true);
  ::testing::internal::CaptureStderr();
  log.note("meshing: about 300 thousand triangles");
  log.begin("quick stage");
  log.update(0.5);
  log.end();
  log.begin("long stage");
  std::this_thread::sleep_for(std::chrono::milliseconds(3100));
  log.update(0.4);
  log.update(0.5);  // within the 10 s interval: not shown
  log.end();
  const std::string out = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(out.find("quick stage"), std::string::npos) << out;
  EXPECT_NE(out.find("meshing: about 300 thousand triangles\n"), std::string::npos) << out;
  EXPECT_NE(out.find("forcegrid: long stage 40% after 3 s\n"), std::string::npos) << out;
  EXPECT_EQ(out.find("long stage 50%"), std::string::npos) << out;
  EXPECT_NE(out.find("forcegrid: long stage 100% after 3 s\n"), std::string::npos) << out;
}

}  // namespace
}  // namespace forcegrid
