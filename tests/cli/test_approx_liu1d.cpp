// dsph-approx --method liu1d: Liu's explicit 1D DSPH form (src/dsph_liu1d.h) as a tool
// option.  On the Table 1 set-up of examples/table1 it reproduces the 18 printed entries of
// the paper's Table 1 and equals the core's approximate_all_liu1d_explicit to the last digit;
// it needs --dim 1 and a dfdx column, and says so otherwise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "approx_tool_run.h"
#include "dsph_kernel.h"
#include "dsph_liu1d.h"
#include "dsph_particle_set.h"
#include "dsph_particles_csv.h"
#include "test_files.h"

namespace {

namespace fs = std::filesystem;
using dsph::KeyPoint;
using dsph_test::run_approx_tool;

// ids 1..20 at x_i = i dx, V = dx, material 1 for 1..10, f = x^2 there and C - x^2 beyond,
// dfdx the exact derivative (examples/table1/details.md).
std::string table1_csv(double dx, double c, bool with_dfdx)
{
  std::string text = with_dfdx ? "id,x,y,z,volume,material,f,dfdx\n" : "id,x,y,z,volume,material,f\n";
  for (int i = 1; i <= 20; ++i) {
    const double x = i * dx;
    const bool side1 = i <= 10;
    char row[256];
    std::snprintf(row, sizeof row, "%d,%.17g,0,0,%.17g,%d,%.17g", i, x, dx, side1 ? 1 : 2, side1 ? x * x : c - x * x);
    text += row;
    if (with_dfdx) {
      std::snprintf(row, sizeof row, ",%.17g", side1 ? 2.0 * x : -2.0 * x);
      text += row;
    }
    text += "\n";
  }
  return text;
}

bool matches_printed(double value, const std::string& printed)
{
  const auto dot = printed.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(printed.size() - dot - 1);
  const double scale = std::pow(10.0, decimals);
  return std::round(value * scale) == std::round(std::stod(printed) * scale);
}

// Table 1 as printed: [x_k1, x_k2, x_j][f, dfdx][particle 8, 9, 10].
const char* const kPrinted[3][2][3] = {
    {{"1.1783", "-0.688", "-6.607"}, {"0", "-2.222", "-4"}},
    {{"1.1783", "0.2429", "-0.197"}, {"0", "-2.778", "-5"}},
    {{"1.1783", "-0.688", "-5.852"}, {"0", "-2.222", "-3.5"}},
};
const char* const kKeyPointWords[3] = {"nearest", "second", "self"};
constexpr KeyPoint kKeyPoints[3] = {KeyPoint::nearest, KeyPoint::second, KeyPoint::self};

TEST(ApproxLiu1dCli, ReproducesTheEighteenPrintedEntriesOfTable1)
{
  const fs::path dir = dsph_test::fresh_work_dir("approx-liu1d");
  for (double dx : {1.0, 0.05}) {
    dsph_test::write_text(dir / "in.csv", table1_csv(dx, 500.0, true));
    const dsph::ParticleSet set = dsph::read_particles_csv((dir / "in.csv").string());
    ASSERT_EQ(set.dfdx.size(), 20u);
    char h[64];
    std::snprintf(h, sizeof h, "%.17g", 1.5 * dx);
    for (int row = 0; row < 3; ++row) {
      const dsph_test::ToolRun run =
          run_approx_tool({"--particles", (dir / "in.csv").string(), "--dim", "1", "--h", h, "--method", "liu1d",
                           "--xk", kKeyPointWords[row], "--out", (dir / "out.csv").string()},
                          dir);
      ASSERT_EQ(run.status, 0) << run.err;
      EXPECT_EQ(run.out.rfind(std::string("method=liu1d xk=") + kKeyPointWords[row] + " dim=1", 0), 0u) << run.out;
      EXPECT_NE(run.out.find("particles=20 interface=4 fallback=0"), std::string::npos) << run.out;
      const auto rows = dsph_test::read_approx_output(dir / "out.csv");
      const auto expected =
          dsph::approximate_all_liu1d_explicit(set, set.dfdx, dsph::CubicSplineKernel(1, 1.5 * dx), kKeyPoints[row]);
      ASSERT_EQ(rows.size(), 20u);
      for (int i = 0; i < 20; ++i) {
        EXPECT_EQ(rows[i][3], expected[i].f) << i;
        EXPECT_EQ(rows[i][4], expected[i].grad[0]) << i;
      }
      for (int col = 0; col < 3; ++col) {
        const int i = 7 + col;  // particles 8, 9, 10
        const double x = (i + 1) * dx;
        const double error_f = 100.0 * (rows[i][3] - x * x) / (x * x);
        const double error_dfdx = 100.0 * (rows[i][4] - 2.0 * x) / (2.0 * x);
        EXPECT_TRUE(matches_printed(error_f, kPrinted[row][0][col]))
            << "dx " << dx << " " << kKeyPointWords[row] << " particle " << i + 1 << ": f " << error_f;
        EXPECT_TRUE(matches_printed(error_dfdx, kPrinted[row][1][col]))
            << "dx " << dx << " " << kKeyPointWords[row] << " particle " << i + 1 << ": dfdx " << error_dfdx;
      }
    }
  }
}

// Other methods ignore a dfdx column: the output is the same as without it.
TEST(ApproxLiu1dCli, OtherMethodsIgnoreTheDfdxColumn)
{
  const fs::path dir = dsph_test::fresh_work_dir("approx-liu1d");
  dsph_test::write_text(dir / "with.csv", table1_csv(1.0, 0.0, true));
  dsph_test::write_text(dir / "without.csv", table1_csv(1.0, 0.0, false));
  for (const char* method : {"cspm", "dsph", "adaptive"}) {
    for (const char* name : {"with", "without"}) {
      const dsph_test::ToolRun run =
          run_approx_tool({"--particles", (dir / (std::string(name) + ".csv")).string(), "--dim", "1", "--h", "1.5",
                           "--method", method, "--out", (dir / (std::string(name) + ".out")).string()},
                          dir);
      ASSERT_EQ(run.status, 0) << run.err;
    }
    EXPECT_EQ(dsph_test::read_text(dir / "with.out"), dsph_test::read_text(dir / "without.out")) << method;
  }
}

struct Refusal {
  const char* name;
  std::string csv;
  std::vector<std::string> extra;
  std::string error;  // @IN@ stands for the input path
};

class Liu1dCliRefuses : public ::testing::TestWithParam<Refusal> {};

TEST_P(Liu1dCliRefuses, OneLineAndStatusTwo)
{
  const fs::path dir = dsph_test::fresh_work_dir("approx-liu1d");
  const std::string in = (dir / "in.csv").string();
  dsph_test::write_text(in, GetParam().csv);
  std::vector<std::string> args = {"--particles", in, "--h", "1.5", "--out", (dir / "out.csv").string()};
  args.insert(args.end(), GetParam().extra.begin(), GetParam().extra.end());
  const dsph_test::ToolRun run = run_approx_tool(args, dir);
  std::string error = GetParam().error;
  if (const auto at = error.find("@IN@"); at != std::string::npos) error.replace(at, 4, in);
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "dsph approx: " + error + "\n");
  EXPECT_FALSE(fs::exists(dir / "out.csv"));
}

INSTANTIATE_TEST_SUITE_P(
    Errors, Liu1dCliRefuses,
    ::testing::Values(Refusal{"NotOneDimensional",
                              table1_csv(1.0, 0.0, true),
                              {"--dim", "2", "--method", "liu1d"},
                              "--method liu1d is a 1D form and needs --dim 1, got --dim 2"},
                      Refusal{"NoDfdxColumn",
                              table1_csv(1.0, 0.0, false),
                              {"--dim", "1", "--method", "liu1d"},
                              "@IN@:1: --method liu1d needs the sampled derivative: add a dfdx column to the header"},
                      Refusal{"NonNumericDfdx",
                              "id,x,y,z,volume,material,f,dfdx\n1,1,0,0,1,1,1,two\n",
                              {"--dim", "1", "--method", "liu1d"},
                              "@IN@:2: non-numeric value 'two' in column 'dfdx'"},
                      Refusal{"ThresholdWithLiu1d",
                              table1_csv(1.0, 0.0, true),
                              {"--dim", "1", "--method", "liu1d", "--jump-threshold", "1"},
                              "--jump-threshold applies to --method adaptive only, got --method liu1d"}),
    [](const ::testing::TestParamInfo<Refusal>& info) { return std::string(info.param.name); });

}  // namespace
