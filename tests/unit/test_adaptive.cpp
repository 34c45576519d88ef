// Method::adaptive (docs/choices.md, "The adaptive method"): CSPM away from interfaces, at
// an interface one of CSPM and DSPH for the value and one for the gradient, the limits of
// its threshold, one decision for a whole velocity gradient, the sign of the sensitivity
// crossover of examples/sensitivity (DSPH worse than CSPM and ISPH when the jump has faded,
// better at |J| = 1), and the bound: adaptive's interface RMS error at most 1.10 times the
// better of CSPM and DSPH at every J of the sweep, in 1D, 2D and 3D.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <ostream>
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

constexpr double kBound = 1.10;
// Errors below this are round-off (fields of order one); both sides of a ratio are floored.
constexpr double kRoundOff = 1e-12;
constexpr double kRadius = 0.3;

// The jumps of examples/sensitivity: 0, +-1e-4 .. +-1 in 1-2-5 steps.
std::vector<double> sweep_jumps()
{
  std::vector<double> jumps = {0.0};
  for (double decade : {1e-4, 1e-3, 1e-2, 1e-1})
    for (double step : {1.0, 2.0, 5.0}) {
      jumps.push_back(step * decade);
      jumps.push_back(-step * decade);
    }
  jumps.push_back(1.0);
  jumps.push_back(-1.0);
  return jumps;
}

enum class Shape { planar, curved };
enum class Kind { linear, quadratic, pw_linear, pw_quadratic };

// A case of examples/sensitivity/sensitivity.py, same geometry and fields: the unit box,
// material 2 beyond x = 1/2 (planar) or inside the circle/sphere of radius 0.3 at the centre
// (curved); in 1D the Table 1 set-up (x_i = i dx, i = 1..20, h = 1.5 dx, interface between
// particles 10 and 11).  f = g + J on material 2.
struct Case {
  int dim;
  Shape shape;
  bool jittered;
  Kind kind;
  int n;  // particles per side
};

struct Sampled {
  ParticleSet set;
  std::vector<Position> grad;  // exact gradient
  std::vector<bool> inner;     // support inside the box
  CubicSplineKernel kernel{1, 1.0};
};

// x - 1/2 (planar) or R^2 - r^2 (curved): a polynomial that vanishes on the interface and is
// positive on material 2, and its gradient.
double level(const Case& c, const Position& p, Position& gradient)
{
  gradient = {0.0, 0.0, 0.0};
  if (c.shape == Shape::planar) {
    gradient[0] = 1.0;
    return p[0] - (c.dim == 1 ? 10.5 / 20.0 : 0.5);
  }
  double r2 = 0.0;
  for (int a = 0; a < c.dim; ++a) {
    r2 += (p[a] - 0.5) * (p[a] - 0.5);
    gradient[a] = -2.0 * (p[a] - 0.5);
  }
  return kRadius * kRadius - r2;
}

double field(const Case& c, const Position& p, int material, double jump, Position& grad)
{
  const double x = p[0], y = p[1], z = p[2];
  double g;
  const bool linear = c.kind == Kind::linear || c.kind == Kind::pw_linear;
  if (linear) {
    g = x + 0.5 * y - 0.3 * z;
    grad = {1.0, 0.5, -0.3};
  } else {
    g = x * x + 0.5 * x * y + 0.5 * y * y - 0.3 * z * z;
    grad = {2.0 * x + 0.5 * y, 0.5 * x + y, -0.6 * z};
  }
  if (material == 2 && c.kind == Kind::pw_linear) {
    // Another plane on material 2: a jump that varies along the interface.
    g = 0.5 - 0.5 * x + y + 0.2 * z;
    grad = {-0.5, 1.0, 0.2};
  } else if (material == 2 && c.kind == Kind::pw_quadratic) {
    // Continuous across the interface, with a change of slope: g + psi + 2 psi^2 (planar)
    // or g + 3 psi (curved), psi = level().
    Position dpsi;
    const double psi = level(c, p, dpsi);
    const double a = c.shape == Shape::planar ? 1.0 + 4.0 * psi : 3.0;
    g += c.shape == Shape::planar ? psi + 2.0 * psi * psi : 3.0 * psi;
    for (int k = 0; k < 3; ++k) grad[k] += a * dpsi[k];
  }
  for (int k = c.dim; k < 3; ++k) grad[k] = 0.0;
  return g + (material == 2 ? jump : 0.0);
}

Sampled sample(const Case& c, double jump)
{
  const double dx = 1.0 / c.n;
  const double h = (c.dim == 1 ? 1.5 : 1.3) * dx;
  const Position origin = c.dim == 1 ? Position{dx, 0.0, 0.0} : Position{0.5 * dx, 0.5 * dx, 0.5 * dx};
  const auto points = dsph_test::jittered_lattice(c.dim, c.n, dx, c.jittered ? 0.15 : 0.0, 20250204u, origin);
  const double lo = c.dim == 1 ? 0.5 * dx : 0.0, hi = c.dim == 1 ? (c.n + 0.5) * dx : 1.0;
  Sampled s;
  s.kernel = CubicSplineKernel(c.dim, h);
  for (const Position& p : points) {
    Position unused;
    const int material = level(c, p, unused) > 0.0 ? 2 : 1;
    Position grad;
    s.set.add(s.set.size() + 1, p[0], p[1], p[2], std::pow(dx, c.dim), material, field(c, p, material, jump, grad));
    s.grad.push_back(grad);
    bool inner = true;
    for (int a = 0; a < c.dim; ++a) inner = inner && p[a] - lo >= 2.0 * h && hi - p[a] >= 2.0 * h;
    s.inner.push_back(inner);
  }
  return s;
}

struct Errors {
  int count = 0;
  double f = 0.0;     // RMS over interface particles of f_approx - f_exact
  double grad = 0.0;  // and of |grad_approx - grad_exact|
};

Errors interface_errors(const Sampled& s, const std::vector<Approximation>& r)
{
  Errors e;
  for (int i = 0; i < s.set.size(); ++i) {
    if (!r[i].interface || !s.inner[i]) continue;
    ++e.count;
    e.f += (r[i].f - s.set.f[i]) * (r[i].f - s.set.f[i]);
    for (int a = 0; a < s.kernel.dim(); ++a) e.grad += (r[i].grad[a] - s.grad[i][a]) * (r[i].grad[a] - s.grad[i][a]);
  }
  e.f = std::sqrt(e.f / e.count);
  e.grad = std::sqrt(e.grad / e.count);
  return e;
}

Errors errors_of(const Case& c, double jump, Method method)
{
  const Sampled s = sample(c, jump);
  return interface_errors(s, dsph::approximate_all(s.set, s.kernel, method, KeyPoint::self));
}

double ratio(double adaptive, double cspm, double dsph)
{
  return std::max(adaptive, kRoundOff) / std::max(std::min(cspm, dsph), kRoundOff);
}

std::string describe(const Case& c)
{
  const char* kinds[] = {"linear", "quadratic", "pw-linear", "pw-quadratic"};
  return std::to_string(c.dim) + "d " + (c.shape == Shape::planar ? "planar " : "curved ") +
         (c.jittered ? "jittered " : "regular ") + kinds[static_cast<int>(c.kind)] + " n=" + std::to_string(c.n);
}

// The test's name, short enough for a ctest line: describe() without n (one n per dimension)
// and with the fields abbreviated, e.g. 3d_curved_jittered_pw_quad.
std::string test_name(const Case& c)
{
  const char* kinds[] = {"lin", "quad", "pw_lin", "pw_quad"};
  return std::to_string(c.dim) + "d_" + (c.shape == Shape::planar ? "planar_" : "curved_") +
         (c.jittered ? "jittered_" : "regular_") + kinds[static_cast<int>(c.kind)];
}

void PrintTo(const Case& c, std::ostream* out)
{
  *out << describe(c);
}

// ---------------------------------------------------------------------------------------

class AdaptiveBound : public ::testing::TestWithParam<Case> {};

// Best: the better of CSPM and DSPH, min(E_cspm, E_dsph), at every jump of the sweep.
TEST_P(AdaptiveBound, WithinTenPercentOfBest)
{
  const Case c = GetParam();
  double worst_f = 0.0, worst_grad = 0.0;
  for (double jump : sweep_jumps()) {
    const Errors cspm = errors_of(c, jump, Method::cspm);
    const Errors dsph = errors_of(c, jump, Method::dsph);
    const Errors adaptive = errors_of(c, jump, Method::adaptive);
    ASSERT_GT(adaptive.count, 0);
    const double rf = ratio(adaptive.f, cspm.f, dsph.f), rg = ratio(adaptive.grad, cspm.grad, dsph.grad);
    EXPECT_LE(rf, kBound) << describe(c) << " J=" << jump << ": f " << adaptive.f << " cspm " << cspm.f << " dsph "
                          << dsph.f;
    EXPECT_LE(rg, kBound) << describe(c) << " J=" << jump << ": grad " << adaptive.grad << " cspm " << cspm.grad
                          << " dsph " << dsph.grad;
    worst_f = std::max(worst_f, rf);
    worst_grad = std::max(worst_grad, rg);
  }
  RecordProperty("worst_f_ratio", std::to_string(worst_f));
  RecordProperty("worst_grad_ratio", std::to_string(worst_grad));
}

INSTANTIATE_TEST_SUITE_P(Sweep, AdaptiveBound,
                         ::testing::Values(Case{1, Shape::planar, false, Kind::linear, 20},
                                           Case{1, Shape::planar, false, Kind::quadratic, 20},
                                           Case{1, Shape::planar, false, Kind::pw_quadratic, 20},
                                           Case{2, Shape::planar, false, Kind::quadratic, 24},
                                           Case{2, Shape::curved, true, Kind::quadratic, 24},
                                           Case{2, Shape::curved, true, Kind::pw_linear, 24},
                                           Case{2, Shape::curved, false, Kind::pw_quadratic, 24},
                                           Case{3, Shape::planar, true, Kind::pw_quadratic, 12},
                                           Case{3, Shape::curved, false, Kind::quadratic, 12},
                                           Case{3, Shape::curved, true, Kind::pw_quadratic, 12}),
                         [](const ::testing::TestParamInfo<Case>& info) { return test_name(info.param); });

// The paper's observation, with its reason: once the jump has faded (J = 0) DSPH, which
// keeps only the same-material half of the stencil, is worse than CSPM and ISPH over the
// full stencil; with a jump of 1 it is far better.  1D Table 1 set-up and 2D planar, g
// quadratic (for a linear g both gradients are exact at J = 0).
TEST(AdaptiveSensitivity, DsphWorseThanCspmWithNoJumpBetterAtUnitJump)
{
  for (const Case& c :
       {Case{1, Shape::planar, false, Kind::quadratic, 20}, Case{2, Shape::planar, false, Kind::quadratic, 40},
        Case{2, Shape::curved, true, Kind::quadratic, 40}}) {
    const Errors cspm0 = errors_of(c, 0.0, Method::cspm), dsph0 = errors_of(c, 0.0, Method::dsph);
    EXPECT_GT(dsph0.f, 3.0 * cspm0.f) << describe(c);
    EXPECT_GT(dsph0.grad, 3.0 * cspm0.grad) << describe(c);
    for (double jump : {1.0, -1.0}) {
      const Errors cspm = errors_of(c, jump, Method::cspm), dsph = errors_of(c, jump, Method::dsph);
      EXPECT_LT(dsph.f, 0.2 * cspm.f) << describe(c) << " J=" << jump;
      EXPECT_LT(dsph.grad, 0.05 * cspm.grad) << describe(c) << " J=" << jump;
    }
  }
  // Against ISPH (the paper's comparison), on the Table 1 set-up.
  const Case table1{1, Shape::planar, false, Kind::quadratic, 20};
  EXPECT_GT(errors_of(table1, 0.0, Method::dsph).f, 3.0 * errors_of(table1, 0.0, Method::isph).f);
  EXPECT_LT(errors_of(table1, 1.0, Method::dsph).f, 0.2 * errors_of(table1, 1.0, Method::isph).f);
}

// Where the crossover lies: for the value at |J| ~ h |grad g| (a jump that outweighs the
// one-sided stencil's first-order error), for the gradient at |J| ~ h^2 |g''|.  Locks the
// 1D Table 1 numbers of examples/sensitivity (crossover.md) to a factor of 1.5.
TEST(AdaptiveSensitivity, CrossoverOfValueAndGradientOnTheTable1SetUp)
{
  const Case c{1, Shape::planar, false, Kind::quadratic, 20};
  const auto dsph_better = [&](double jump, bool gradient) {
    const Errors cspm = errors_of(c, jump, Method::cspm), dsph = errors_of(c, jump, Method::dsph);
    return gradient ? dsph.grad < cspm.grad : dsph.f < cspm.f;
  };
  for (double sign : {1.0, -1.0}) {
    EXPECT_FALSE(dsph_better(sign * 0.082 / 1.5, false));
    EXPECT_TRUE(dsph_better(sign * 0.082 * 1.5, false));
    EXPECT_FALSE(dsph_better(sign * 0.009 / 1.5, true));
    EXPECT_TRUE(dsph_better(sign * 0.009 * 1.5, true));
  }
}

// Non-interface particles: adaptive is CSPM, bit for bit; interface particles: the value is
// CSPM's or DSPH's, and so is the whole gradient; the flags are DSPH's.
TEST(Adaptive, IsCspmAwayFromInterfacesAndCspmOrDsphPerQuantityAtThem)
{
  for (const Case& c :
       {Case{2, Shape::curved, true, Kind::pw_quadratic, 24}, Case{3, Shape::curved, true, Kind::quadratic, 10}}) {
    for (double jump : {0.0, 0.003, 1.0}) {
      const Sampled s = sample(c, jump);
      const auto adaptive = dsph::approximate_all(s.set, s.kernel, Method::adaptive, KeyPoint::self);
      const auto cspm = dsph::approximate_all(s.set, s.kernel, Method::cspm, KeyPoint::self);
      const auto dsph = dsph::approximate_all(s.set, s.kernel, Method::dsph, KeyPoint::self);
      int interface = 0, value_from_dsph = 0, grad_from_dsph = 0;
      for (int i = 0; i < s.set.size(); ++i) {
        EXPECT_EQ(adaptive[i].interface, dsph[i].interface) << i;
        EXPECT_EQ(adaptive[i].fallback, dsph[i].fallback) << i;
        const auto same_grad = [&](const Approximation& other) {
          for (int a = 0; a < 3; ++a)
            if (adaptive[i].grad[a] != other.grad[a]) return false;
          return true;
        };
        if (!adaptive[i].interface) {
          EXPECT_EQ(adaptive[i].f, cspm[i].f) << i;
          EXPECT_TRUE(same_grad(cspm[i])) << i;
          continue;
        }
        EXPECT_TRUE(adaptive[i].f == cspm[i].f || adaptive[i].f == dsph[i].f) << i;
        EXPECT_TRUE(same_grad(cspm[i]) || same_grad(dsph[i])) << i;
        if (!s.inner[i]) continue;  // the counts below are for full supports
        ++interface;
        value_from_dsph += adaptive[i].f == dsph[i].f && adaptive[i].f != cspm[i].f;
        grad_from_dsph += same_grad(dsph[i]) && !same_grad(cspm[i]);
      }
      ASSERT_GT(interface, 40) << describe(c);
      if (jump == 1.0) {
        // A unit jump: DSPH nearly everywhere at the interface.
        EXPECT_GT(value_from_dsph, interface * 8 / 10) << describe(c);
        EXPECT_GT(grad_from_dsph, interface * 9 / 10) << describe(c);
      }
      if (jump == 0.0 && c.kind == Kind::quadratic) {
        // A smooth field: CSPM's gradient nearly everywhere.
        EXPECT_LT(grad_from_dsph, interface / 10) << describe(c);
      }
    }
  }
}

// The threshold's limits: a tiny one takes DSPH at every interface particle, a huge one
// CSPM; the default is 1.
TEST(Adaptive, ThresholdLimitsAreDsphAndCspm)
{
  EXPECT_EQ(dsph::kDefaultJumpThreshold, 1.0);
  const Case c{2, Shape::curved, true, Kind::pw_quadratic, 24};
  const Sampled s = sample(c, 0.01);
  const auto cspm = dsph::approximate_all(s.set, s.kernel, Method::cspm, KeyPoint::self);
  const auto dsph = dsph::approximate_all(s.set, s.kernel, Method::dsph, KeyPoint::self);
  const auto low = dsph::approximate_all(s.set, s.kernel, Method::adaptive, KeyPoint::self, nullptr, 1e-12);
  const auto high = dsph::approximate_all(s.set, s.kernel, Method::adaptive, KeyPoint::self, nullptr, 1e12);
  const auto by_default = dsph::approximate_all(s.set, s.kernel, Method::adaptive, KeyPoint::self);
  const auto one = dsph::approximate_all(s.set, s.kernel, Method::adaptive, KeyPoint::self, nullptr, 1.0);
  for (int i = 0; i < s.set.size(); ++i) {
    EXPECT_TRUE(dsph_test::same_approximation(low[i], dsph[i], 2, 0.0)) << i;
    EXPECT_TRUE(dsph_test::same_approximation(high[i], cspm[i], 2, 0.0)) << i;
    EXPECT_TRUE(dsph_test::same_approximation(by_default[i], one[i], 2, 0.0)) << i;
  }
  EXPECT_TRUE(dsph::is_valid_jump_threshold(0.5));
  for (double bad : {0.0, -1.0, static_cast<double>(INFINITY), static_cast<double>(NAN)})
    EXPECT_FALSE(dsph::is_valid_jump_threshold(bad)) << bad;
}

// A velocity gradient: one decision for the whole of L.  Component x jumps across the
// interface, component y is smooth; L is CSPM's or DSPH's as a whole, and with a unit jump
// in v_x it is DSPH's at (nearly) every interface particle.
TEST(Adaptive, VelocityGradientTakesOneDecisionForTheWholeMatrix)
{
  const Case c{2, Shape::curved, true, Kind::quadratic, 24};
  const Sampled s = sample(c, 0.0);
  std::vector<double> velocity(3 * s.set.size());
  for (int i = 0; i < s.set.size(); ++i) {
    const double x = s.set.x[3 * i], y = s.set.x[3 * i + 1];
    velocity[3 * i] = x * y + (s.set.material[i] == 2 ? 1.0 : 0.0);
    velocity[3 * i + 1] = x * x - y;
    velocity[3 * i + 2] = 0.0;
  }
  const std::vector<int> candidates = dsph_test::all_indices(s.set);
  const int n = static_cast<int>(candidates.size());
  int interface = 0, from_dsph = 0;
  for (int i = 0; i < s.set.size(); ++i) {
    const auto a = dsph::approximate_velocity_gradient(s.kernel, Method::adaptive, s.set.view(), velocity.data(), i,
                                                       candidates.data(), n);
    const auto cspm = dsph::approximate_velocity_gradient(s.kernel, Method::cspm, s.set.view(), velocity.data(), i,
                                                          candidates.data(), n);
    const auto dsph = dsph::approximate_velocity_gradient(s.kernel, Method::dsph, s.set.view(), velocity.data(), i,
                                                          candidates.data(), n);
    const auto same = [&](const dsph::VelocityGradient& other) {
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k)
          if (a.L[r][k] != other.L[r][k]) return false;
      return true;
    };
    EXPECT_EQ(a.interface, dsph.interface);
    if (!a.interface) {
      EXPECT_TRUE(same(cspm)) << i;
      continue;
    }
    ++interface;
    EXPECT_TRUE(same(cspm) || same(dsph)) << i;
    from_dsph += same(dsph) && !same(cspm);
  }
  ASSERT_GT(interface, 50);
  EXPECT_GT(from_dsph, interface * 9 / 10);
}

}  // namespace
