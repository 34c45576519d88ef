// dsph-approx --method adaptive [--jump-threshold T]: the tool gives the core's numbers to
// the last digit, passes the threshold through, lists the method in --help, and refuses
// bad thresholds and options that do not apply, with one clear line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "approx_tool_run.h"
#include "dsph_kernel.h"
#include "dsph_operators.h"
#include "dsph_particle_set.h"
#include "test_files.h"

namespace {

namespace fs = std::filesystem;
using dsph::Approximation;
using dsph::KeyPoint;
using dsph::Method;
using dsph::ParticleSet;
using dsph_test::run_approx_tool;

constexpr double kSpacing = 0.05;
const char* const kSmoothingLength = "0.065";  // 1.3 spacings

// A jittered 2D lattice with a circular inclusion and f = quadratic + small jump, so that
// adaptive picks CSPM at some interface particles and DSPH at others.
ParticleSet make_particles(double jump)
{
  ParticleSet set;
  int k = 0;
  for (int row = 0; row < 20; ++row)
    for (int column = 0; column < 20; ++column, ++k) {
      const double x = (column + 0.5) * kSpacing + 0.006 * std::sin(1.7 * k);
      const double y = (row + 0.5) * kSpacing + 0.006 * std::cos(2.3 * k);
      const int material = (x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5) < 0.09 ? 2 : 1;
      const double f = x * x + 0.5 * x * y + 0.5 * y * y + (material == 2 ? jump : 0.0);
      set.add(3 * k + 1, x, y, 0.0, kSpacing * kSpacing, material, f);
    }
  return set;
}

void write_particles(const fs::path& path, const ParticleSet& set)
{
  std::string text = "id,x,y,z,volume,material,f\n";
  for (int i = 0; i < set.size(); ++i) {
    char row[256];
    std::snprintf(row, sizeof row, "%lld,%.17g,%.17g,0,%.17g,%d,%.17g\n", static_cast<long long>(set.id[i]),
                  set.x[3 * i], set.x[3 * i + 1], set.volume[i], set.material[i], set.f[i]);
    text += row;
  }
  dsph_test::write_text(path, text);
}

std::vector<std::string> arguments(const fs::path& dir, const std::vector<std::string>& extra)
{
  std::vector<std::string> args = {"--particles", (dir / "in.csv").string(), "--dim", "2",
                                   "--h",         kSmoothingLength,          "--out", (dir / "out.csv").string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// The tool's rows equal the core's results, every number to 17 significant digits.
void expect_rows_equal(const std::vector<std::vector<double>>& rows, const std::vector<Approximation>& expected)
{
  ASSERT_EQ(rows.size(), expected.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 7u);
    EXPECT_EQ(rows[i][1], expected[i].interface ? 1.0 : 0.0) << i;
    EXPECT_EQ(rows[i][2], expected[i].fallback ? 1.0 : 0.0) << i;
    EXPECT_EQ(rows[i][3], expected[i].f) << i;
    for (int a = 0; a < 3; ++a) EXPECT_EQ(rows[i][4 + a], expected[i].grad[a]) << i << " " << a;
  }
}

int count_differences(const std::vector<Approximation>& a, const std::vector<Approximation>& b)
{
  int n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += a[i].f != b[i].f || a[i].grad != b[i].grad;
  return n;
}

TEST(ApproxAdaptiveCli, MatchesTheCoreWithDefaultAndGivenThreshold)
{
  const fs::path dir = dsph_test::fresh_work_dir("approx-adaptive");
  const ParticleSet set = make_particles(0.02);
  write_particles(dir / "in.csv", set);
  const dsph::CubicSplineKernel kernel(2, std::stod(kSmoothingLength));
  const auto cspm = dsph::approximate_all(set, kernel, Method::cspm, KeyPoint::self);
  const auto dsph = dsph::approximate_all(set, kernel, Method::dsph, KeyPoint::self);
  for (const char* threshold : {"", "1", "0.25", "4"}) {
    std::vector<std::string> extra = {"--method", "adaptive"};
    if (*threshold) extra.insert(extra.end(), {"--jump-threshold", threshold});
    const dsph_test::ToolRun run = run_approx_tool(arguments(dir, extra), dir);
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(run.err, "");
    const double t = *threshold ? std::stod(threshold) : dsph::kDefaultJumpThreshold;
    char first_line[128];
    std::snprintf(first_line, sizeof first_line, "method=adaptive jump_threshold=%.17g dim=2", t);
    EXPECT_EQ(run.out.rfind(first_line, 0), 0u) << run.out;
    dsph::Summary summary;
    const auto expected = dsph::approximate_all(set, kernel, Method::adaptive, KeyPoint::self, &summary, t);
    expect_rows_equal(dsph_test::read_approx_output(dir / "out.csv"), expected);
    EXPECT_NE(run.out.find("particles=400 interface=" + std::to_string(summary.interface) + " fallback=0"),
              std::string::npos)
        << run.out;
    // The set tells the thresholds apart: adaptive is neither CSPM nor DSPH everywhere.
    EXPECT_GT(count_differences(expected, cspm), 10) << threshold;
    EXPECT_GT(count_differences(expected, dsph), 10) << threshold;
  }
  const auto low = dsph::approximate_all(set, kernel, Method::adaptive, KeyPoint::self, nullptr, 0.25);
  const auto high = dsph::approximate_all(set, kernel, Method::adaptive, KeyPoint::self, nullptr, 4.0);
  EXPECT_GT(count_differences(low, high), 0);
}

TEST(ApproxAdaptiveCli, HelpListsTheMethodsAndTheThreshold)
{
  const fs::path dir = dsph_test::fresh_work_dir("approx-adaptive");
  const dsph_test::ToolRun run = run_approx_tool({"--help"}, dir);
  EXPECT_EQ(run.status, 0);
  for (const char* word : {"isph|cspm|dsph|adaptive|liu1d", "--jump-threshold", "adaptive", "liu1d", "dfdx"})
    EXPECT_NE(run.out.find(word), std::string::npos) << word;
}

struct Refusal {
  const char* name;
  std::vector<std::string> extra;
  std::string error;
};

class AdaptiveCliRefuses : public ::testing::TestWithParam<Refusal> {};

TEST_P(AdaptiveCliRefuses, OneLineAndStatusTwo)
{
  const fs::path dir = dsph_test::fresh_work_dir("approx-adaptive");
  write_particles(dir / "in.csv", make_particles(1.0));
  const dsph_test::ToolRun run = run_approx_tool(arguments(dir, GetParam().extra), dir);
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "dsph approx: " + GetParam().error + "\n");
  EXPECT_EQ(run.out, "");
  EXPECT_FALSE(fs::exists(dir / "out.csv"));
}

Refusal bad_threshold(const char* name, const char* value)
{
  return {name,
          {"--method", "adaptive", "--jump-threshold", value},
          std::string("--jump-threshold must be a positive finite number, got '") + value + "'"};
}

INSTANTIATE_TEST_SUITE_P(
    Errors, AdaptiveCliRefuses,
    ::testing::Values(bad_threshold("Zero", "0"), bad_threshold("Negative", "-1"), bad_threshold("Infinite", "inf"),
                      bad_threshold("NaN", "nan"), bad_threshold("Word", "high"), bad_threshold("Trailing", "1x"),
                      Refusal{"ThresholdWithDsph",
                              {"--method", "dsph", "--jump-threshold", "1"},
                              "--jump-threshold applies to --method adaptive only, got --method dsph"},
                      Refusal{"ThresholdWithCspm",
                              {"--method", "cspm", "--jump-threshold", "1"},
                              "--jump-threshold applies to --method adaptive only, got --method cspm"},
                      Refusal{"KeyPointWithAdaptive",
                              {"--method", "adaptive", "--xk", "nearest"},
                              "--xk nearest does not apply to --method adaptive, which uses x_k = x_j (self)"},
                      Refusal{"MissingThresholdValue",
                              {"--method", "adaptive", "--jump-threshold"},
                              "option --jump-threshold needs a value"},
                      Refusal{"UnknownMethodListsAllowed",
                              {"--method", "adaptve"},
                              "unknown method 'adaptve' (expected isph, cspm, dsph, adaptive or liu1d)"}),
    [](const ::testing::TestParamInfo<Refusal>& info) { return std::string(info.param.name); });

}  // namespace
