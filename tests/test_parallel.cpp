// parallel_for (springopt/parallel.hpp) and the CLI's progress printer (src/cli/progress.cpp):
// every item once, progress serialised and counting to the total, the first exception and
// cancellation rethrown; the printer's bar and its line per 10 %.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "progress.hpp"
#include "springopt/parallel.hpp"

using namespace springopt;

TEST(Parallel, ThreadCountIsAtLeastOneAndAtMostTheWork) {
  EXPECT_EQ(thread_count(8, 3), 3);
  EXPECT_EQ(thread_count(2, 100), 2);
  EXPECT_EQ(thread_count(-1, 0), 1);
  const int all = thread_count(0, 1000);
  EXPECT_GE(all, 1);
  EXPECT_LE(all, 1000);
}

TEST(Parallel, RunsEveryItemExactlyOnceForAnyThreadCount) {
  for (int threads : {1, 2, 3, 7}) {
    const std::size_t n = 1000;
    std::vector<std::atomic<int>> runs(n);
    parallel_for(n, threads, [&](std::size_t i) { ++runs[i]; });
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(runs[i].load(), 1) << "item " << i << ", " << threads << " threads";
  }
}

TEST(Parallel, ProgressCountsOneByOneToTheTotalWithoutOverlap) {
  const std::size_t n = 500;
  std::vector<std::size_t> seen;
  std::atomic<int> inside{0};
  bool overlapped = false;
  parallel_for(n, 4, [](std::size_t) {}, [&](std::size_t done, std::size_t total) {
    if (++inside != 1) overlapped = true;
    EXPECT_EQ(total, n);
    seen.push_back(done);
    --inside;
  });
  EXPECT_FALSE(overlapped) << "progress calls must be serialised";
  ASSERT_EQ(seen.size(), n);
  for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(seen[k], k + 1);
}

TEST(Parallel, NoItemsNoCalls) {
  int calls = 0;
  parallel_for(0, 4, [&](std::size_t) { ++calls; }, [&](std::size_t, std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(Parallel, TheFirstExceptionIsRethrownAsItWas) {
  try {
    parallel_for(100, 3, [](std::size_t i) {
      if (i == 17) throw std::invalid_argument("item 17 is bad");
    });
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "item 17 is bad");
  }
}

TEST(Parallel, CancelStopsTheLoopWithCancelled) {
  std::atomic<int> polls{0}, runs{0};
  EXPECT_THROW(parallel_for(10000, 2, [&](std::size_t) { ++runs; }, {}, [&] { return ++polls > 5; }), Cancelled);
  EXPECT_LT(runs.load(), 10000) << "a cancelled loop stops early";
}

namespace {

// What a printer writes for a task of `total` items, every item reported in turn.
std::string printed(bool terminal, std::size_t total) {
  std::FILE* f = std::tmpfile();
  const ProgressFn p = frontend::progress_printer(terminal, f);
  for (std::size_t k = 1; k <= total; ++k) p("designs", k, total);
  std::fflush(f);
  std::rewind(f);
  std::string text;
  for (int c; (c = std::fgetc(f)) != EOF;) text += static_cast<char>(c);
  std::fclose(f);
  return text;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t a = 0;
  for (std::size_t b; (b = text.find('\n', a)) != std::string::npos; a = b + 1) out.push_back(text.substr(a, b - a));
  return out;
}

}  // namespace

TEST(ProgressPrinter, NotATerminalGivesOneLinePerTenPercent) {
  const std::vector<std::string> lines = lines_of(printed(false, 100));
  ASSERT_EQ(lines.size(), 10u);
  for (int k = 1; k <= 10; ++k) {
    const std::string& l = lines[k - 1];
    EXPECT_EQ(l.rfind("springopt: designs: " + std::to_string(10 * k) + " % (" + std::to_string(10 * k) + "/100)", 0), 0u)
        << l;
  }
  EXPECT_NE(lines.back().find("/s"), std::string::npos) << "the rate";
  for (std::size_t k = 0; k + 1 < lines.size(); ++k) EXPECT_NE(lines[k].find("ETA"), std::string::npos) << lines[k];
}

TEST(ProgressPrinter, FewItemsStillEndAtOneHundredPercentWithAtMostTenLines) {
  const std::vector<std::string> lines = lines_of(printed(false, 7));
  ASSERT_FALSE(lines.empty());
  EXPECT_LE(lines.size(), 7u);
  EXPECT_EQ(lines.back().rfind("springopt: designs: 100 % (7/7)", 0), 0u) << lines.back();
}

TEST(ProgressPrinter, ATerminalGetsABarRedrawnInPlaceAndEndedByANewline) {
  const std::string text = printed(true, 50);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.front(), '\r');
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(lines_of(text).size(), 1u) << "one line, redrawn with \\r";
  EXPECT_NE(text.find("50/50"), std::string::npos);
  EXPECT_NE(text.find('#'), std::string::npos);
}

TEST(ProgressPrinter, QuietMeansNoProgressFunction) { EXPECT_FALSE(frontend::stderr_progress(true)); }
