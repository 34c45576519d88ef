// taylor-fe-reference, the Taylor bar's axisymmetric finite-element model
// (examples/taylor-bar/fe_reference.cpp), run as the example runs it: on the benchmark's
// own mesh it must give the benchmark's axisymmetric result, and on a finer mesh the wider
// foot of the mesh study (examples/taylor-bar/details.md, "The benchmark's mesh").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "approx_tool_run.h"
#include "test_files.h"

namespace {

using dsph_test::run_tool;
using dsph_test::split;

// The program's last line, key=value words, as strings.
std::map<std::string, std::string> closing_line(const std::string& out)
{
  std::map<std::string, std::string> values;
  std::vector<std::string> lines = split(out, '\n');
  while (!lines.empty() && lines.back().empty()) lines.pop_back();
  if (lines.empty()) return values;
  for (const std::string& word : split(lines.back(), ' ')) {
    const auto eq = word.find('=');
    if (eq != std::string::npos) values[word.substr(0, eq)] = word.substr(eq + 1);
  }
  return values;
}

double number(const std::map<std::string, std::string>& values, const std::string& key)
{
  const auto it = values.find(key);
  return it == values.end() ? std::nan("") : std::strtod(it->second.c_str(), nullptr);
}

std::map<std::string, std::string> run_mesh(const std::vector<std::string>& args)
{
  const auto dir = dsph_test::fresh_work_dir("taylor-fe");
  const dsph_test::ToolRun run = run_tool(DSPH_TAYLOR_FE_EXE, args, dir);
  EXPECT_EQ(run.status, 0) << run.out << run.err;
  const auto values = closing_line(run.out);
  EXPECT_EQ(values.count("status") ? values.at("status") : "", "ok") << run.out;
  return values;
}

// Abaqus Benchmarks Guide 1.3.10, the axisymmetric model (10 x 36 CAX4R): 19.29 / 9.206 mm.
TEST(TaylorFeReference, BenchmarksMeshGivesTheBenchmarksAxisymmetricResult)
{
  const auto values = run_mesh({"--nr", "10", "--nz", "36"});
  EXPECT_NEAR(number(values, "time_us"), 80.0, 1e-9);
  EXPECT_NEAR(number(values, "length_mm"), 19.29, 0.005 * 19.29);
  EXPECT_NEAR(number(values, "foot_mm"), 9.206, 0.02 * 9.206);
  // the example's table: 19.27 / 9.327 mm
  EXPECT_NEAR(number(values, "length_mm"), 19.273, 0.01);
  EXPECT_NEAR(number(values, "foot_mm"), 9.327, 0.01);
  EXPECT_LT(std::fabs(number(values, "energy_change")), 1e-3);
}

// At 40 us, before the finest meshes' corner elements turn inside out: 8.196 mm on the
// benchmark's mesh, 8.288 mm with twice the elements each way (details.md's table).
TEST(TaylorFeReference, FinerMeshWidensTheFoot)
{
  const auto coarse = run_mesh({"--nr", "10", "--nz", "36", "--end-time", "40e-6"});
  const auto fine = run_mesh({"--nr", "20", "--nz", "72", "--end-time", "40e-6"});
  EXPECT_NEAR(number(coarse, "foot_mm"), 8.196, 0.01);
  EXPECT_NEAR(number(fine, "foot_mm"), 8.288, 0.01);
  EXPECT_NEAR(number(fine, "length_mm"), number(coarse, "length_mm"), 0.05);
  EXPECT_LT(std::fabs(number(fine, "energy_change")), 1e-3);
}

TEST(TaylorFeReference, BadOptionsAreRefusedWithTheUsage)
{
  const auto dir = dsph_test::fresh_work_dir("taylor-fe-bad");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--nr", "0"}, {"--nz", "abc"}, {"--cfl", "2"}, {"--frobnicate"}, {"--nr"}}) {
    const dsph_test::ToolRun run = run_tool(DSPH_TAYLOR_FE_EXE, args, dir);
    EXPECT_EQ(run.status, 2) << args[0];
    EXPECT_NE(run.err.find("usage: taylor-fe-reference"), std::string::npos) << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;
  }
}

}  // namespace
