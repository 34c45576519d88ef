// The cubic B-spline kernel: normalisation, vanishing gradient moment, smoothness at the
// knots, compact support, and argument checking (docs/method.md, "Notation").
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>

#include "dsph_kernel.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

double expected_norm(int dim, double h)
{
  if (dim == 1) return 2.0 / (3.0 * h);
  if (dim == 2) return 10.0 / (7.0 * kPi * h * h);
  return 1.0 / (kPi * h * h * h);
}

struct LatticeSums {
  double w = 0.0;                           // sum W dx^d
  std::array<double, 3> g = {0, 0, 0};      // sum grad W dx^d
  std::array<double, 3> first = {0, 0, 0};  // sum x W dx^d, should vanish too (symmetric kernel)
};

// Sums over the lattice {(k + offset) dx} around the origin, which is the evaluation point;
// the offsets keep the lattice from being symmetric about it.
LatticeSums lattice_sums(const dsph::CubicSplineKernel& kernel, double dx, const std::array<double, 3>& offset)
{
  const int dim = kernel.dim();
  const int reach = static_cast<int>(std::ceil(kernel.support() / dx)) + 1;
  const double cell = std::pow(dx, dim);
  LatticeSums sums;
  for (int a = -reach; a <= reach; ++a)
    for (int b = (dim > 1 ? -reach : 0); b <= (dim > 1 ? reach : 0); ++b)
      for (int c = (dim > 2 ? -reach : 0); c <= (dim > 2 ? reach : 0); ++c) {
        const int index[3] = {a, b, c};
        std::array<double, 3> xj = {0, 0, 0};
        double r2 = 0.0;
        for (int k = 0; k < dim; ++k) {
          xj[k] = (index[k] + offset[k]) * dx;
          r2 += xj[k] * xj[k];
        }
        const double r = std::sqrt(r2);
        sums.w += kernel.value(r) * cell;
        for (int k = 0; k < dim; ++k) {
          sums.first[k] += xj[k] * kernel.value(r) * cell;
          // grad_i W_ij with x_i = 0: dW/dr * (x_i - x_j) / r.
          if (r > 0.0) sums.g[k] += kernel.derivative(r) * (-xj[k]) / r * cell;
        }
      }
  return sums;
}

struct NormalisationCase {
  int dim;
  double h_over_dx;
  std::array<double, 3> offset;
  double value_tolerance;     // on |sum W dx^d - 1|
  double gradient_tolerance;  // on h |sum grad W dx^d| and |sum x W dx^d| / h
};

void PrintTo(const NormalisationCase& c, std::ostream* os)
{
  *os << c.dim << "D, h = " << c.h_over_dx << " dx, offset (" << c.offset[0] << ", " << c.offset[1] << ", "
      << c.offset[2] << ")";
}

class KernelNormalisation : public ::testing::TestWithParam<NormalisationCase> {};

TEST_P(KernelNormalisation, SumIsOneAndGradientSumIsZero)
{
  const NormalisationCase c = GetParam();
  const double dx = 0.01;
  const dsph::CubicSplineKernel kernel(c.dim, c.h_over_dx * dx);
  const LatticeSums sums = lattice_sums(kernel, dx, c.offset);
  EXPECT_NEAR(sums.w, 1.0, c.value_tolerance);
  // The gradient sum has units 1/length: compare it with 1/h.
  for (int k = 0; k < c.dim; ++k) {
    EXPECT_NEAR(sums.g[k] * kernel.h(), 0.0, c.gradient_tolerance) << "axis " << k;
    EXPECT_NEAR(sums.first[k] / kernel.h(), 0.0, c.gradient_tolerance) << "axis " << k;
  }
}

// The lattice sum of a radial kernel differs from its integral by aliasing terms that
// decay with h/dx; the gradient sum, a derivative, decays more slowly (about
// (dx/h)^3.5 in 2D).  In 1D the cubic B-spline with h an integer multiple of dx is an
// exact partition of unity for any offset, hence round-off tolerances there.  In 2D the
// gradient sum needs h ~ 20 dx to reach 1e-6; in 3D h ~ 10 dx.  h = 4 dx in 3D gives 1e-6
// on the value but only ~6e-5 on the gradient, so that case carries a looser bound.
INSTANTIATE_TEST_SUITE_P(Lattices, KernelNormalisation,
                         ::testing::Values(NormalisationCase{1, 1.0, {0.0, 0, 0}, 1e-13, 1e-13},
                                           NormalisationCase{1, 2.0, {0.37, 0, 0}, 1e-13, 1e-13},
                                           NormalisationCase{1, 3.0, {0.123, 0, 0}, 1e-13, 1e-13},
                                           NormalisationCase{1, 5.0, {0.5, 0, 0}, 1e-13, 1e-13},
                                           NormalisationCase{
                                               2, 8.0, {0.0, 0.0, 0}, 1e-6, 1e-12},  // symmetric: gradient cancels
                                           NormalisationCase{2, 20.0, {0.31, 0.17, 0}, 1e-8, 1e-6},
                                           NormalisationCase{2, 24.0, {0.5, 0.23, 0}, 1e-8, 1e-6},
                                           NormalisationCase{3, 4.0, {0.31, 0.17, 0.43}, 1e-6, 1e-4},
                                           NormalisationCase{3, 10.0, {0.31, 0.17, 0.43}, 1e-8, 1e-6},
                                           NormalisationCase{3, 12.0, {0.5, 0.11, 0.27}, 1e-8, 1e-6}),
                         // Named by dimension and h, e.g. 3d_h_10dx (each pair occurs once).
                         [](const ::testing::TestParamInfo<NormalisationCase>& info) {
                           return std::to_string(info.param.dim) + "d_h_" +
                                  std::to_string(static_cast<int>(info.param.h_over_dx)) + "dx";
                         });

// A coarse lattice must *not* pass at 1e-6: evidence that the lattice test can fail.
TEST(Kernel, CoarseLatticeSumDiffersFromOne)
{
  const dsph::CubicSplineKernel kernel(2, 0.7);
  const LatticeSums sums = lattice_sums(kernel, 1.0, {0.3, 0.1, 0.0});
  EXPECT_GT(std::fabs(sums.w - 1.0), 1e-4);
}

TEST(Kernel, ValuesAtOriginKnotsAndSupport)
{
  for (int dim = 1; dim <= 3; ++dim)
    for (double h : {0.1, 1.0, 2.5}) {
      const dsph::CubicSplineKernel kernel(dim, h);
      const double norm = expected_norm(dim, h);
      EXPECT_EQ(kernel.dim(), dim);
      EXPECT_DOUBLE_EQ(kernel.h(), h);
      EXPECT_DOUBLE_EQ(kernel.support(), 2.0 * h);
      EXPECT_NEAR(kernel.value(0.0), norm, 1e-14 * norm);
      EXPECT_EQ(kernel.derivative(0.0), 0.0);
      EXPECT_NEAR(kernel.value(h), 0.25 * norm, 1e-14 * norm);
      EXPECT_NEAR(kernel.derivative(h), -0.75 * norm / h, 1e-14 * norm / h);
      // Interior values from the formula of method.md.
      for (double q : {0.3, 0.8, 1.2, 1.9}) {
        const double expected =
            q < 1.0 ? norm * (1.0 - 1.5 * q * q + 0.75 * q * q * q) : norm * 0.25 * std::pow(2.0 - q, 3);
        EXPECT_NEAR(kernel.value(q * h), expected, 1e-14 * norm) << "q = " << q;
      }
      EXPECT_EQ(kernel.value(2.0 * h), 0.0);
      EXPECT_EQ(kernel.derivative(2.0 * h), 0.0);
      EXPECT_EQ(kernel.value(2.0 * h * (1.0 + 1e-12)), 0.0);
      EXPECT_EQ(kernel.value(3.0 * h), 0.0);
      EXPECT_EQ(kernel.derivative(3.0 * h), 0.0);
      EXPECT_EQ(kernel.value(1e6 * h), 0.0);
      EXPECT_GT(kernel.value(std::nextafter(2.0 * h, 0.0)), 0.0);
    }
}

TEST(Kernel, ValueAndDerivativeAreContinuousAtKnots)
{
  for (int dim = 1; dim <= 3; ++dim) {
    const double h = 0.7;
    const dsph::CubicSplineKernel kernel(dim, h);
    const double norm = expected_norm(dim, h);
    const double eps = 1e-9;
    for (double knot : {1.0, 2.0}) {
      const double below = knot * h * (1.0 - eps), above = knot * h * (1.0 + eps);
      // Both are Lipschitz: a jump would show as a difference far above eps * scale.
      EXPECT_NEAR(kernel.value(below), kernel.value(above), 10 * eps * norm) << "W at q = " << knot;
      EXPECT_NEAR(kernel.derivative(below), kernel.derivative(above), 10 * eps * norm / h) << "dW/dr at q = " << knot;
    }
  }
}

// The pair styles take both from one call: bitwise the separate ones, on both branches,
// at the knots and beyond the support.
TEST(Kernel, ValueAndDerivativeTogetherEqualTheSeparateCalls)
{
  for (int dim = 1; dim <= 3; ++dim) {
    const double h = 0.9;
    const dsph::CubicSplineKernel kernel(dim, h);
    for (double q : {0.0, 0.3, 0.999, 1.0, 1.5, 1.999, 2.0, 2.5}) {
      const double r = q * h;
      double w = -1.0, dw = -1.0;
      kernel.value_and_derivative(r, w, dw);
      EXPECT_EQ(w, kernel.value(r)) << "dim " << dim << " q " << q;
      EXPECT_EQ(dw, kernel.derivative(r)) << "dim " << dim << " q " << q;
    }
  }
}

TEST(Kernel, DerivativeMatchesFiniteDifferenceOfValue)
{
  for (int dim = 1; dim <= 3; ++dim) {
    const double h = 1.3;
    const dsph::CubicSplineKernel kernel(dim, h);
    const double norm = expected_norm(dim, h);
    const double step = 1e-5 * h;
    for (double q = 0.05; q < 2.0; q += 0.1) {
      const double r = q * h;
      const double central = (kernel.value(r + step) - kernel.value(r - step)) / (2.0 * step);
      EXPECT_NEAR(kernel.derivative(r), central, 1e-7 * norm / h) << "dim " << dim << " q " << q;
    }
  }
}

TEST(Kernel, ValueDecreasesMonotonicallyOverSupport)
{
  const dsph::CubicSplineKernel kernel(3, 1.0);
  double previous = kernel.value(0.0);
  for (double r = 0.01; r < 2.0; r += 0.01) {
    EXPECT_LT(kernel.value(r), previous);
    EXPECT_LT(kernel.derivative(r), 0.0);
    previous = kernel.value(r);
  }
}

TEST(Kernel, RejectsInvalidDimensionOrSmoothingLength)
{
  for (int dim : {0, -1, 4, 7}) EXPECT_THROW(dsph::CubicSplineKernel(dim, 1.0), std::invalid_argument) << dim;
  for (double h : {0.0, -1.0, -0.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                   -std::numeric_limits<double>::infinity()})
    EXPECT_THROW(dsph::CubicSplineKernel(2, h), std::invalid_argument) << h;
  EXPECT_NO_THROW(dsph::CubicSplineKernel(1, 1e-12));
  EXPECT_NO_THROW(dsph::CubicSplineKernel(3, 1e6));
}

}  // namespace
