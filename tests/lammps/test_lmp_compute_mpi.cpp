// compute dsph/approx as a user runs it: lmp under mpirun with 1 and 2 ranks, the plugin
// loaded by the script, results written with write_dump, compared with the standalone
// tool (`dsph approx`) on the same particles.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lammps_test_support.h"
#include "lmp_run.h"

using dsph_test::Bimaterial;

namespace {

using dsph_test::run_lmp;
using dsph_test::RunResult;

std::vector<std::vector<double>> run_tool(const Bimaterial& set, const std::string& dir, const std::string& name,
                                          double h, const std::string& method, const std::string& xk)
{
  const std::string csv = dir + "/" + name + ".csv";
  const std::string out = dir + "/" + name + ".out.csv";
  dsph_test::write_particles_csv(set, csv);
  std::remove(out.c_str());
  const std::string command = std::string(DSPH_APPROX_EXE) + " --particles " + dsph_test::shell_quote(csv) + " --dim " +
                              std::to_string(set.dim) + " --h " + dsph_test::fmt17(h) + " --method " + method +
                              " --xk " + xk + " --out " + dsph_test::shell_quote(out) + " > /dev/null";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return dsph_test::read_tool_output(out);
}

double worst_difference(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b)
{
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    EXPECT_EQ(a[i].size(), 6u);
    EXPECT_EQ(b[i].size(), 6u);
    if (a[i].size() != 6 || b[i].size() != 6) return 1e300;
    EXPECT_EQ(a[i][0], b[i][0]) << "interface flag of atom " << i + 1;
    EXPECT_EQ(a[i][5], b[i][5]) << "fallback flag of atom " << i + 1;
    for (int k = 1; k <= 4; ++k) worst = std::max(worst, dsph_test::relative_difference(a[i][k], b[i][k]));
  }
  return worst;
}

void expect_ranks_and_tool_agree(int dim, const std::string& method, const std::string& xk)
{
  const Bimaterial set = dsph_test::make_bimaterial(dim, dim == 3 ? 10 : 24, 0.2, 11);
  const double h = 1.3;
  const std::string name = std::to_string(dim) + "d-" + method + "-" + xk;
  const std::string dir = dsph_test::work_dir("lmp");
  const std::string data = dir + "/" + name + ".data";
  dsph_test::write_data_file(set, data);
  const auto tool = run_tool(set, dir, name, h, method, xk);
  ASSERT_EQ(static_cast<int>(tool.size()), set.particles.size());

  std::vector<std::vector<std::vector<double>>> by_ranks;
  for (int ranks : {1, 2}) {
    const std::string dump = dir + "/" + name + ".np" + std::to_string(ranks) + ".dump";
    std::remove(dump.c_str());
    std::string script = dsph_test::setup_commands(set, data, 2.0 * h);
    // A key point may lie beyond the support: ghosts must reach it.
    if (xk != "self") script += "comm_modify cutoff 6.0\n";
    script += "compute A all dsph/approx v_f cutoff " + dsph_test::fmt17(2.0 * h) + " method " + method +
              (method == "dsph" ? " xk " + xk : std::string()) + "\n";
    script += "thermo_style custom step c_A[1] c_A[2]\nrun 0\n";
    script += "write_dump all custom " + dump + " id c_A[*] modify format float %.17g sort id\n";
    const RunResult run = run_lmp(ranks, dir, name + ".np" + std::to_string(ranks), script);
    ASSERT_EQ(run.status, 0) << run.output;
    ASSERT_NE(run.output.find("4 Feb 2025"), std::string::npos) << "not our LAMMPS:\n" << run.output;
    by_ranks.push_back(dsph_test::read_dump_rows(dump));
    ASSERT_EQ(by_ranks.back().size(), tool.size());
  }
  EXPECT_LT(worst_difference(by_ranks[0], tool), 1e-10) << "1 rank against the tool";
  EXPECT_LT(worst_difference(by_ranks[1], tool), 1e-10) << "2 ranks against the tool";
  EXPECT_LT(worst_difference(by_ranks[0], by_ranks[1]), 1e-10) << "1 rank against 2 ranks";
  int interface = 0;
  for (const auto& row : tool) interface += row[0] != 0.0;
  EXPECT_GT(interface, 10);
}

}  // namespace

TEST(LmpCompute, Dsph2dSelfOneAndTwoRanksEqualTool)
{
  expect_ranks_and_tool_agree(2, "dsph", "self");
}
TEST(LmpCompute, Dsph2dSecondOneAndTwoRanksEqualTool)
{
  expect_ranks_and_tool_agree(2, "dsph", "second");
}
TEST(LmpCompute, Cspm2dOneAndTwoRanksEqualTool)
{
  expect_ranks_and_tool_agree(2, "cspm", "self");
}
TEST(LmpCompute, Dsph3dSelfOneAndTwoRanksEqualTool)
{
  expect_ranks_and_tool_agree(3, "dsph", "self");
}
TEST(LmpCompute, Dsph3dNearestOneAndTwoRanksEqualTool)
{
  expect_ranks_and_tool_agree(3, "dsph", "nearest");
}
TEST(LmpCompute, Isph3dOneAndTwoRanksEqualTool)
{
  expect_ranks_and_tool_agree(3, "isph", "self");
}

// A second-nearest key point far beyond the ghost range: exact on one rank (all atoms are
// local), a clear error on two ranks, never a silent wrong answer.
TEST(LmpCompute, FarKeyPointIsExactOnOneRankAndAnErrorOnTwo)
{
  Bimaterial set;
  set.dim = 2;
  set.box_lo = -2.0;
  set.box_hi = 40.0;
  std::int64_t id = 0;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i) {
      set.rho.push_back(1.0);
      set.particles.add(++id, i, j, 0.0, set.mass[1] / 1.0, 1, dsph_test::field(1, i, j, 0.0));
    }
  for (const double x : {6.0, 38.0}) {  // the only two particles of material 2
    set.rho.push_back(4.0);
    set.particles.add(++id, x, 2.0, 0.0, set.mass[2] / 4.0, 2, dsph_test::field(2, x, 2.0, 0.0));
  }
  const double h = 1.3;
  const std::string dir = dsph_test::work_dir("lmp");
  const std::string data = dir + "/far-key.data";
  dsph_test::write_data_file(set, data);
  const auto tool = run_tool(set, dir, "far-key", h, "dsph", "second");

  const std::string dump = dir + "/far-key.np1.dump";
  std::remove(dump.c_str());
  const std::string script = dsph_test::setup_commands(set, data, 2.0 * h) +
                             "compute A all dsph/approx v_f cutoff 2.6 method dsph xk second\nrun 0\n"
                             "write_dump all custom " +
                             dump + " id c_A[*] modify format float %.17g sort id\n";
  const RunResult one = run_lmp(1, dir, "far-key.np1", script);
  ASSERT_EQ(one.status, 0) << one.output;
  EXPECT_LT(worst_difference(dsph_test::read_dump_rows(dump), tool), 1e-10);

  const RunResult two = run_lmp(2, dir, "far-key.np2", script);
  EXPECT_NE(two.status, 0);
  EXPECT_NE(two.output.find("key point of atom"), std::string::npos) << two.output;
  EXPECT_NE(two.output.find("lies beyond the ghost atom range"), std::string::npos) << two.output;
}
