// The operator sums gathered pair by pair (add_pair over each pair once, for both
// particles: what pair dsph does over its half list) end in the same operator as
// approximate() over each particle's candidates, for every method and for every reduced
// selection of sums that a pass uses.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "dsph_operator_sums.h"
#include "test_support.h"

namespace {

using dsph::Method;

// Two materials split by a tilted plane, jittered particles, a field with a jump and a kink.
template <int D>
dsph::ParticleSet two_material_set()
{
  const double dx = 1.0;
  const auto points = dsph_test::jittered_lattice(D, D == 2 ? 12 : 6, dx, 0.2, 7u);
  const auto material_of = [](const dsph_test::Position& p) { return p[0] + 0.3 * p[1] > 5.1 ? 1 : 0; };
  const auto field = [](const dsph_test::Position& p, int m) {
    return m == 0 ? 1.0 + 0.5 * p[0] - 0.2 * p[1] + 0.1 * p[2] : 4.0 - 1.5 * p[0] + 0.7 * p[1];
  };
  return dsph_test::make_set(points, std::pow(dx, D), material_of, field);
}

template <int D>
void expect_pair_sums_equal_the_operator()
{
  const dsph::CubicSplineKernel kernel(D, 1.3);
  const dsph::ParticleSet set = two_material_set<D>();
  const auto all = dsph_test::pair_sums<D, 1, dsph::kAllSums>(kernel, set);
  const auto value = dsph_test::pair_sums<D, 1, dsph::kCorrectedValueSums>(kernel, set);
  const auto gradient = dsph_test::pair_sums<D, 1, dsph::kCorrectedGradientSums>(kernel, set);
  const auto isph_value = dsph_test::pair_sums<D, 1, dsph::kValueSums>(kernel, set);
  const auto isph_gradient = dsph_test::pair_sums<D, 1, dsph::kIsphSums>(kernel, set);
  int interfaces = 0;
  for (Method method : {Method::isph, Method::cspm, Method::dsph}) {
    for (int i = 0; i < set.size(); ++i) {
      const Eigen::Matrix<double, 1, 1> fi = Eigen::Matrix<double, 1, 1>::Constant(set.f[i]);
      const dsph::Approximation expected = dsph_test::approximate_brute(kernel, method, set, i);
      const auto from_all = all[i].finish(method, fi);
      const auto from_value = method == Method::isph ? isph_value[i].finish(method, fi) : value[i].finish(method, fi);
      const auto from_gradient =
          method == Method::isph ? isph_gradient[i].finish(method, fi) : gradient[i].finish(method, fi);
      const double scale = 1.0 + std::fabs(expected.f);
      EXPECT_NEAR(from_all.f(0), expected.f, 1e-13 * scale) << dsph::method_name(method) << " particle " << i;
      EXPECT_NEAR(from_value.f(0), expected.f, 1e-13 * scale) << dsph::method_name(method) << " particle " << i;
      for (int a = 0; a < D; ++a) {
        const double gscale = 1.0 + std::fabs(expected.grad[a]);
        EXPECT_NEAR(from_all.grad(a, 0), expected.grad[a], 1e-12 * gscale) << dsph::method_name(method) << " " << i;
        EXPECT_NEAR(from_gradient.grad(a, 0), expected.grad[a], 1e-12 * gscale)
            << dsph::method_name(method) << " " << i;
      }
      EXPECT_EQ(from_all.interface, expected.interface) << i;
      EXPECT_EQ(from_gradient.interface, expected.interface) << i;
      EXPECT_EQ(from_all.fallback, expected.fallback) << i;
      EXPECT_EQ(from_value.fallback, expected.fallback) << i;
      interfaces += expected.interface;
    }
  }
  EXPECT_GT(interfaces, 3 * (D == 2 ? 10 : 30));  // the interface is crossed by many supports
}

TEST(OperatorSums, PairByPairEqualsTheOperatorPerParticle2D)
{
  expect_pair_sums_equal_the_operator<2>();
}

TEST(OperatorSums, PairByPairEqualsTheOperatorPerParticle3D)
{
  expect_pair_sums_equal_the_operator<3>();
}

}  // namespace
