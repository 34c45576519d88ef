// The interface velocity between two materials (src/dsph_interface_velocity.h): the shares
// of the acoustic Riemann problem, the gap's weight built on them, and a gap that vanishes
// where both sides' fields are linear up to a bonded interface.
#include <gtest/gtest.h>

#include "dsph_interface_velocity.h"

TEST(InterfaceVelocity, SharesAreTheAcousticRiemannProblems)
{
  // Steel (7830 kg/m3, 4569 m/s) next to aluminium (2703 kg/m3, 5240 m/s).
  const double z_steel = 7830.0 * 4569.0, z_aluminium = 2703.0 * 5240.0;
  const double steel = dsph::interface_share(z_steel, z_aluminium);
  const double aluminium = dsph::interface_share(z_aluminium, z_steel);
  EXPECT_NEAR(steel, 0.5672, 1e-4);  // the stiffer side moves less
  EXPECT_NEAR(steel + aluminium, 2.0, 1e-15);
  // The interface velocity v_i + share_i / 2 (v_j - v_i) is the same seen from either side.
  const double v_steel = 1.0, v_aluminium = -0.5;
  EXPECT_NEAR(v_steel + 0.5 * steel * (v_aluminium - v_steel), v_aluminium + 0.5 * aluminium * (v_steel - v_aluminium),
              1e-15);
  EXPECT_DOUBLE_EQ(dsph::interface_share(3.0, 3.0), 1.0);
  EXPECT_DOUBLE_EQ(dsph::interface_share(0.0, 0.0), 1.0);  // nothing to share: even
}

TEST(InterfaceVelocity, GapWeightIsTheShareOverTwiceTheFraction)
{
  const double zi = 2.0, zj = 5.0;
  // The two rows next to a planar interface: theta = 1/2, the share itself.
  EXPECT_NEAR(dsph::interface_gap_weight(zi, zj, 0.5, 0.5), dsph::interface_share(zi, zj), 1e-15);
  // One row further on i's side: theta_i = 3/4.
  EXPECT_NEAR(dsph::interface_gap_weight(zi, zj, 1.5, 0.5), zj / ((zi + zj) * 0.75), 1e-15);
  EXPECT_EQ(dsph::interface_gap_weight(0.0, 0.0, 0.5, 0.5), 0.0);
}

TEST(InterfaceVelocity, GapVanishesForFieldsLinearUpToABondedInterface)
{
  // v = a + L x on one side and, continuous at the interface x = 0, a + K x on the other.
  using Vec = Eigen::Vector2d;
  using Mat = Eigen::Matrix2d;
  const Vec a(0.3, -0.2);
  Mat L, K;
  L << 1.0, 0.5, -0.25, 2.0;
  K << 3.0, 0.5, 0.75, 2.0;  // the jump of the gradient is along the normal (x) only
  const Vec xi(-0.5, 0.1), xj(0.5, 0.3);
  const dsph::InterfaceSide<2> i{a + L * xi, L, 7.0, 0.5};
  const dsph::InterfaceSide<2> j{a + K * xj, K, 2.0, 0.5};
  // The interface point is half-way in x; the extrapolations meet there.
  const Vec gap = dsph::interface_gap<2>(i, j, xj - xi);
  EXPECT_LT(gap.norm(), 1e-15);
  // Moving the far side apart opens the gap by its share of the difference.
  dsph::InterfaceSide<2> apart = j;
  apart.velocity += Vec(0.1, 0.0);
  const Vec opened = dsph::interface_gap<2>(i, apart, xj - xi);
  EXPECT_NEAR(opened(0), dsph::interface_share(7.0, 2.0) * 0.1, 1e-15);
}
