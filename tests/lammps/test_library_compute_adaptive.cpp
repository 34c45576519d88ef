// compute dsph/approx method adaptive [threshold T] through the LAMMPS library interface
// (one rank, in process): the per-atom array equals what the standalone tool writes for the
// same particles (relative difference 1e-10), in 2D and 3D, with the default and a given
// threshold; bad thresholds and misplaced keywords give an error that says what is allowed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "lammps_session.h"
#include "lammps_test_support.h"

namespace {

using dsph_test::Bimaterial;
using dsph_test::LammpsSession;

// The compute with `keywords` on the bimaterial set, against `dsph-approx --method adaptive
// tool_options` on the same particles written as CSV; returns the compute's per-atom array.
std::vector<double> expect_compute_matches_tool(int dim, const std::string& keywords, const std::string& tool_options)
{
  const Bimaterial set = dsph_test::make_bimaterial(dim, dim == 3 ? 9 : 16, 0.2, 7);
  const double h = 1.3;
  const std::string dir = dsph_test::work_dir("library-adaptive");
  const std::string tag = std::to_string(dim) + "d" + (tool_options.empty() ? "" : "-threshold");
  const std::string data = dir + "/bimaterial" + tag + ".data";
  const std::string csv = dir + "/bimaterial" + tag + ".csv";
  const std::string out = dir + "/tool" + tag + ".csv";
  dsph_test::write_data_file(set, data);
  dsph_test::write_particles_csv(set, csv);

  LammpsSession lmp;
  EXPECT_EQ(lmp.command(dsph_test::setup_commands(set, data, 2.0 * h) + "compute A all dsph/approx v_f cutoff " +
                        dsph_test::fmt17(2.0 * h) + " method adaptive" + keywords +
                        "\nthermo_style custom step c_A[1] c_A[2]\nrun 0\n"),
            "");
  const int n = set.particles.size();
  std::vector<double> lammps_rows(6 * n);
  lammps_gather(lmp.handle(), "c_A", 1, 6, lammps_rows.data());

  const std::string command = std::string(DSPH_APPROX_EXE) + " --particles " + csv + " --dim " + std::to_string(dim) +
                              " --h " + dsph_test::fmt17(h) + " --method adaptive " + tool_options + " --out " + out +
                              " > " + dir + "/tool" + tag + ".log";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  const auto tool = dsph_test::read_tool_output(out);
  EXPECT_EQ(static_cast<int>(tool.size()), n);
  if (static_cast<int>(tool.size()) != n) return lammps_rows;

  double worst = 0.0;
  int interface = 0;
  for (int i = 0; i < n; ++i) {
    const double* row = &lammps_rows[6 * i];
    EXPECT_EQ(row[0], tool[i][0]) << "atom " << i + 1;
    EXPECT_EQ(row[5], tool[i][5]) << "atom " << i + 1;
    interface += row[0] > 0.0;
    for (int k = 1; k < 5; ++k) worst = std::max(worst, dsph_test::relative_difference(row[k], tool[i][k]));
  }
  EXPECT_GT(interface, 10);
  EXPECT_LT(worst, 1e-10);
  const auto* counts =
      static_cast<double*>(lammps_extract_compute(lmp.handle(), "A", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR));
  EXPECT_NE(counts, nullptr);
  if (counts) EXPECT_EQ(counts[0], interface);
  return lammps_rows;
}

int count_differences(const std::vector<double>& a, const std::vector<double>& b)
{
  int n = 0;
  for (std::size_t k = 0; k < a.size(); ++k) n += a[k] != b[k];
  return n;
}

std::string error_of(const std::string& compute_args)
{
  const Bimaterial set = dsph_test::make_bimaterial(2, 6, 0.1, 3);
  const std::string data = dsph_test::work_dir("library-adaptive") + "/errors.data";
  dsph_test::write_data_file(set, data);
  LammpsSession lmp;
  const std::string setup_error = lmp.command(dsph_test::setup_commands(set, data, 2.6));
  if (!setup_error.empty()) return "setup failed: " + setup_error;
  return lmp.command("compute A all dsph/approx " + compute_args + "\nthermo_style custom step c_A[1]\nrun 0\n");
}

}  // namespace

TEST(LibraryComputeAdaptive, MatchesTheTool2d)
{
  expect_compute_matches_tool(2, "", "");
}
TEST(LibraryComputeAdaptive, MatchesTheTool3d)
{
  expect_compute_matches_tool(3, "", "");
}
// The threshold reaches the operator: the results differ from the default's.
TEST(LibraryComputeAdaptive, MatchesTheToolWithAThreshold2d)
{
  const auto given = expect_compute_matches_tool(2, " threshold 3", "--jump-threshold 3");
  EXPECT_GT(count_differences(given, expect_compute_matches_tool(2, "", "")), 20);
}
TEST(LibraryComputeAdaptive, MatchesTheToolWithAThreshold3d)
{
  const auto given = expect_compute_matches_tool(3, " threshold 0.3", "--jump-threshold 0.3");
  EXPECT_GT(count_differences(given, expect_compute_matches_tool(3, "", "")), 0);
}

TEST(LibraryComputeAdaptiveErrors, ThresholdMustBePositive)
{
  for (const char* bad : {"0", "-2"})
    EXPECT_NE(error_of(std::string("v_f cutoff 2.6 method adaptive threshold ") + bad)
                  .find(std::string("threshold must be a positive finite number, got ") + bad),
              std::string::npos)
        << bad;
}
TEST(LibraryComputeAdaptiveErrors, ThresholdMustBeANumber)
{
  EXPECT_NE(error_of("v_f cutoff 2.6 method adaptive threshold high").find("high"), std::string::npos);
}
TEST(LibraryComputeAdaptiveErrors, ThresholdNeedsAdaptive)
{
  EXPECT_NE(error_of("v_f cutoff 2.6 method dsph threshold 1").find("threshold applies to method adaptive only"),
            std::string::npos);
}
TEST(LibraryComputeAdaptiveErrors, KeyPointNeedsDsph)
{
  EXPECT_NE(error_of("v_f cutoff 2.6 method adaptive xk nearest").find("xk applies to method dsph only"),
            std::string::npos);
}
TEST(LibraryComputeAdaptiveErrors, UnknownMethodListsAdaptive)
{
  EXPECT_NE(error_of("v_f cutoff 2.6 method adapt").find("(allowed: isph, cspm, dsph, adaptive)"), std::string::npos);
}
TEST(LibraryComputeAdaptiveErrors, UnknownKeywordListsThreshold)
{
  EXPECT_NE(error_of("v_f cutoff 2.6 method adaptive jump 1").find("(allowed: cutoff, method, xk, threshold)"),
            std::string::npos);
}
