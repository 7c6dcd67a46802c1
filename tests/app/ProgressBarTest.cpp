#include "ProgressBar.h"

#include <gtest/gtest.h>

#include <sstream>
#include <thread>
#include <vector>

namespace hf::cli {
namespace {

ProgressReport at(double fraction, const std::string& stage = "convert", double eta = 13.0) {
  ProgressReport report;
  report.fraction = fraction;
  report.stage = stage;
  report.elapsedSeconds = 5.0;
  report.etaSeconds = eta;
  return report;
}

int countOf(const std::string& text, const std::string& what) {
  int count = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++count;
  return count;
}

TEST(ProgressBar, RendersStageBarPercentAndEta) {
  EXPECT_EQ(ProgressBar::renderLine(at(0.42), 10), "convert [####......] 42% ETA 0:13");
  EXPECT_EQ(ProgressBar::renderLine(at(1.0), 10), "convert [##########] 100% done in 0:05");
  EXPECT_EQ(ProgressBar::renderLine(at(0.0, "", -1.0), 4), "working [....] 0% ETA --:--");
}

TEST(ProgressBar, FormatsDurations) {
  EXPECT_EQ(ProgressBar::formatDuration(13.2), "0:13");
  EXPECT_EQ(ProgressBar::formatDuration(725), "12:05");
  EXPECT_EQ(ProgressBar::formatDuration(3723), "1:02:03");
  EXPECT_EQ(ProgressBar::formatDuration(-1), "--:--");
}

TEST(ProgressBar, OnATerminalRedrawsOneLineAtMostTenTimesASecond) {
  std::ostringstream out;
  double now = 0.0;
  ProgressBar bar(out, true, [&now] { return now; });
  for (int i = 0; i <= 100; ++i) {  // 100 reports within 0.5 s
    bar.report(at(i / 200.0));
    now += 0.005;
  }
  bar.finish();
  const std::string text = out.str();
  EXPECT_LE(countOf(text, "\r"), 5 + 1 + 1) << "at most ~10 Hz plus the final redraw";
  EXPECT_EQ(countOf(text, "\n"), 1) << "one line, ended by finish()";
  EXPECT_NE(text.find("\x1b[K"), std::string::npos);
  EXPECT_NE(text.rfind("50%"), std::string::npos) << "finish() shows where the work really ended";
}

TEST(ProgressBar, OffATerminalWritesAPlainLineEachTenth) {
  std::ostringstream out;
  double now = 0.0;
  ProgressBar bar(out, false, [&now] { return now; });
  for (int i = 0; i <= 1000; ++i) {
    bar.report(at(i / 1000.0));
    now += 0.001;
  }
  bar.finish();
  const std::string text = out.str();
  EXPECT_EQ(countOf(text, "\n"), 11) << text;  // 0%, 10%, ..., 100%
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_NE(text.find("convert: 10% (elapsed 0:05, ETA 0:13)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("convert: 100% (elapsed 0:05)\n"), std::string::npos) << text;
}

TEST(ProgressBar, OffATerminalSlowWorkStillReportsEveryFewSeconds) {
  std::ostringstream out;
  double now = 0.0;
  ProgressBar bar(out, false, [&now] { return now; });
  for (int i = 0; i <= 60; ++i) {  // 0.1% a second: a minute without crossing a tenth
    bar.report(at(i / 1000.0));
    now += 1.0;
  }
  const int lines = countOf(out.str(), "\n");
  EXPECT_GE(lines, 60 / int(ProgressBar::kPlainInterval));
  EXPECT_LE(lines, 60 / int(ProgressBar::kPlainInterval) + 2);
}

TEST(ProgressBar, TakesReportsFromManyThreads) {
  std::ostringstream out;
  {
    ProgressBar bar(out, false);
    Progress progress(bar.callback());
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
      threads.emplace_back([&progress, t] {
        Progress part = progress.portion(t / 4.0, (t + 1) / 4.0, "part");
        for (int i = 0; i <= 1000; ++i) part.update(i / 1000.0);
      });
    for (std::thread& thread : threads) thread.join();
  }
  const std::string text = out.str();
  EXPECT_NE(text.find("100%"), std::string::npos) << text;
  EXPECT_LE(countOf(text, "\n"), 12) << text;
}

}  // namespace
}  // namespace hf::cli
