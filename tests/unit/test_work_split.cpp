// How a pair's work is shared by its two atoms (src/dsph_work_split.h): the shares always
// add up to the whole (the energy the pair force does is conserved), an atom that holds no
// internal energy gives none while its partner can, and no atom gives more in a step than
// its bound, what holds and weight allow.
#include <gtest/gtest.h>

#include "dsph_work_split.h"

TEST(WorkSplit, ShareOfSplitsBySizesAndHalvesNothing)
{
  EXPECT_DOUBLE_EQ(dsph::share_of(1.0, 3.0), 0.25);
  EXPECT_DOUBLE_EQ(dsph::share_of(-1.0, 3.0), 0.25);
  EXPECT_DOUBLE_EQ(dsph::share_of(0.0, 0.0), 0.5);
}

TEST(WorkSplit, HeldShareDrawsAsTheAtomsHoldWithinTheirBounds)
{
  // Ample bounds: as the two hold (1 : 3), whatever the fallback.
  EXPECT_DOUBLE_EQ(dsph::held_share(0.9, 1e-3, 1.0, 3.0, 0.05, 0.05), 0.25);
  // An atom at zero gives nothing while the other's bound covers the demand.
  EXPECT_DOUBLE_EQ(dsph::held_share(0.5, 1e-3, 0.0, 2.0, 0.05, 0.05), 0.0);
  EXPECT_DOUBLE_EQ(dsph::held_share(0.5, 1e-3, 2.0, 0.0, 0.05, 0.05), 1.0);
  // Beyond the other's bound (2 x 0.05 = 0.1 of a demand of 0.5) the rest is split as the
  // fallback says: the first gives 0.5 x 0.4 = 0.2 of 0.5.
  EXPECT_DOUBLE_EQ(dsph::held_share(0.5, 0.5, 0.0, 2.0, 0.05, 0.05), 0.4);
  // Both bounds reached: each gives its bound, the remainder by the fallback.
  const double demand = 1.0, share = dsph::held_share(0.25, demand, 1.0, 3.0, 0.1, 0.1);
  const double first = share * demand, second = (1.0 - share) * demand;
  EXPECT_NEAR(first, 0.1 + 0.25 * (1.0 - 0.1 - 0.3), 1e-15);
  EXPECT_NEAR(first + second, demand, 1e-15);
  // A step of zero length: as held.
  EXPECT_DOUBLE_EQ(dsph::held_share(0.5, 0.0, 1.0, 3.0, 0.05, 0.05), 0.25);
  // Neither holds anything: the fallback.
  EXPECT_DOUBLE_EQ(dsph::held_share(0.3, 1e-3, 0.0, 0.0, 0.05, 0.05), 0.3);
}

TEST(WorkSplit, ShortfallCoverTakesWhatIsMissingOrAllThatMayBeGiven)
{
  // Neighbours that may give 0.4 cover a need of 0.1: each gives a quarter of its part.
  EXPECT_DOUBLE_EQ(dsph::shortfall_cover(0.1, 0.4), 0.25);
  // A need beyond what they may give takes all of it.
  EXPECT_DOUBLE_EQ(dsph::shortfall_cover(2.0, 0.4), 1.0);
  // Neighbours that hold nothing give nothing (no division by zero).
  EXPECT_DOUBLE_EQ(dsph::shortfall_cover(0.1, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(dsph::shortfall_cover(0.0, 0.4), 0.0);
}
