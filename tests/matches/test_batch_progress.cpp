// Progress lines (matches/batch/batch_progress.h): the text of a line worked by hand, the rate, the
// time left at that rate, and what a batch's episodes are made of.
#include <gtest/gtest.h>

#include "matches/batch/batch_progress.h"

namespace mslsim {
namespace {

TEST(BatchProgress, ACornerLineCountsEpisodesAndSituationsWithTheTimeLeft) {
  // 120 of 900 in 10 s: 12 episodes/s, 780 left: 65 s.
  EXPECT_EQ(
      progress_text("corners", 120, 900, "episodes", corner_batch_detail(300, 3), false, 10.0),
      "corners: 120 of 900 episodes (300 situations x 3 strategies), 12.0 episodes/s, ETA 1 min 05 "
      "s");
  // 3 of 3000 in 60 s: 2997 / 0.05 = 59940 s = 16 h 39 min.
  EXPECT_EQ(progress_text("sweep", 3, 3000, "episodes", "", false, 60.0),
            "sweep: 3 of 3000 episodes, 0.1 episodes/s, ETA 16 h 39 min");
  EXPECT_EQ(progress_text("corners", 0, 10, "episodes", "", false, 1.0),
            "corners: 0 of 10 episodes, 0.0 episodes/s, ETA unknown");
  EXPECT_EQ(progress_text("corners", 10, 10, "episodes", "", false, 42.4),
            "corners: 10 of 10 episodes, 0.2 episodes/s, done in 42 s");
}

TEST(BatchProgress, AMatchLineIsSimulatedTimeAtAMultipleOfRealTime) {
  // 120 simulated s in 0.5 s: 240x; 482 s left at 240x: 2.0 s.
  EXPECT_EQ(progress_text("match", 120, 602, "s simulated", "", true, 0.5),
            "match: 120 of 602 s simulated, 240x real time, ETA 2.0 s");
  EXPECT_EQ(progress_text("match", 602, 602, "s simulated", "", true, 2.5),
            "match: 602 of 602 s simulated, 241x real time, done in 2.5 s");
}

TEST(BatchProgress, WhatABatchIsMadeOf) {
  EXPECT_EQ(corner_batch_detail(300, 3), "300 situations x 3 strategies");
  EXPECT_EQ(corner_batch_detail(1, 1), "1 situation x 1 strategy");
  EXPECT_EQ(corner_batch_detail(75, 3, 4), "4 grid points x 75 situations x 3 strategies");
}

}  // namespace
}  // namespace mslsim
