// compute dsph/approx method adaptive under mpirun: 1 and 2 ranks give the standalone tool's
// numbers (relative 1e-10), in 2D and 3D.  The adaptive rule's second pass (the quadratic
// fit over the same material) reads ghost atoms, so the rank count must not matter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "lammps_test_support.h"
#include "lmp_run.h"

namespace {

void expect_adaptive_ranks_and_tool_agree(int dim, const std::string& threshold)
{
  const dsph_test::Bimaterial set = dsph_test::make_bimaterial(dim, dim == 3 ? 10 : 24, 0.2, 11);
  const double h = 1.3;
  const std::string name = std::to_string(dim) + "d-adaptive-" + threshold;
  const std::string dir = dsph_test::work_dir("lmp-adaptive");
  const std::string data = dir + "/" + name + ".data", csv = dir + "/" + name + ".csv";
  const std::string out = dir + "/" + name + ".out.csv";
  dsph_test::write_data_file(set, data);
  dsph_test::write_particles_csv(set, csv);
  std::remove(out.c_str());
  const std::string command = std::string(DSPH_APPROX_EXE) + " --particles " + dsph_test::shell_quote(csv) + " --dim " +
                              std::to_string(dim) + " --h " + dsph_test::fmt17(h) +
                              " --method adaptive --jump-threshold " + threshold + " --out " +
                              dsph_test::shell_quote(out) + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const auto tool = dsph_test::read_tool_output(out);
  ASSERT_EQ(static_cast<int>(tool.size()), set.particles.size());

  for (int ranks : {1, 2}) {
    const std::string dump = dir + "/" + name + ".np" + std::to_string(ranks) + ".dump";
    std::remove(dump.c_str());
    const std::string script = dsph_test::setup_commands(set, data, 2.0 * h) + "compute A all dsph/approx v_f cutoff " +
                               dsph_test::fmt17(2.0 * h) + " method adaptive threshold " + threshold +
                               "\nthermo_style custom step c_A[1] c_A[2]\nrun 0\n" + "write_dump all custom " + dump +
                               " id c_A[*] modify format float %.17g sort id\n";
    const dsph_test::RunResult run = dsph_test::run_lmp(ranks, dir, name + ".np" + std::to_string(ranks), script);
    ASSERT_EQ(run.status, 0) << run.output;
    const auto rows = dsph_test::read_dump_rows(dump);
    ASSERT_EQ(rows.size(), tool.size());
    double worst = 0.0;
    int interface = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      ASSERT_EQ(rows[i].size(), 6u);
      EXPECT_EQ(rows[i][0], tool[i][0]) << "interface flag of atom " << i + 1 << ", " << ranks << " ranks";
      EXPECT_EQ(rows[i][5], tool[i][5]) << "fallback flag of atom " << i + 1 << ", " << ranks << " ranks";
      interface += rows[i][0] > 0.0;
      for (int k = 1; k <= 4; ++k) worst = std::max(worst, dsph_test::relative_difference(rows[i][k], tool[i][k]));
    }
    EXPECT_GT(interface, 10);
    EXPECT_LT(worst, 1e-10) << ranks << " ranks against the tool";
  }
}

}  // namespace

TEST(LmpComputeAdaptive, OneAndTwoRanksEqualTool2d)
{
  expect_adaptive_ranks_and_tool_agree(2, "1");
}
TEST(LmpComputeAdaptive, OneAndTwoRanksEqualTool3dWithThreshold)
{
  expect_adaptive_ranks_and_tool_agree(3, "3");
}
