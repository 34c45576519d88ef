// examples/penetration-criterion as a user runs it (lmp, mpirun -np 2), at its two ends: the
// rod of examples/penetration into steel bonded on a copy of the steel with the same
// impedance (F = 1) and with ten times it (F = 10), cspm, dsph and adaptive at 0.5 mm to
// 30 us.  With no jump cspm must give the one-material result, and at both factors
// adaptive must stay within 5 % of the better of cspm and dsph (the depth relative to the
// reference depth, the velocity relative to the impact speed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "lammps_test_support.h"
#include "lmp_run.h"
#include "penetration_run.h"
#include "test_files.h"

namespace {

struct Outcome {
  double depth = 0.0, velocity = 0.0;  // m (positive down), m/s (positive down)
};

Outcome run_case(const std::string& name, const std::string& mode, const std::string& lower, double density)
{
  const auto n = dsph_test::run_penetration(
      "in.penetration-2d", "lmp-penetration-criterion/" + name, "penetration criterion, " + name,
      "variable mode string " + mode +
          "\nvariable dx string 0.5e-3\nvariable t_end string 30e-6\nvariable dump_time string 1\n"
          "variable materials string penetration-criterion.dsph\nvariable lower string " +
          lower + "\nvariable lower_density string " + std::to_string(density) + "\n");
  if (n.empty()) return {};
  EXPECT_LT(std::fabs(n.at("energy_change")), 1e-10) << name;
  return {-n.at("tip"), -n.at("rod_velocity")};
}

// adaptive within 5 % of the better of cspm and dsph, in both quantities.
void expect_adaptive_follows(const std::map<std::string, Outcome>& r, const Outcome& reference, const char* what)
{
  const double v0 = 1000.0;
  const auto better = [&](auto get, double scale) {
    const double cspm = std::fabs(get(r.at("cspm")) - get(reference)) / scale;
    const double dsph = std::fabs(get(r.at("dsph")) - get(reference)) / scale;
    return get(r.at(cspm <= dsph ? "cspm" : "dsph"));
  };
  const auto depth = [](const Outcome& o) { return o.depth; };
  const auto velocity = [](const Outcome& o) { return o.velocity; };
  EXPECT_LT(std::fabs(r.at("adaptive").depth - better(depth, reference.depth)) / reference.depth, 0.05) << what;
  EXPECT_LT(std::fabs(r.at("adaptive").velocity - better(velocity, v0)) / v0, 0.05) << what;
}

}  // namespace

TEST(LmpPenetrationCriterion, AdaptiveFollowsBetterAtNoJumpAndTenfold)
{
  // No jump: the reference is the same run with one material.
  std::map<std::string, Outcome> x1;
  for (const std::string mode : {"cspm", "dsph", "adaptive"})
    x1[mode] = run_case("x1-" + mode, mode, "steel_x1", 7830.0);
  const Outcome single = run_case("x1-reference", "cspm", "steel_4340_epp", 7830.0);
  ASSERT_GT(single.depth, 0.0);
  // Not to round-off: between two materials the pair takes the product form (0.2 % and
  // 0.08 % measured).
  EXPECT_NEAR(x1.at("cspm").depth, single.depth, 5e-3 * single.depth);
  EXPECT_NEAR(x1.at("cspm").velocity, single.velocity, 5e-3 * single.velocity);
  expect_adaptive_follows(x1, single, "no jump");

  // Tenfold: the reference is the example's, the mean of cspm and dsph at 0.25 mm.
  std::map<std::string, Outcome> x10;
  for (const std::string mode : {"cspm", "dsph", "adaptive"})
    x10[mode] = run_case("x10-" + mode, mode, "steel_x10", 78300.0);
  expect_adaptive_follows(x10, Outcome{7.61e-3, 87.15}, "tenfold");
}
