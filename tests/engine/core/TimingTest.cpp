#include <gtest/gtest.h>

#include <thread>

#include "hf/core/Timing.h"

namespace hf {
namespace {

TEST(StageTimings, SumsCallsPerStageInFirstSeenOrder) {
  StageTimings timings;
  timings.add("integrate", 0.002);
  timings.add("track", 0.001);
  timings.add("integrate", 0.004);
  const auto stages = timings.stages();
  ASSERT_EQ(stages.size(), 2u);
  EXPECT_EQ(stages[0].name, "integrate");
  EXPECT_EQ(stages[0].calls, 2);
  EXPECT_DOUBLE_EQ(stages[0].totalSeconds, 0.006);
  EXPECT_DOUBLE_EQ(stages[0].meanMilliseconds(), 3.0);
  EXPECT_DOUBLE_EQ(timings.totalSeconds(), 0.007);
  const std::string table = timings.table();
  EXPECT_NE(table.find("integrate"), std::string::npos);
  EXPECT_NE(table.find("85.7%"), std::string::npos) << table;
}

TEST(ScopedTimer, RecordsTheScopeOnce) {
  StageTimings timings;
  {
    ScopedTimer timer(&timings, "sleep");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    timer.stop();
    timer.stop();
  }
  ASSERT_EQ(timings.stages().size(), 1u);
  EXPECT_EQ(timings.stages()[0].calls, 1);
  EXPECT_GE(timings.stages()[0].totalSeconds, 0.004);
}

TEST(ScopedTimer, NullTableIsFree) {
  ScopedTimer timer(nullptr, "nothing");
  EXPECT_GE(timer.elapsedSeconds(), 0.0);
}

}  // namespace
}  // namespace hf
