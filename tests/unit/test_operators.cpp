// The operators of docs/method.md: consistency of CSPM, exactness of DSPH across material
// interfaces where ISPH and CSPM fail, the Table 1 equality pattern, degenerate
// neighbourhoods, the key-point search, and approximate_all's summary.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "dsph_kernel.h"
#include "dsph_operators.h"
#include "dsph_particle_set.h"
#include "test_support.h"

namespace {

using dsph::Approximation;
using dsph::CubicSplineKernel;
using dsph::KeyPoint;
using dsph::Method;
using dsph::ParticleSet;
using dsph_test::Position;

constexpr KeyPoint kAllKeyPoints[] = {KeyPoint::self, KeyPoint::nearest, KeyPoint::second};

double norm(const std::array<double, 3>& v, int dim)
{
  double s = 0.0;
  for (int k = 0; k < dim; ++k) s += v[k] * v[k];
  return std::sqrt(s);
}

bool all_finite(const Approximation& a)
{
  return std::isfinite(a.f) && std::isfinite(a.grad[0]) && std::isfinite(a.grad[1]) && std::isfinite(a.grad[2]);
}

// DSPH with the key point of method.md for particle i (-1 for self).
Approximation dsph_at(const CubicSplineKernel& kernel, const ParticleSet& set, int i, KeyPoint key_point)
{
  return dsph_test::approximate_brute(kernel, Method::dsph, set, i,
                                      dsph::find_key_point(set, kernel.dim(), i, key_point));
}

// ---------------------------------------------------------------------------------------
// Consistency of CSPM on one material.

class CspmConsistency : public ::testing::TestWithParam<int> {};

TEST_P(CspmConsistency, ConstantAndLinearGradientExactOnJitter)
{
  const int dim = GetParam();
  const int n = dim == 1 ? 30 : dim == 2 ? 12 : 7;
  const double dx = 0.1;
  const CubicSplineKernel kernel(dim, 1.3 * dx);
  const auto points = dsph_test::jittered_lattice(dim, n, dx, 0.25, 11u + dim, {-0.3, 0.2, 0.1});
  const double volume = std::pow(dx, dim);
  const Position slope = {1.7, -2.3, 0.9};
  const auto one_material = [](const Position&) { return 1; };
  const ParticleSet constant =
      dsph_test::make_set(points, volume, one_material, [](const Position&, int) { return 4.25; });
  const ParticleSet linear = dsph_test::make_set(points, volume, one_material, [&](const Position& p, int) {
    return 0.5 + slope[0] * p[0] + (dim > 1 ? slope[1] * p[1] : 0.0) + (dim > 2 ? slope[2] * p[2] : 0.0);
  });
  int isph_constant_misses = 0;
  for (int i = 0; i < constant.size(); ++i) {
    const Approximation c = dsph_test::approximate_brute(kernel, Method::cspm, constant, i);
    ASSERT_FALSE(c.fallback) << i;
    EXPECT_FALSE(c.interface) << i;
    EXPECT_TRUE(dsph_test::near_scaled(c.f, 4.25, 1e-12)) << i;
    for (int k = 0; k < dim; ++k) EXPECT_NEAR(c.grad[k], 0.0, 1e-12) << i;

    const Approximation l = dsph_test::approximate_brute(kernel, Method::cspm, linear, i);
    ASSERT_FALSE(l.fallback) << i;
    for (int k = 0; k < dim; ++k) EXPECT_TRUE(dsph_test::near_scaled(l.grad[k], slope[k], 1e-12)) << i << " " << k;
    // CSPM's function is exact for constants only; this is what DSPH inherits (below).
    const Approximation isph = dsph_test::approximate_brute(kernel, Method::isph, constant, i);
    EXPECT_FALSE(isph.fallback);
    if (std::fabs(isph.f - 4.25) > 1e-2 * 4.25) ++isph_constant_misses;
  }
  // ISPH is not normalised: it misses a constant at least at the boundary of the set.
  EXPECT_GT(isph_constant_misses, 0);
}

TEST_P(CspmConsistency, OneMaterialDsphIsCspmForEveryKeyPoint)
{
  const int dim = GetParam();
  const int n = dim == 1 ? 25 : dim == 2 ? 10 : 6;
  const double dx = 0.1;
  const CubicSplineKernel kernel(dim, 1.25 * dx);
  const auto points = dsph_test::jittered_lattice(dim, n, dx, 0.2, 5u);
  const ParticleSet set = dsph_test::make_set(
      points, std::pow(dx, dim), [](const Position&) { return 3; },
      [](const Position& p, int) { return std::sin(3 * p[0]) + p[1] * p[1] - p[2]; });
  for (KeyPoint key_point : kAllKeyPoints) {
    for (int i = 0; i < set.size(); ++i) {
      EXPECT_EQ(dsph::find_key_point(set, dim, i, key_point), -1);
      const Approximation cspm = dsph_test::approximate_brute(kernel, Method::cspm, set, i);
      EXPECT_TRUE(dsph_test::same_approximation(dsph_at(kernel, set, i, key_point), cspm, dim, 1e-14)) << i;
    }
    const auto all_dsph = dsph::approximate_all(set, kernel, Method::dsph, key_point);
    const auto all_cspm = dsph::approximate_all(set, kernel, Method::cspm, key_point);
    for (int i = 0; i < set.size(); ++i)
      EXPECT_TRUE(dsph_test::same_approximation(all_dsph[i], all_cspm[i], dim, 1e-14)) << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, CspmConsistency, ::testing::Values(1, 2, 3),
                         [](const ::testing::TestParamInfo<int>& info) { return std::to_string(info.param) + "d"; });

// ---------------------------------------------------------------------------------------
// Two materials with a jump.

struct InterfaceCase {
  std::string name;
  int dim;
  int n;
  bool curved;  // a circle (2D) or sphere (3D) of material 2 instead of a plane
};

void PrintTo(const InterfaceCase& c, std::ostream* os)
{
  *os << c.name;
}

class TwoMaterials : public ::testing::TestWithParam<InterfaceCase> {
 protected:
  void SetUp() override
  {
    const InterfaceCase& c = GetParam();
    dim = c.dim;
    dx = 1.0 / c.n;
    kernel = CubicSplineKernel(dim, 1.3 * dx);
    points = dsph_test::jittered_lattice(dim, c.n, dx, 0.2, 99u + dim);
    const double plane = 0.4875;  // between lattice lines, away from particles
    const double radius = 0.29;
    material_of = [=](const Position& p) {
      if (!c.curved) return p[0] < plane ? 1 : 2;
      double r2 = 0.0;
      for (int k = 0; k < c.dim; ++k) r2 += (p[k] - 0.5) * (p[k] - 0.5);
      return r2 < radius * radius ? 2 : 1;
    };
  }

  // A different linear function per material, with a jump across the interface.
  Position slope_of(int material) const { return material == 1 ? Position{2.0, 3.0, 1.5} : Position{-1.0, 0.5, -2.0}; }
  double linear(const Position& p, int material) const
  {
    const Position s = slope_of(material);
    double value = material == 1 ? 1.0 : 5.0;
    for (int k = 0; k < dim; ++k) value += s[k] * p[k];
    return value;
  }
  static double constant(int material) { return material == 1 ? 2.0 : 7.0; }

  ParticleSet linear_set() const
  {
    return dsph_test::make_set(points, std::pow(dx, dim), material_of,
                               [this](const Position& p, int m) { return linear(p, m); });
  }
  ParticleSet constant_set() const
  {
    return dsph_test::make_set(points, std::pow(dx, dim), material_of,
                               [](const Position&, int m) { return constant(m); });
  }

  int dim = 2;
  double dx = 0.05;
  CubicSplineKernel kernel{2, 1.0};
  std::vector<Position> points;
  std::function<int(const Position&)> material_of;
};

TEST_P(TwoMaterials, InterfaceFlagIsForeignNeighbourInSupport)
{
  const ParticleSet set = linear_set();
  int interface_count = 0;
  for (int i = 0; i < set.size(); ++i) {
    const bool expected = dsph_test::has_foreign_neighbour(set, dim, kernel.support(), i);
    interface_count += expected ? 1 : 0;
    for (Method method : {Method::isph, Method::cspm, Method::dsph})
      EXPECT_EQ(dsph_test::approximate_brute(kernel, method, set, i).interface, expected)
          << dsph::method_name(method) << " particle " << i;
  }
  EXPECT_GT(interface_count, 10);
  EXPECT_LT(interface_count, set.size() / 2);
}

TEST_P(TwoMaterials, DsphExactAtInterfaceWhereIsphAndCspmFail)
{
  const ParticleSet constant_field = constant_set();
  const ParticleSet linear_field = linear_set();
  const double jump = constant(2) - constant(1);
  int interface_count = 0, cspm_f_misses = 0, isph_f_misses = 0, cspm_grad_misses = 0, isph_grad_misses = 0,
      cspm_linear_grad_misses = 0;
  for (int i = 0; i < linear_field.size(); ++i) {
    const Approximation self_linear = dsph_test::approximate_brute(kernel, Method::dsph, linear_field, i);
    if (!self_linear.interface) continue;
    ++interface_count;
    const int m = linear_field.material[i];
    const Position slope = slope_of(m);
    ASSERT_FALSE(self_linear.fallback) << i;
    // DSPH self: the gradient of a piecewise-linear field is exact ...
    for (int k = 0; k < dim; ++k)
      EXPECT_TRUE(dsph_test::near_scaled(self_linear.grad[k], slope[k], 1e-12)) << "particle " << i << " axis " << k;
    // ... and the function of a piecewise-constant one, with a zero gradient, for every key
    // point (the foreign value at any key point is the foreign constant).
    for (KeyPoint key_point : kAllKeyPoints) {
      const Approximation d = dsph_at(kernel, constant_field, i, key_point);
      ASSERT_FALSE(d.fallback) << i;
      EXPECT_TRUE(dsph_test::near_scaled(d.f, constant(m), 1e-12)) << dsph::key_point_name(key_point) << " " << i;
      for (int k = 0; k < dim; ++k) EXPECT_NEAR(d.grad[k] * kernel.h(), 0.0, 1e-12) << i;
    }

    const Approximation cspm_c = dsph_test::approximate_brute(kernel, Method::cspm, constant_field, i);
    const Approximation isph_c = dsph_test::approximate_brute(kernel, Method::isph, constant_field, i);
    const Approximation cspm_l = dsph_test::approximate_brute(kernel, Method::cspm, linear_field, i);
    EXPECT_FALSE(isph_c.fallback);
    if (std::fabs(cspm_c.f - constant(m)) > 1e-2 * constant(m)) ++cspm_f_misses;
    if (std::fabs(isph_c.f - constant(m)) > 1e-2 * constant(m)) ++isph_f_misses;
    // The exact gradient is zero; the jump seen over the support is jump / h.
    if (norm(cspm_c.grad, dim) > 1e-2 * jump / kernel.h()) ++cspm_grad_misses;
    if (norm(isph_c.grad, dim) > 1e-2 * jump / kernel.h()) ++isph_grad_misses;
    Position error = {0, 0, 0};
    for (int k = 0; k < dim; ++k) error[k] = cspm_l.grad[k] - slope[k];
    if (norm(error, dim) > 1e-2 * norm(slope, dim)) ++cspm_linear_grad_misses;
  }
  ASSERT_GT(interface_count, 10);
  // Particles whose farthest foreign neighbour barely enters the support are only slightly
  // off, so "most" rather than "all".
  EXPECT_GT(cspm_f_misses, interface_count / 2);
  EXPECT_GT(isph_f_misses, interface_count / 2);
  EXPECT_GT(cspm_grad_misses, interface_count / 2);
  EXPECT_GT(isph_grad_misses, interface_count / 2);
  EXPECT_GT(cspm_linear_grad_misses, interface_count / 2);
}

TEST_P(TwoMaterials, NonInterfaceGetCspmFromEveryDsphVariant)
{
  const ParticleSet set = linear_set();
  int checked = 0;
  for (int i = 0; i < set.size(); ++i) {
    const Approximation cspm = dsph_test::approximate_brute(kernel, Method::cspm, set, i);
    if (cspm.interface) continue;
    ++checked;
    for (KeyPoint key_point : kAllKeyPoints) {
      EXPECT_GE(dsph::find_key_point(set, dim, i, key_point), key_point == KeyPoint::self ? -1 : 0);
      EXPECT_TRUE(dsph_test::same_approximation(dsph_at(kernel, set, i, key_point), cspm, dim, 1e-14)) << i;
    }
  }
  EXPECT_GT(checked, set.size() / 2);
}

TEST_P(TwoMaterials, EveryMethodMatchesTheIndependentReference)
{
  const ParticleSet set = linear_set();
  for (Method method : {Method::isph, Method::cspm, Method::dsph})
    for (KeyPoint key_point : kAllKeyPoints) {
      if (method != Method::dsph && key_point != KeyPoint::self) continue;
      const auto results = dsph::approximate_all(set, kernel, method, key_point);
      for (int i = 0; i < set.size(); ++i) {
        const int key = method == Method::dsph ? dsph::find_key_point(set, dim, i, key_point) : -1;
        const auto ref = dsph_test::reference_approximation(set, dim, kernel.h(), method, i, key);
        const Approximation& got = results[i];
        const std::string label = std::string(dsph::method_name(method)) + "/" + dsph::key_point_name(key_point) +
                                  " particle " + std::to_string(i);
        EXPECT_EQ(got.interface, ref.interface) << label;
        EXPECT_EQ(got.fallback, ref.fallback) << label;
        // ISPH sums scale like the field; gradients like field / h.
        EXPECT_TRUE(dsph_test::near_scaled(got.f, ref.f, 1e-10)) << label;
        for (int k = 0; k < dim; ++k)
          EXPECT_TRUE(dsph_test::near_scaled(got.grad[k] * kernel.h(), ref.grad[k] * kernel.h(), 1e-10))
              << label << " axis " << k;
      }
    }
}

TEST_P(TwoMaterials, ApproximateAllEqualsPerParticleAndCounts)
{
  ParticleSet set = linear_set();
  // Degenerate extras: two isolated particles (one per material) and a lone material-1
  // particle surrounded by material 2 far away from the rest.
  set.add(9001, 50.0, 50.0, 50.0, std::pow(dx, dim), 1, 1.0);
  set.add(9002, -50.0, 50.0, -50.0, std::pow(dx, dim), 2, 2.0);
  const Position lone = {20.0, 20.0, dim > 2 ? 20.0 : 0.0};
  set.add(9003, lone[0], lone[1], lone[2], std::pow(dx, dim), 1, 3.0);
  for (int a = 0; a < 2 * dim; ++a) {
    Position p = lone;
    p[a / 2] += (a % 2 ? 1.0 : -1.0) * 0.9 * dx;
    p[(a / 2 + 1) % dim] += 0.3 * dx * (a + 1) / dim;
    set.add(9100 + a, p[0], p[1], p[2], std::pow(dx, dim), 2, 4.0 + a);
  }
  for (Method method : {Method::isph, Method::cspm, Method::dsph})
    for (KeyPoint key_point : kAllKeyPoints) {
      dsph::Summary summary;
      summary.particles = summary.interface = summary.fallback = -5;
      const auto results = dsph::approximate_all(set, kernel, method, key_point, &summary);
      ASSERT_EQ(static_cast<int>(results.size()), set.size());
      int interface = 0, fallback = 0;
      for (int i = 0; i < set.size(); ++i) {
        const int key = method == Method::dsph ? dsph::find_key_point(set, dim, i, key_point) : -1;
        const Approximation one = dsph_test::approximate_brute(kernel, method, set, i, key);
        EXPECT_TRUE(dsph_test::same_approximation(results[i], one, dim, 1e-13)) << i;
        EXPECT_TRUE(all_finite(results[i])) << i;
        interface += results[i].interface ? 1 : 0;
        fallback += results[i].fallback ? 1 : 0;
      }
      EXPECT_EQ(summary.particles, set.size());
      EXPECT_EQ(summary.interface, interface);
      EXPECT_EQ(summary.fallback, fallback);
      EXPECT_GT(interface, 2 * dim);
      if (method == Method::isph) {
        EXPECT_EQ(fallback, 0);
      } else {
        // The two isolated particles always; under DSPH also the lone interface particle.
        EXPECT_EQ(fallback, method == Method::dsph ? 3 : 2) << dsph::method_name(method);
      }
      const std::vector<Approximation> without_summary = dsph::approximate_all(set, kernel, method, key_point);
      for (int i = 0; i < set.size(); ++i)
        EXPECT_TRUE(dsph_test::same_approximation(without_summary[i], results[i], dim, 0.0)) << i;
    }
}

INSTANTIATE_TEST_SUITE_P(Shapes, TwoMaterials,
                         ::testing::Values(InterfaceCase{"plane2d", 2, 20, false},
                                           InterfaceCase{"circle2d", 2, 24, true},
                                           InterfaceCase{"plane3d", 3, 14, false},
                                           InterfaceCase{"sphere3d", 3, 14, true}),
                         [](const ::testing::TestParamInfo<InterfaceCase>& info) { return info.param.name; });

TEST(TwoMaterials1D, DsphExactAcrossJumpWhereCspmFails)
{
  const double dx = 0.05;
  const CubicSplineKernel kernel(1, 1.3 * dx);
  const auto points = dsph_test::jittered_lattice(1, 40, dx, 0.2, 3u);
  const ParticleSet set = dsph_test::make_set(
      points, dx, [](const Position& p) { return p[0] < 1.0 ? 1 : 2; },
      [](const Position& p, int m) { return m == 1 ? 1.0 + 2.0 * p[0] : 8.0 - 3.0 * p[0]; });
  int interface = 0, cspm_misses = 0;
  for (int i = 0; i < set.size(); ++i) {
    const Approximation d = dsph_test::approximate_brute(kernel, Method::dsph, set, i);
    if (!d.interface) continue;
    ++interface;
    ASSERT_FALSE(d.fallback);
    EXPECT_TRUE(dsph_test::near_scaled(d.grad[0], set.material[i] == 1 ? 2.0 : -3.0, 1e-12)) << i;
    const Approximation c = dsph_test::approximate_brute(kernel, Method::cspm, set, i);
    if (std::fabs(c.grad[0] - (set.material[i] == 1 ? 2.0 : -3.0)) > 1e-2 * 3.0) ++cspm_misses;
  }
  EXPECT_GE(interface, 4);
  EXPECT_EQ(cspm_misses, interface);
}

// ---------------------------------------------------------------------------------------
// Table 1 of the paper: which key points give equal results, particle by particle.

class TableOne : public ::testing::Test {
 protected:
  void SetUp() override
  {
    for (int i = 1; i <= 20; ++i) {
      const double x = i * dx;
      const int material = i <= 10 ? 1 : 2;
      set.add(i, x, 0.0, 0.0, dx, material, material == 1 ? x * x : 3.0 - 2.0 * x + 0.5 * x * x * x);
    }
  }
  // Particle numbers are 1-based as in the paper; indices are 0-based.
  static int index_of(int particle) { return particle - 1; }

  const double dx = 0.1;
  const CubicSplineKernel kernel{1, 1.2 * dx};
  ParticleSet set;
};

::testing::AssertionResult equal_f_and_gradient(const Approximation& a, const Approximation& b)
{
  if (dsph_test::near_scaled(a.f, b.f, 1e-12) && dsph_test::near_scaled(a.grad[0] * 0.12, b.grad[0] * 0.12, 1e-12))
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "f " << a.f << " vs " << b.f << ", df/dx " << a.grad[0] << " vs "
                                       << b.grad[0];
}

::testing::AssertionResult different_f_and_gradient(const Approximation& a, const Approximation& b)
{
  if (std::fabs(a.f - b.f) > 1e-6 && std::fabs(a.grad[0] - b.grad[0]) > 1e-6) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "f " << a.f << " vs " << b.f << ", df/dx " << a.grad[0] << " vs "
                                       << b.grad[0];
}

TEST_F(TableOne, KeyPointsAreTheNearestAndSecondForeignParticles)
{
  for (int particle : {8, 9, 10}) {
    EXPECT_EQ(dsph::find_key_point(set, 1, index_of(particle), KeyPoint::nearest), index_of(11)) << particle;
    EXPECT_EQ(dsph::find_key_point(set, 1, index_of(particle), KeyPoint::second), index_of(12)) << particle;
    EXPECT_EQ(dsph::find_key_point(set, 1, index_of(particle), KeyPoint::self), -1) << particle;
  }
  EXPECT_EQ(dsph::find_key_point(set, 1, index_of(12), KeyPoint::nearest), index_of(10));
  EXPECT_EQ(dsph::find_key_point(set, 1, index_of(12), KeyPoint::second), index_of(9));
}

TEST_F(TableOne, EqualityPatternOfParticles8To10AndTheirMirrors)
{
  auto at = [&](int particle, KeyPoint key_point) { return dsph_at(kernel, set, index_of(particle), key_point); };
  // Particle 8 (and its mirror 13): no foreign particle in the support, all rows equal.
  for (int particle : {8, 13}) {
    const Approximation nearest = at(particle, KeyPoint::nearest), second = at(particle, KeyPoint::second),
                        self = at(particle, KeyPoint::self);
    EXPECT_FALSE(self.interface);
    EXPECT_DOUBLE_EQ(nearest.f, self.f);
    EXPECT_DOUBLE_EQ(second.f, self.f);
    EXPECT_DOUBLE_EQ(nearest.grad[0], self.grad[0]);
    EXPECT_DOUBLE_EQ(second.grad[0], self.grad[0]);
  }
  // Particle 9 (and 12): one foreign particle, which is x_k1: nearest == self != second.
  for (int particle : {9, 12}) {
    const Approximation nearest = at(particle, KeyPoint::nearest), second = at(particle, KeyPoint::second),
                        self = at(particle, KeyPoint::self);
    EXPECT_TRUE(self.interface);
    EXPECT_TRUE(equal_f_and_gradient(nearest, self)) << particle;
    EXPECT_TRUE(different_f_and_gradient(second, self)) << particle;
  }
  // Particle 10 (and 11): two foreign particles, all rows differ.
  for (int particle : {10, 11}) {
    const Approximation nearest = at(particle, KeyPoint::nearest), second = at(particle, KeyPoint::second),
                        self = at(particle, KeyPoint::self);
    EXPECT_TRUE(self.interface);
    EXPECT_TRUE(different_f_and_gradient(nearest, self)) << particle;
    EXPECT_TRUE(different_f_and_gradient(second, self)) << particle;
    EXPECT_TRUE(different_f_and_gradient(nearest, second)) << particle;
  }
  for (int particle = 1; particle <= 20; ++particle)
    for (KeyPoint key_point : kAllKeyPoints) EXPECT_FALSE(at(particle, key_point).fallback) << particle;
}

TEST_F(TableOne, ApproximateAllReproducesThePatternAndTheReference)
{
  std::vector<std::vector<Approximation>> rows;
  for (KeyPoint key_point : kAllKeyPoints) {
    dsph::Summary summary;
    rows.push_back(dsph::approximate_all(set, kernel, Method::dsph, key_point, &summary));
    EXPECT_EQ(summary.particles, 20);
    EXPECT_EQ(summary.interface, 4);  // particles 9, 10, 11, 12
    EXPECT_EQ(summary.fallback, 0);
    for (int i = 0; i < set.size(); ++i) {
      const int key = dsph::find_key_point(set, 1, i, key_point);
      const auto ref = dsph_test::reference_approximation(set, 1, kernel.h(), Method::dsph, i, key);
      EXPECT_TRUE(dsph_test::near_scaled(rows.back()[i].f, ref.f, 1e-12)) << i;
      EXPECT_TRUE(dsph_test::near_scaled(rows.back()[i].grad[0] * 0.12, ref.grad[0] * 0.12, 1e-12)) << i;
    }
  }
  const auto& nearest = rows[1];
  const auto& second = rows[2];
  const auto& self = rows[0];
  EXPECT_TRUE(equal_f_and_gradient(nearest[index_of(8)], self[index_of(8)]));
  EXPECT_TRUE(equal_f_and_gradient(second[index_of(8)], self[index_of(8)]));
  EXPECT_TRUE(equal_f_and_gradient(nearest[index_of(9)], self[index_of(9)]));
  EXPECT_TRUE(different_f_and_gradient(second[index_of(9)], self[index_of(9)]));
  EXPECT_TRUE(different_f_and_gradient(nearest[index_of(10)], self[index_of(10)]));
  EXPECT_TRUE(different_f_and_gradient(second[index_of(10)], self[index_of(10)]));
  EXPECT_TRUE(different_f_and_gradient(nearest[index_of(10)], second[index_of(10)]));
  // Away from the interface all rows are CSPM.
  const auto cspm = dsph::approximate_all(set, kernel, Method::cspm, KeyPoint::self);
  for (int particle : {1, 5, 8, 13, 16, 20})
    for (const auto& row : rows)
      EXPECT_TRUE(dsph_test::same_approximation(row[index_of(particle)], cspm[index_of(particle)], 1, 1e-14));
}

// The hand calculation of method.md at particle 10 with x_k = x_k1 (particle 11): the
// foreign terms of particle 11 cancel, and particle 12's survive with f_12 - f_11.
TEST_F(TableOne, Particle10NearestByHand)
{
  const int i = index_of(10);
  const double w0 = kernel.value(0.0), w1 = kernel.value(dx), w2 = kernel.value(2 * dx);
  const double d1 = kernel.derivative(dx), d2 = kernel.derivative(2 * dx);
  const auto f = [&](int particle) { return set.f[index_of(particle)]; };
  const double same_w = (w0 + w1 + w2) * dx;  // particles 10, 9, 8
  const double f_expected = ((f(10) * w0 + f(9) * w1 + f(8) * w2) + (f(12) - f(11)) * w2) * dx / same_w;
  // grad_i W_ij = dW/dr * sign(x_i - x_j); M(S) = sum V grad W (x_j - x_i).
  const double moment = dx * (d1 * (+1) * (-dx) + d2 * (+1) * (-2 * dx));
  const double dg_same = dx * ((f(9) - f(10)) * d1 * (+1) + (f(8) - f(10)) * d2 * (+1));
  const double dg_extra = dx * (f(12) - f(11)) * d2 * (-1);
  const Approximation got = dsph_at(kernel, set, i, KeyPoint::nearest);
  EXPECT_TRUE(dsph_test::near_scaled(got.f, f_expected, 1e-12));
  EXPECT_TRUE(dsph_test::near_scaled(got.grad[0], (dg_same + dg_extra) / moment, 1e-12));
}

// ---------------------------------------------------------------------------------------
// Degenerate neighbourhoods (method.md, "Degenerate neighbourhoods").

ParticleSet set_of(const std::vector<std::array<double, 5>>& rows)  // x, y, z, material, f
{
  ParticleSet set;
  for (const auto& r : rows) set.add(set.size() + 1, r[0], r[1], r[2], 0.25, static_cast<int>(r[3]), r[4]);
  return set;
}

TEST(Degenerate, IsolatedParticleKeepsItsSampleWithZeroGradient)
{
  for (int dim = 1; dim <= 3; ++dim) {
    const CubicSplineKernel kernel(dim, 1.0);
    const ParticleSet set = set_of({{0, 0, 0, 1, 3.5}, {10, 10, 10, 2, -1.0}});
    for (int i = 0; i < 2; ++i) {
      for (Method method : {Method::cspm, Method::dsph})
        for (KeyPoint key_point : kAllKeyPoints) {
          const Approximation a = method == Method::dsph ? dsph_at(kernel, set, i, key_point)
                                                         : dsph_test::approximate_brute(kernel, method, set, i);
          EXPECT_TRUE(a.fallback) << dim << " " << i;
          EXPECT_FALSE(a.interface);
          EXPECT_EQ(a.f, set.f[i]);
          EXPECT_EQ(a.grad, (std::array<double, 3>{0, 0, 0}));
        }
      const Approximation isph = dsph_test::approximate_brute(kernel, Method::isph, set, i);
      EXPECT_FALSE(isph.fallback);
      EXPECT_NEAR(isph.f, kernel.value(0.0) * 0.25 * set.f[i], 1e-15);
      EXPECT_EQ(isph.grad, (std::array<double, 3>{0, 0, 0}));
    }
  }
}

// A material-1 particle alone among material 2 (2D): S_i = {i} is too small, so DSPH falls
// back to CSPM over N_i and says so.
TEST(Degenerate, LoneParticleAmongForeignFallsBackToCspmOverAll)
{
  const CubicSplineKernel kernel(2, 1.0);
  ParticleSet set = set_of({{0.05, -0.02, 0, 1, 10.0}});
  for (int k = 0; k < 7; ++k) {
    const double angle = 0.9 * k, radius = 0.6 + 0.15 * k;
    set.add(set.size() + 1, radius * std::cos(angle), radius * std::sin(angle), 0, 0.25, 2, 1.0 + 0.3 * k);
  }
  const Approximation cspm = dsph_test::approximate_brute(kernel, Method::cspm, set, 0);
  ASSERT_FALSE(cspm.fallback);
  const auto ref = dsph_test::reference_approximation(set, 2, 1.0, Method::cspm, 0);
  EXPECT_TRUE(dsph_test::near_scaled(cspm.f, ref.f, 1e-12));
  for (KeyPoint key_point : kAllKeyPoints) {
    const Approximation d = dsph_at(kernel, set, 0, key_point);
    EXPECT_TRUE(d.interface);
    EXPECT_TRUE(d.fallback) << dsph::key_point_name(key_point);
    EXPECT_TRUE(dsph_test::near_scaled(d.f, cspm.f, 1e-14));
    for (int k = 0; k < 2; ++k) EXPECT_TRUE(dsph_test::near_scaled(d.grad[k], cspm.grad[k], 1e-14));
  }
  EXPECT_FALSE(dsph_test::approximate_brute(kernel, Method::isph, set, 0).fallback);
}

// S_i holds d particles (i and one more in 2D): still too few.
TEST(Degenerate, SameMaterialSetSmallerThanDimensionPlusOneFallsBack)
{
  const CubicSplineKernel kernel(2, 1.0);
  const ParticleSet set = set_of({{0, 0, 0, 1, 1.0},
                                  {0.5, 0.1, 0, 1, 2.0},
                                  {-0.4, 0.6, 0, 2, 3.0},
                                  {-0.3, -0.7, 0, 2, 4.0},
                                  {0.2, -0.9, 0, 2, 5.0}});
  const Approximation cspm = dsph_test::approximate_brute(kernel, Method::cspm, set, 0);
  ASSERT_FALSE(cspm.fallback);
  const Approximation d = dsph_test::approximate_brute(kernel, Method::dsph, set, 0);
  EXPECT_TRUE(d.fallback);
  EXPECT_TRUE(dsph_test::near_scaled(d.f, cspm.f, 1e-14));
  EXPECT_TRUE(dsph_test::near_scaled(d.grad[0], cspm.grad[0], 1e-14));
  EXPECT_TRUE(dsph_test::near_scaled(d.grad[1], cspm.grad[1], 1e-14));
}

// The same-material particles of i are collinear (M(S_i) has rank 1) while N_i is not.
TEST(Degenerate, CollinearSameMaterialSetFallsBackToCspmOverAll)
{
  const CubicSplineKernel kernel(2, 1.0);
  const ParticleSet set = set_of({{0, 0, 0, 1, 1.0},
                                  {0.5, 0.5, 0, 1, 2.0},
                                  {-0.4, -0.4, 0, 1, 3.0},
                                  {1.0, 1.0, 0, 1, 4.0},
                                  {-0.5, 0.6, 0, 2, 5.0},
                                  {0.6, -0.5, 0, 2, 6.0}});
  const Approximation cspm = dsph_test::approximate_brute(kernel, Method::cspm, set, 0);
  ASSERT_FALSE(cspm.fallback);
  for (KeyPoint key_point : kAllKeyPoints) {
    const Approximation d = dsph_at(kernel, set, 0, key_point);
    EXPECT_TRUE(d.fallback) << dsph::key_point_name(key_point);
    EXPECT_TRUE(all_finite(d));
    EXPECT_TRUE(dsph_test::near_scaled(d.f, cspm.f, 1e-14));
    EXPECT_TRUE(dsph_test::near_scaled(d.grad[0], cspm.grad[0], 1e-14));
    EXPECT_TRUE(dsph_test::near_scaled(d.grad[1], cspm.grad[1], 1e-14));
  }
}

// Everything on one line in 2D, or one plane in 3D, or nearly so: M(N_i) is singular for
// every particle, so CSPM and DSPH keep the samples; ISPH still sums.
TEST(Degenerate, CollinearOrCoplanarSetsFallBackWithoutNaN)
{
  struct Case {
    int dim;
    double off_line;  // displacement out of the line / plane
  };
  for (const Case c : {Case{2, 0.0}, Case{2, 1e-10}, Case{3, 0.0}, Case{3, 1e-10}}) {
    const CubicSplineKernel kernel(c.dim, 0.5);
    ParticleSet set;
    for (int k = 0; k < 8; ++k) {
      const double t = 0.3 * k;
      const double wobble = (k % 2 ? 1 : -1) * c.off_line;
      if (c.dim == 2)
        set.add(k + 1, t, 0.5 * t + wobble, 0.0, 0.1, k < 4 ? 1 : 2, 1.0 + t);
      else
        set.add(k + 1, t, (k % 3) * 0.2, 0.3 * t - 0.1 * (k % 3) + wobble, 0.1, k < 4 ? 1 : 2, 1.0 + t);
    }
    for (int i = 0; i < set.size(); ++i) {
      for (Method method : {Method::cspm, Method::dsph}) {
        const Approximation a = dsph_test::approximate_brute(kernel, method, set, i);
        EXPECT_TRUE(a.fallback) << c.dim << " " << c.off_line << " " << i;
        EXPECT_EQ(a.f, set.f[i]);
        EXPECT_EQ(a.grad, (std::array<double, 3>{0, 0, 0}));
      }
      const Approximation isph = dsph_test::approximate_brute(kernel, Method::isph, set, i);
      EXPECT_FALSE(isph.fallback);
      EXPECT_TRUE(all_finite(isph));
      EXPECT_GT(isph.f, 0.0);
    }
  }
}

// Zero volumes on the evaluated side make w(S_i) == 0.
TEST(Degenerate, ZeroSameMaterialWeightFallsBack)
{
  const CubicSplineKernel kernel(2, 1.0);
  ParticleSet set;
  set.add(1, 0, 0, 0, 0.0, 1, 1.0);
  set.add(2, 0.3, 0.2, 0, 0.0, 1, 2.0);
  set.add(3, -0.2, 0.4, 0, 0.0, 1, 3.0);
  set.add(4, 0.5, -0.5, 0, 0.3, 2, 4.0);
  set.add(5, -0.6, -0.3, 0, 0.3, 2, 5.0);
  set.add(6, 0.1, 0.8, 0, 0.3, 2, 6.0);
  const Approximation cspm = dsph_test::approximate_brute(kernel, Method::cspm, set, 0);
  ASSERT_FALSE(cspm.fallback);
  for (KeyPoint key_point : kAllKeyPoints) {
    const Approximation d = dsph_at(kernel, set, 0, key_point);
    EXPECT_TRUE(d.fallback);
    EXPECT_TRUE(all_finite(d));
    EXPECT_TRUE(dsph_test::near_scaled(d.f, cspm.f, 1e-14));
  }
}

// A particle duplicated at the same position adds weight but no gradient: no NaN, and the
// gradient of a linear field stays exact.
TEST(Degenerate, CoincidentParticlesGiveFiniteExactGradient)
{
  const double dx = 0.1;
  const CubicSplineKernel kernel(2, 1.3 * dx);
  auto points = dsph_test::jittered_lattice(2, 8, dx, 0.2, 8u);
  points.push_back(points[27]);
  points.push_back(points[27]);
  const ParticleSet set = dsph_test::make_set(
      points, dx * dx, [](const Position& p) { return p[0] < 0.35 ? 1 : 2; },
      [](const Position& p, int m) { return m == 1 ? 2 * p[0] - p[1] : 3 + p[1]; });
  for (int i = 0; i < set.size(); ++i)
    for (Method method : {Method::isph, Method::cspm, Method::dsph}) {
      const Approximation a = dsph_test::approximate_brute(kernel, method, set, i);
      EXPECT_TRUE(all_finite(a)) << i;
      if (method == Method::dsph && a.interface && !a.fallback) {
        const bool left = set.material[i] == 1;
        EXPECT_TRUE(dsph_test::near_scaled(a.grad[0], left ? 2.0 : 0.0, 1e-12)) << i;
        EXPECT_TRUE(dsph_test::near_scaled(a.grad[1], left ? -1.0 : 1.0, 1e-12)) << i;
      }
    }
}

// ---------------------------------------------------------------------------------------
// approximate()'s candidate list.

TEST(Approximate, CandidatesMayIncludeSelfAndFarParticles)
{
  const double dx = 0.1;
  const CubicSplineKernel kernel(2, 1.3 * dx);
  const auto points = dsph_test::jittered_lattice(2, 10, dx, 0.2, 21u);
  const ParticleSet set = dsph_test::make_set(
      points, dx * dx, [](const Position& p) { return p[1] < 0.44 ? 1 : 2; },
      [](const Position& p, int m) { return m == 1 ? p[0] * p[1] : 1 - p[0]; });
  for (int i = 0; i < set.size(); i += 7) {
    std::vector<int> inside;  // strictly within the support, i excluded
    for (int j = 0; j < set.size(); ++j)
      if (j != i && dsph::distance_squared(&set.x[3 * i], &set.x[3 * j], 2) < 4 * kernel.h() * kernel.h())
        inside.push_back(j);
    std::vector<int> with_self = inside;
    with_self.push_back(i);
    for (Method method : {Method::isph, Method::cspm, Method::dsph}) {
      const Approximation brute = dsph_test::approximate_brute(kernel, method, set, i);
      const Approximation a =
          dsph::approximate(kernel, method, set.view(), i, inside.data(), static_cast<int>(inside.size()));
      const Approximation b =
          dsph::approximate(kernel, method, set.view(), i, with_self.data(), static_cast<int>(with_self.size()));
      EXPECT_TRUE(dsph_test::same_approximation(a, brute, 2, 1e-13)) << i;
      EXPECT_TRUE(dsph_test::same_approximation(b, brute, 2, 1e-13)) << i;
    }
  }
}

// ---------------------------------------------------------------------------------------
// KeyPointSearch.

TEST(KeyPointSearch, EmptySearchHasNoKeyPoint)
{
  dsph::KeyPointSearch search;
  EXPECT_FALSE(search.has_nearest());
  EXPECT_FALSE(search.has_second());
  EXPECT_EQ(search.nearest(), -1);
  EXPECT_EQ(search.second_or_nearest(), -1);
  EXPECT_EQ(search.pick(KeyPoint::nearest), -1);
}

TEST(KeyPointSearch, TiesInDistanceGoToTheSmallerIdInAnyOrder)
{
  // index, rsq, id: three at the same distance with ids 9, 4, 6, one farther with id 1.
  const std::vector<std::tuple<int, double, std::int64_t>> offers = {
      {0, 2.0, 9}, {1, 2.0, 4}, {2, 2.0, 6}, {3, 3.0, 1}};
  std::vector<int> order = {0, 1, 2, 3};
  do {
    dsph::KeyPointSearch search;
    for (int k : order) search.offer(std::get<0>(offers[k]), std::get<1>(offers[k]), std::get<2>(offers[k]));
    EXPECT_EQ(search.nearest(), 1);
    EXPECT_EQ(search.second_or_nearest(), 2);
    EXPECT_EQ(search.pick(KeyPoint::nearest), 1);
    EXPECT_EQ(search.pick(KeyPoint::second), 2);
    EXPECT_DOUBLE_EQ(search.nearest_distance_squared(), 2.0);
    EXPECT_DOUBLE_EQ(search.second_distance_squared(), 2.0);
  } while (std::next_permutation(order.begin(), order.end()));
}

TEST(KeyPointSearch, PeriodicImagesKeepTheCloserOneAndSecondIsAnotherId)
{
  dsph::KeyPointSearch search;
  search.offer(0, 4.0, 10);
  search.offer(1, 1.0, 10);  // a closer image of id 10
  EXPECT_EQ(search.nearest(), 1);
  EXPECT_FALSE(search.has_second());
  EXPECT_EQ(search.second_or_nearest(), 1);
  search.offer(5, 9.0, 10);  // a farther image: ignored
  EXPECT_EQ(search.nearest(), 1);
  EXPECT_FALSE(search.has_second());
  search.offer(2, 2.0, 11);
  EXPECT_EQ(search.nearest(), 1);
  EXPECT_EQ(search.second_or_nearest(), 2);
  search.offer(6, 1.5, 10);  // an image of the nearest that is farther than it but nearer than second
  EXPECT_EQ(search.nearest(), 1);
  EXPECT_EQ(search.second_or_nearest(), 2);
  search.offer(3, 0.5, 11);  // a closer image of the second overtakes the nearest
  EXPECT_EQ(search.nearest(), 3);
  EXPECT_EQ(search.second_or_nearest(), 1);
  EXPECT_DOUBLE_EQ(search.nearest_distance_squared(), 0.5);
  EXPECT_DOUBLE_EQ(search.second_distance_squared(), 1.0);
  search.offer(4, 0.75, 11);  // farther image of the (new) nearest
  EXPECT_EQ(search.nearest(), 3);
  EXPECT_EQ(search.second_or_nearest(), 1);
  search.offer(7, 0.9, 12);  // a third id slots in as second
  EXPECT_EQ(search.nearest(), 3);
  EXPECT_EQ(search.second_or_nearest(), 7);
  search.offer(8, 0.2, 12);  // ... and then its closer image takes the lead
  EXPECT_EQ(search.nearest(), 8);
  EXPECT_EQ(search.second_or_nearest(), 3);
}

TEST(KeyPointSearch, SingleForeignParticleMakesSecondEqualNearest)
{
  dsph::KeyPointSearch search;
  search.offer(42, 3.0, 7);
  EXPECT_TRUE(search.has_nearest());
  EXPECT_FALSE(search.has_second());
  EXPECT_EQ(search.second_or_nearest(), search.nearest());
  EXPECT_EQ(search.pick(KeyPoint::second), 42);

  // The same through find_key_point and a set with one foreign particle.
  ParticleSet set = set_of({{0, 0, 0, 1, 1.0}, {0.3, 0, 0, 1, 2.0}, {0.6, 0, 0, 2, 3.0}, {-0.4, 0, 0, 1, 4.0}});
  for (int i : {0, 1, 3}) {
    EXPECT_EQ(dsph::find_key_point(set, 1, i, KeyPoint::nearest), 2);
    EXPECT_EQ(dsph::find_key_point(set, 1, i, KeyPoint::second), 2);
  }
  // Material 2's only foreign neighbours are material 1: its nearest is index 1.
  EXPECT_EQ(dsph::find_key_point(set, 1, 2, KeyPoint::nearest), 1);
  EXPECT_EQ(dsph::find_key_point(set, 1, 2, KeyPoint::second), 0);
}

// In a set holding periodic images (same id twice), find_key_point keeps the closer image
// and the second key point is a different particle.
TEST(KeyPointSearch, FindKeyPointWithPeriodicImagesAndTies)
{
  ParticleSet set;
  set.add(1, 0.0, 0, 0, 1, 1, 0.0);   // evaluated
  set.add(5, 3.0, 0, 0, 1, 2, 1.0);   // id 5 ...
  set.add(6, 2.0, 0, 0, 1, 2, 2.0);   // id 6
  set.add(5, -1.0, 0, 0, 1, 2, 1.0);  // ... and its closer image
  set.add(7, -3.0, 0, 0, 1, 2, 3.0);
  EXPECT_EQ(dsph::find_key_point(set, 1, 0, KeyPoint::nearest), 3);
  EXPECT_EQ(dsph::find_key_point(set, 1, 0, KeyPoint::second), 2);
  EXPECT_EQ(dsph::find_key_point(set, 1, 0, KeyPoint::self), -1);

  // Ties: ids 8 and 3 at the same distance (2D, different directions); id 3 wins although
  // it comes later in the set.
  ParticleSet ties;
  ties.add(1, 0.0, 0.0, 0, 1, 1, 0.0);
  ties.add(8, 0.0, 2.0, 0, 1, 2, 0.0);
  ties.add(3, 2.0, 0.0, 0, 1, 2, 0.0);
  ties.add(4, 0.0, -2.0, 0, 1, 2, 0.0);
  EXPECT_EQ(dsph::find_key_point(ties, 2, 0, KeyPoint::nearest), 2);
  EXPECT_EQ(dsph::find_key_point(ties, 2, 0, KeyPoint::second), 3);
  // Only the first dim coordinates count: in 1D ids 8 and 4 sit at distance 0 (id 4 wins
  // the tie) and id 3 at distance 2.
  EXPECT_EQ(dsph::find_key_point(ties, 1, 0, KeyPoint::nearest), 3);
  EXPECT_EQ(dsph::find_key_point(ties, 1, 0, KeyPoint::second), 1);
}

// ---------------------------------------------------------------------------------------
// Names.

TEST(Names, ParseAndNameRoundTrip)
{
  for (Method method : {Method::isph, Method::cspm, Method::dsph}) {
    Method parsed = Method::isph;
    ASSERT_TRUE(dsph::parse_method(dsph::method_name(method), parsed));
    EXPECT_EQ(parsed, method);
  }
  for (KeyPoint key_point : kAllKeyPoints) {
    KeyPoint parsed = KeyPoint::self;
    ASSERT_TRUE(dsph::parse_key_point(dsph::key_point_name(key_point), parsed));
    EXPECT_EQ(parsed, key_point);
  }
  Method method = Method::cspm;
  EXPECT_FALSE(dsph::parse_method("DSPH", method));
  EXPECT_FALSE(dsph::parse_method("", method));
  EXPECT_EQ(method, Method::cspm);
  KeyPoint key_point = KeyPoint::nearest;
  EXPECT_FALSE(dsph::parse_key_point("k2", key_point));
  EXPECT_EQ(key_point, KeyPoint::nearest);
}

}  // namespace
