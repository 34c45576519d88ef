// pair_style dsph + fix dsph as a user runs them: lmp under mpirun with 1 and 2 ranks, the
// per-atom state after 50 steps of a multi-material impact written with write_dump and
// compared field by field (test (d) of the simulation issue), in 2D and 3D.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "lammps_test_support.h"
#include "lmp_run.h"
#include "pair_test_support.h"

namespace {

using dsph_test::AtomRecord;

std::vector<AtomRecord> dump_records(const std::string& path)
{
  std::vector<AtomRecord> out;
  long id = 0;
  for (const auto& row : dsph_test::read_dump_rows(path)) out.push_back({++id, 0, row});
  return out;
}

// ", 2 ranks with <commands>" for the printed line ("" when the 2-rank input is the same).
std::string two_ranks_label(std::string commands)
{
  if (commands.empty()) return "";
  std::string out = ", 2 ranks with";
  std::istringstream lines(commands);
  for (std::string line; std::getline(lines, line);) out += " " + line + ";";
  out.pop_back();
  return out;
}

// `two_ranks_settings` is added to the 2-rank input only, after the header;
// `two_ranks_after_read` after read_data (the box exists).
void expect_one_and_two_ranks_agree(int dim, const std::string& options, const std::string& two_ranks_settings = "",
                                    const std::string& two_ranks_after_read = "")
{
  const std::string dir = dsph_test::work_dir("lmp-pair");
  const std::string materials = dir + "/test-lj.dsph";
  dsph_test::write_text(materials, dsph_test::test_materials_text());
  const std::string name = "impact" + std::to_string(dim) + "d";
  // Atom IDs from create_atoms depend on the number of ranks: write the set up once.
  const std::string data = dir + "/" + name + ".data";
  const auto setup = dsph_test::run_lmp(
      1, dir, name + ".setup",
      (dim == 2 ? dsph_test::impact_geometry() : dsph_test::impact_geometry_3d()) + "write_data " + data + "\n");
  ASSERT_EQ(setup.status, 0) << setup.output;
  std::vector<std::vector<AtomRecord>> by_ranks;
  for (int ranks : {1, 2}) {
    const std::string dump = dir + "/" + name + ".np" + std::to_string(ranks) + ".dump";
    std::remove(dump.c_str());
    std::string script = dsph_test::impact_header(dim) + (ranks == 2 ? two_ranks_settings : "") + "read_data " + data +
                         "\n" + (ranks == 2 ? two_ranks_after_read : "") + "group shot type 2\n" +
                         dsph_test::impact_physics(dim, materials, options);
    script +=
        "compute props all property/atom rho esph\nthermo_style custom step f_int[1] f_int[2] f_int[3] "
        "f_int[4]\nthermo 10\nrun 50\n";
    script +=
        "write_dump all custom " + dump + " id x y z vx vy vz c_props[*] f_int[*] modify format float %.17g sort id\n";
    const auto run = dsph_test::run_lmp(ranks, dir, name + ".np" + std::to_string(ranks), script);
    ASSERT_EQ(run.status, 0) << run.output;
    ASSERT_NE(run.output.find("4 Feb 2025"), std::string::npos) << "not our LAMMPS:\n" << run.output;
    if (ranks == 2 && !two_ranks_after_read.empty()) {
      // The balanced split holds: the fuller rank has at most 10 % more atoms than the mean.
      const auto at = run.output.rfind("Nlocal:");
      ASSERT_NE(at, std::string::npos) << run.output;
      std::istringstream in(run.output.substr(at + 7));
      double mean = 0.0, most = 0.0;
      std::string word;
      in >> mean >> word >> most;
      std::printf("measured: atoms per rank at the end, mean %.0f, largest %.0f\n", mean, most);
      EXPECT_LE(most, 1.1 * mean);
    }
    by_ranks.push_back(dump_records(dump));
    ASSERT_GT(by_ranks.back().size(), 100u);
    ASSERT_EQ(by_ranks.back()[0].values.size(), 8u + 21u);
  }
  std::string where;
  const double worst = dsph_test::worst_column_difference(by_ranks[0], by_ranks[1], &where);
  std::printf("measured: %dD (%s%s), 1 rank vs 2 ranks after 50 steps, worst column-relative difference %.3g\n", dim,
              options.c_str(), two_ranks_label(two_ranks_settings + two_ranks_after_read).c_str(), worst);
  EXPECT_LT(worst, 1e-10) << where;
  double interfaces = 0.0;
  for (const auto& r : by_ranks[0]) interfaces += r.values[8 + 13];
  EXPECT_GT(interfaces, 10.0);
}

}  // namespace

TEST(LmpPair, Impact2dTiledWithRcbBalanceTwoRanksEqualOne)
{
  // The ranks start split across y (the plate below, the projectile above: 192 atoms
  // against 32); fix balance cuts the box again at set-up and every 10 steps, so atoms
  // and their fix dsph state move between the ranks while the run goes on.
  expect_one_and_two_ranks_agree(2, "interface dsph viscosity 1.0 1.0 artificial_stress 0.3",
                                 "comm_style tiled\nprocessors 1 2 1\n", "fix balance all balance 10 1.0 rcb\n");
}

TEST(LmpPair, Impact2dOneAndTwoRanksAgreeAfter50Steps)
{
  expect_one_and_two_ranks_agree(2, "interface dsph viscosity 1.0 1.0 artificial_stress 0.3 xsph 0.1");
}

TEST(LmpPair, Impact3dWithSummationOneAndTwoRanksAgreeAfter50Steps)
{
  expect_one_and_two_ranks_agree(3, "interface dsph density summation viscosity 1.0 1.0");
}

TEST(LmpPair, Impact3dAdaptiveTiledWithRcbBalanceTwoRanksEqualOne)
{
  expect_one_and_two_ranks_agree(3, "interface adaptive viscosity 1.0 1.0", "comm_style tiled\nprocessors 1 1 2\n",
                                 "fix balance all balance 10 1.0 rcb\n");
}

// The pair loops take each pair as a newton-off half list holds it whatever the newton
// setting (no writes to ghosts, no reverse communication): newton off on 2 ranks gives what newton on (the
// default) gives on 1.  With interface adaptive the interface atoms also take the full
// list, ghosts included.
TEST(LmpPair, Impact2dAdaptiveSummationNewtonOffTwoRanksEqualOne)
{
  expect_one_and_two_ranks_agree(2, "interface adaptive density summation viscosity 1.0 1.0", "newton off\n");
}

// A bad atom on rank 1 only: rank 0 writes the log, and with the screen off (-screen none)
// an error->one of rank 1 would be lost, so the pair reports it on every rank.  Both ranks
// hold half the strip (processors 2 1 1); the atom at the right end gets a negative
// density.
TEST(LmpPair, BadAtomOnTheSecondRankStopsWithItsMessageInTheLog)
{
  const std::string dir = dsph_test::work_dir("lmp-pair-bad-atom");
  const std::string materials = dir + "/test-lj.dsph";
  dsph_test::write_text(materials, dsph_test::test_materials_text());
  const std::string script =
      "units lj\natom_style sph\natom_modify map array\ndimension 2\nboundary p p p\nprocessors 2 1 1\nlattice sq "
      "1.0\nregion box block 0 20 0 4 -0.5 0.5\ncreate_box 1 box\ncreate_atoms 1 box\nmass 1 1.0\nset type 1 "
      "sph/rho 1.0\nset atom 80 sph/rho -1.0\npair_style dsph 2.6\npair_coeff * * " +
      materials + " light\nfix int all dsph\nfix 2d all enforce2d\nrun 1\n";
  const std::string input = dir + "/in.bad";
  dsph_test::write_text(input, "plugin load " + std::string(DSPH_PLUGIN_SO) + "\n" + script);
  const std::string log = dir + "/log.bad";
  const std::string command = std::string(DSPH_MPIEXEC) + " -np 2 --allow-run-as-root --oversubscribe " + DSPH_LMP_EXE +
                              " -nocite -screen none -in " + dsph_test::shell_quote(input) + " -log " +
                              dsph_test::shell_quote(log) + " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  const std::string text = dsph_test::read_text(log);
  EXPECT_NE(status, 0);
  EXPECT_NE(text.find("ERROR: Pair style dsph: atom 80 has non-positive or non-finite density -1"), std::string::npos)
      << text;
}
