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

namespace {

// Two sides of a bonded interface at x = 0 whose fields are linear up to it: v = a + L x on
// one side and, continuous there, a + K x on the other (the gradients differ along the
// normal, x, only); i at (-0.5, 0.1) and j at (0.5, 0.3), the interface point half-way.
struct BondedLinearSides {
  dsph::InterfaceSide<2> i, j;
  Eigen::Vector2d xi, xj;
};

BondedLinearSides bonded_linear_sides()
{
  const Eigen::Vector2d a(0.3, -0.2), xi(-0.5, 0.1), xj(0.5, 0.3);
  Eigen::Matrix2d L, K;
  L << 1.0, 0.5, -0.25, 2.0;
  K << 3.0, 0.5, 0.75, 2.0;
  return {{a + L * xi, L, 7.0, 0.5}, {a + K * xj, K, 2.0, 0.5}, xi, xj};
}

}  // namespace

TEST(InterfaceVelocity, GapVanishesForFieldsLinearUpToABondedInterface)
{
  using Vec = Eigen::Vector2d;
  const auto [i, j, xi, xj] = bonded_linear_sides();
  // The extrapolations meet at the interface point.
  const Vec gap = dsph::interface_gap<2>(i, j, xj - xi);
  EXPECT_LT(gap.norm(), 1e-15);
  // Moving the far side apart opens the gap by its share of the difference.
  dsph::InterfaceSide<2> apart = j;
  apart.velocity += Vec(0.1, 0.0);
  const Vec opened = dsph::interface_gap<2>(i, apart, xj - xi);
  EXPECT_NEAR(opened(0), dsph::interface_share(7.0, 2.0) * 0.1, 1e-15);
}

// The interface traction's velocity terms (interface_limiters, interface_normal_viscosity,
// combined_normal_viscosity, interface_shear_term):
// none where both sides' fields are linear up to the interface (a smooth wave crosses it
// undamped), the whole plain difference where two atoms move apart as rigid bodies, and a
// force that never does work with the pair's relative motion.
TEST(InterfaceVelocity, TractionTermsVanishOnLinearFieldsAndOnlyHeat)
{
  using Vec = Eigen::Vector2d;
  using Mat = Eigen::Matrix2d;
  const auto [i, j, xi, xj] = bonded_linear_sides();
  const Vec xij = xi - xj;
  const dsph::InterfaceLimiters linear = dsph::interface_limiters<2>(i, j, xij);
  EXPECT_EQ(linear.normal, 0.0);
  EXPECT_EQ(linear.tangential, 0.0);

  // Uniform velocities (no gradients): the extrapolated jump is the plain one, factor 1.
  const dsph::InterfaceSide<2> still_i{Vec(1.0, 0.5), Mat::Zero(), 7.0, 0.5};
  const dsph::InterfaceSide<2> still_j{Vec(-1.0, 2.0), Mat::Zero(), 2.0, 0.5};
  const dsph::InterfaceLimiters rigid = dsph::interface_limiters<2>(still_i, still_j, xij);
  EXPECT_DOUBLE_EQ(rigid.normal, 1.0);
  EXPECT_DOUBLE_EQ(rigid.tangential, 1.0);

  // A gradient that carries the extrapolated jump past the plain one is clipped to it (the
  // minmod); one that turns it around takes none of it.
  Mat steep = Mat::Zero();
  steep(0, 0) = 10.0;  // dv_x/dx: i's extrapolation towards j runs far ahead
  const dsph::InterfaceSide<2> over_i{Vec(1.0, 0.0), steep, 7.0, 0.5};
  const dsph::InterfaceSide<2> over_j{Vec(0.0, 0.0), Mat::Zero(), 2.0, 0.5};
  const Vec along(-1.0, 0.0);  // x_i - x_j: j on i's right
  EXPECT_DOUBLE_EQ(dsph::interface_limiters<2>(over_i, over_j, along).normal, 1.0);
  const dsph::InterfaceSide<2> turned_i{Vec(1.0, 0.0), -steep, 7.0, 0.5};
  EXPECT_DOUBLE_EQ(dsph::interface_limiters<2>(turned_i, over_j, along).normal, 0.0);
  const dsph::InterfaceSide<2> under_i{Vec(1.0, 0.0), -steep * 0.1, 7.0, 0.5};
  EXPECT_NEAR(dsph::interface_limiters<2>(under_i, over_j, along).normal, 0.5, 1e-15);

  // The series impedance and the term's work: the force on i, m m (dW/dr / r) T with
  // dW/dr < 0, against v_ij.
  EXPECT_NEAR(dsph::series_impedance(2.0, 6.0), 1.5, 1e-15);
  EXPECT_EQ(dsph::series_impedance(0.0, 0.0), 0.0);
  const Vec vij(0.4, -1.3);
  const double dw_over_r = -0.8, r = xij.norm();
  const Vec e = xij / r;
  // The normal term as a viscosity: its force -m m (dW/dr / r) Pi x_ij against v_ij.
  const double pi_n = dsph::interface_normal_viscosity(1.0, 3.0, 0.7, vij.dot(xij), r, 2.0, 5.0);
  EXPECT_NEAR(pi_n, -2.0 * 3.0 * 0.7 * vij.dot(e) / 10.0, 1e-14);
  EXPECT_LT((-dw_over_r * pi_n * xij).dot(vij), 0.0);
  // With an artificial viscosity: the larger of the two while closing in, the traction's
  // while opening up.
  EXPECT_EQ(dsph::combined_normal_viscosity(0.5, 0.2), 0.5);
  EXPECT_EQ(dsph::combined_normal_viscosity(0.1, 0.2), 0.2);
  EXPECT_EQ(dsph::combined_normal_viscosity(0.0, -0.2), -0.2);
  EXPECT_EQ(dsph::combined_normal_viscosity(0.3, 0.0), 0.3);
  // The shear term: its force m m (dW/dr / r) T opposes the sliding.
  const Vec term = dsph::interface_shear_term<2>(1.0, 1.0, 0.2, vij, xij, 2.0, 5.0);
  EXPECT_LT(dw_over_r * term.dot(vij), 0.0);
  EXPECT_NEAR(term.dot(e), 0.0, 1e-15);
  EXPECT_NEAR(term.norm(), 2.0 * 1.0 * 0.2 * (vij - vij.dot(e) * e).norm() * r / 10.0, 1e-14);
  EXPECT_EQ(dsph::interface_shear_term<2>(0.0, 1.0, 0.2, vij, xij, 2.0, 5.0).norm(), 0.0);
}
