#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "hf/core/Error.h"
#include "hf/core/Progress.h"

namespace hf {
namespace {

TEST(Progress, PortionsMapOntoTheirSliceOfTheWhole) {
  Progress root;
  Progress second = root.portion(0.5, 1.0, "train");
  Progress tree = second.portion(0.0, 0.5, "tree 1");
  tree.update(0.5);
  EXPECT_DOUBLE_EQ(root.report().fraction, 0.625);
  EXPECT_EQ(root.report().stage, "train / tree 1");
  tree.setStage("level 3");
  EXPECT_EQ(root.report().stage, "train / tree 1 / level 3");
  second.finish();
  EXPECT_DOUBLE_EQ(root.report().fraction, 1.0);
  EXPECT_DOUBLE_EQ(root.report().etaSeconds, 0.0);
}

TEST(Progress, NeverGoesBackAndClamps) {
  Progress root;
  root.update(0.7);
  root.update(0.2);
  EXPECT_DOUBLE_EQ(root.report().fraction, 0.7);
  root.update(3.0);
  EXPECT_DOUBLE_EQ(root.report().fraction, 1.0);
}

TEST(Progress, EtaUnknownAtTheStart) {
  Progress root;
  EXPECT_LT(root.report().etaSeconds, 0.0);
  root.update(0.5);
  EXPECT_GE(root.report().etaSeconds, 0.0);
}

TEST(Progress, CancelReachesEveryPortionAndThrows) {
  Progress root;
  Progress child = root.portion(0.0, 0.3, "fuse");
  EXPECT_FALSE(child.cancelled());
  EXPECT_NO_THROW(child.throwIfCancelled());
  root.cancel();
  EXPECT_TRUE(child.cancelled());
  EXPECT_THROW(child.throwIfCancelled(), Cancelled);
  EXPECT_TRUE(root.report().cancelled);
}

TEST(Progress, CallbackSeesEveryUpdateFromManyThreads) {
  std::atomic<int> calls{0};
  Progress root([&](const ProgressReport& report) {
    EXPECT_GE(report.fraction, 0.0);
    EXPECT_LE(report.fraction, 1.0);
    ++calls;
  });
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      Progress mine = root.portion(t * 0.25, (t + 1) * 0.25, "worker");
      for (int i = 1; i <= 100; ++i) mine.update(i / 100.0);
    });
  for (auto& thread : threads) thread.join();
  EXPECT_GE(calls.load(), 400);
  EXPECT_DOUBLE_EQ(root.report().fraction, 1.0);
}

}  // namespace
}  // namespace hf
