// The progress line's text: counts, percentage, rate and ETA from known counts and times.
#include "core/progress.h"

#include <gtest/gtest.h>

using regrasp::Progress;

TEST(ProgressFormat, CountsRateAndEta) {
  EXPECT_EQ(Progress::format("sampling", 500, 1000, 2.0), "sampling: 500/1000 (50%), 250/s, ETA 2.0 s");
  EXPECT_EQ(Progress::format("sampling", 1000, 4000, 0.5), "sampling: 1000/4000 (25%), 2.0k/s, ETA 1.5 s");
  EXPECT_EQ(Progress::format("tests", 3000000, 0, 2.0), "tests: 3000000, 1.5M/s");
  EXPECT_EQ(Progress::format("cells", 1, 1000, 1.0), "cells: 1/1000 (0%), 1/s, ETA 16 min 39 s");
}

TEST(ProgressFormat, NoEtaWhenDoneOrTotalUnknown) {
  EXPECT_EQ(Progress::format("sampling", 1000, 1000, 2.0), "sampling: 1000/1000 (100%), 500/s");
  EXPECT_EQ(Progress::format("links", 42, 0, 2.0), "links: 42, 21/s");
  EXPECT_EQ(Progress::format("links", 0, 10, 0.0), "links: 0/10 (0%)");
}

TEST(Progress, QuietIsDisabled) {
  Progress p("x", 10, true);
  EXPECT_FALSE(p.enabled());
  p.advance(5);  // must not print or fail
}
