// Table 1 of the seed paper under the set-up of examples/table1/details.md: ids 1..20 at
// x_i = i dx, V_j = dx, interface between 10 and 11, cubic spline with h = 1.5 dx,
// f = x^2 on the evaluated side and C - x^2 on the other, error = 100 (approx - exact)/exact.
// Locks the particle-8 row (contract and paper form), the equality pattern of
// docs/method.md for particles 8, 9, 10 and the three key points, and the 18 printed entries
// reproduced by the explicit form of src/dsph_liu1d.h.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "dsph_kernel.h"
#include "dsph_liu1d.h"
#include "dsph_operators.h"
#include "dsph_particle_set.h"

namespace {

using dsph::Approximation;
using dsph::CubicSplineKernel;
using dsph::KeyPoint;
using dsph::Method;
using dsph::ParticleSet;

struct Table1Setup {
  ParticleSet set;
  std::vector<double> dfdx;  // sampled exact derivative
  CubicSplineKernel kernel;

  Table1Setup(double dx, double foreign_constant) : kernel(1, 1.5 * dx)
  {
    for (int i = 1; i <= 20; ++i) {
      const double x = i * dx;
      const bool evaluated_side = i <= 10;
      set.add(i, x, 0.0, 0.0, dx, evaluated_side ? 1 : 2, evaluated_side ? x * x : foreign_constant - x * x);
      dfdx.push_back(evaluated_side ? 2.0 * x : -2.0 * x);
    }
  }
  // Paper particle numbers are 1-based; indices 0-based.
  static int index_of(int particle) { return particle - 1; }
  double error_f(const Approximation& a, int particle) const
  {
    const double exact = set.f[index_of(particle)];
    return 100.0 * (a.f - exact) / exact;
  }
  double error_dfdx(const Approximation& a, int particle) const
  {
    const double exact = dfdx[index_of(particle)];
    return 100.0 * (a.grad[0] - exact) / exact;
  }
};

// Equal to the printed entry when rounded to its number of decimals.
bool matches_printed(double value, const std::string& printed)
{
  const auto dot = printed.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(printed.size() - dot - 1);
  const double scale = std::pow(10.0, decimals);
  return std::round(value * scale) == std::round(std::stod(printed) * scale);
}

constexpr KeyPoint kKeyPoints[] = {KeyPoint::nearest, KeyPoint::second, KeyPoint::self};  // x_k1, x_k2, x_j

// Table 1 as printed: [key point][quantity f, dfdx][particle 8, 9, 10].
const char* const kPrinted[3][2][3] = {
    {{"1.1783", "-0.688", "-6.607"}, {"0", "-2.222", "-4"}},
    {{"1.1783", "0.2429", "-0.197"}, {"0", "-2.778", "-5"}},
    {{"1.1783", "-0.688", "-5.852"}, {"0", "-2.222", "-3.5"}},
};

bool same(const Approximation& a, const Approximation& b)
{
  return std::fabs(a.f - b.f) <= 1e-12 * std::fabs(a.f) &&
         std::fabs(a.grad[0] - b.grad[0]) <= 1e-12 * std::fabs(a.grad[0]);
}
bool differ(const Approximation& a, const Approximation& b)
{
  return std::fabs(a.f - b.f) > 1e-6 * std::fabs(a.f) || std::fabs(a.grad[0] - b.grad[0]) > 1e-6 * std::fabs(a.grad[0]);
}

TEST(Table1Paper, Particle8RowUnderTheContractForEveryKeyPoint)
{
  const Table1Setup s(1.0, 0.0);
  const auto cspm = dsph::approximate_all(s.set, s.kernel, Method::cspm, KeyPoint::self);
  for (KeyPoint kp : kKeyPoints) {
    const auto r = dsph::approximate_all(s.set, s.kernel, Method::dsph, kp);
    const Approximation& a = r[Table1Setup::index_of(8)];
    EXPECT_FALSE(a.interface) << dsph::key_point_name(kp);
    EXPECT_FALSE(a.fallback);
    EXPECT_TRUE(matches_printed(s.error_f(a, 8), "1.1783")) << s.error_f(a, 8);
    EXPECT_NEAR(s.error_f(a, 8), 1.1782787, 1e-7);
    EXPECT_TRUE(matches_printed(s.error_dfdx(a, 8), "0"));
    EXPECT_NEAR(s.error_dfdx(a, 8), 0.0, 1e-10);
    EXPECT_TRUE(same(a, cspm[Table1Setup::index_of(8)]));
  }
}

TEST(Table1Paper, Particle8RowIsIndependentOfSpacingAndForeignConstant)
{
  for (double dx : {1.0, 0.1, 0.003})
    for (double c : {0.0, 500.0}) {
      const Table1Setup s(dx, c);
      const auto r = dsph::approximate_all(s.set, s.kernel, Method::dsph, KeyPoint::self);
      EXPECT_NEAR(s.error_f(r[Table1Setup::index_of(8)], 8), 1.1782787, 1e-6) << dx;
      EXPECT_NEAR(s.error_dfdx(r[Table1Setup::index_of(8)], 8), 0.0, 1e-8) << dx;
    }
}

// docs/method.md: particle 8 sees no foreign particle (all three equal), particle 9 sees
// one (x_k1 == x_j, x_k2 differs), particle 10 sees two (all three differ).
TEST(Table1Paper, EqualityPatternOfTheContractForParticles8To10)
{
  const Table1Setup s(1.0, 0.0);
  std::vector<std::vector<Approximation>> r;
  for (KeyPoint kp : kKeyPoints) r.push_back(dsph::approximate_all(s.set, s.kernel, Method::dsph, kp));
  const int p8 = Table1Setup::index_of(8), p9 = Table1Setup::index_of(9), p10 = Table1Setup::index_of(10);
  const int k1 = 0, k2 = 1, xj = 2;
  EXPECT_TRUE(same(r[k1][p8], r[k2][p8]));
  EXPECT_TRUE(same(r[k1][p8], r[xj][p8]));
  EXPECT_TRUE(same(r[k1][p9], r[xj][p9]));
  EXPECT_TRUE(differ(r[k1][p9], r[k2][p9]));
  EXPECT_TRUE(differ(r[k1][p10], r[k2][p10]));
  EXPECT_TRUE(differ(r[k1][p10], r[xj][p10]));
  EXPECT_TRUE(differ(r[k2][p10], r[xj][p10]));
  for (int c = 0; c < 3; ++c) {
    EXPECT_TRUE(r[c][p9].interface);
    EXPECT_TRUE(r[c][p10].interface);
    EXPECT_FALSE(r[c][p9].fallback);
    EXPECT_FALSE(r[c][p10].fallback);
  }
  // The one-sided forms at particle 9 (the brief's known values, not the paper's).
  EXPECT_NEAR(s.error_f(r[xj][p9], 9), -0.711446, 1e-6);
  EXPECT_NEAR(s.error_dfdx(r[xj][p9], 9), -2.777778, 1e-6);
}

TEST(Table1Paper, KeyPointsOfParticles9And10)
{
  const Table1Setup s(1.0, 0.0);
  for (int particle : {9, 10}) {
    const int i = Table1Setup::index_of(particle);
    EXPECT_EQ(dsph::find_key_point(s.set, 1, i, KeyPoint::nearest), Table1Setup::index_of(11));
    EXPECT_EQ(dsph::find_key_point(s.set, 1, i, KeyPoint::second), Table1Setup::index_of(12));
  }
}

// The explicit Taylor-expansion form reproduces all 18 printed entries, for any spacing and
// any constant on the foreign side, with the same equality pattern.
TEST(Table1Paper, ExplicitFormReproducesEveryPrintedEntry)
{
  for (double dx : {1.0, 0.1})
    for (double c : {0.0, 500.0}) {
      const Table1Setup s(dx, c);
      std::vector<std::vector<Approximation>> r;
      for (int row = 0; row < 3; ++row) {
        r.push_back(dsph::approximate_all_liu1d_explicit(s.set, s.dfdx, s.kernel, kKeyPoints[row]));
        for (int col = 0; col < 3; ++col) {
          const int particle = 8 + col;
          const Approximation& a = r.back()[Table1Setup::index_of(particle)];
          EXPECT_FALSE(a.fallback);
          EXPECT_TRUE(matches_printed(s.error_f(a, particle), kPrinted[row][0][col]))
              << "dx " << dx << " C " << c << " row " << row << " particle " << particle << ": f "
              << s.error_f(a, particle) << " vs " << kPrinted[row][0][col];
          EXPECT_TRUE(matches_printed(s.error_dfdx(a, particle), kPrinted[row][1][col]))
              << "dx " << dx << " C " << c << " row " << row << " particle " << particle << ": dfdx "
              << s.error_dfdx(a, particle) << " vs " << kPrinted[row][1][col];
        }
      }
      const int p8 = Table1Setup::index_of(8), p9 = Table1Setup::index_of(9), p10 = Table1Setup::index_of(10);
      EXPECT_TRUE(same(r[0][p8], r[1][p8]) && same(r[0][p8], r[2][p8]));
      EXPECT_TRUE(same(r[0][p9], r[2][p9]) && differ(r[0][p9], r[1][p9]));
      EXPECT_TRUE(differ(r[0][p10], r[1][p10]) && differ(r[0][p10], r[2][p10]) && differ(r[1][p10], r[2][p10]));
    }
}

// Away from the interface the explicit form is CSPM over the support (D_i is empty).
TEST(Table1Paper, ExplicitFormIsCspmAwayFromTheInterface)
{
  const Table1Setup s(1.0, 0.0);
  const auto cspm = dsph::approximate_all(s.set, s.kernel, Method::cspm, KeyPoint::self);
  for (KeyPoint kp : kKeyPoints) {
    const auto liu = dsph::approximate_all_liu1d_explicit(s.set, s.dfdx, s.kernel, kp);
    int interface = 0;
    for (int i = 0; i < s.set.size(); ++i) {
      if (liu[i].interface) {
        ++interface;
        continue;
      }
      EXPECT_NEAR(liu[i].f, cspm[i].f, 1e-12 * std::fabs(cspm[i].f));
      EXPECT_NEAR(liu[i].grad[0], cspm[i].grad[0], 1e-12 * std::fabs(cspm[i].grad[0]) + 1e-12);
    }
    EXPECT_EQ(interface, 4);  // particles 9, 10, 11, 12
  }
}

}  // namespace
