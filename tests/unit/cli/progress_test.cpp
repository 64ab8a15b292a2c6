// The progress line of long jobs (issue 21: legitimately large work shows a bar and an estimate).
#include <gtest/gtest.h>

#include "progress.hpp"

namespace cli = seakeep::cli;

// The estimate is the time left at the mean rate so far: 25 of 100 in 10 s leaves 75 at 2.5 a
// second, 30 s; none before the first item or after the last.
TEST(Progress, EstimateIsTheRemainingAtTheMeanRate) {
  EXPECT_EQ(cli::progress_line(25, 100, "job", 10.0),
            "job [##########                              ] 25/100, 10 s, about 30 s left");
  EXPECT_EQ(cli::progress_line(0, 100, "", 3.0).find("left"), std::string::npos);
  EXPECT_EQ(cli::progress_line(100, 100, "", 3.0).find("left"), std::string::npos);
  // 100,000 frequencies, the first 1000 in 60 s: 99,000 x 0.06 s = 5940 s.
  EXPECT_NE(cli::progress_line(1000, 100000, "", 60.0).find("about 1 h 39 min left"), std::string::npos);
}

TEST(Progress, DurationsInReadableUnits) {
  EXPECT_EQ(cli::duration_text(0.4), "0 s");
  EXPECT_EQ(cli::duration_text(59.4), "59 s");
  EXPECT_EQ(cli::duration_text(192.0), "3 min 12 s");
  EXPECT_EQ(cli::duration_text(7500.0), "2 h 05 min");
}
