// compute dsph/approx driven through the LAMMPS library interface (one rank, in process):
// the plugin is loaded, a script runs, and the per-atom array and the global counts are
// read back and compared with the core on the same particles.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lammps_session.h"
#include "lammps_test_support.h"

using dsph_test::Bimaterial;

namespace {

using dsph_test::LammpsSession;

struct Case {
  int dim;
  dsph::Method method;
  dsph::KeyPoint key_point;
};

std::string compute_command(const Case& c, double support)
{
  std::string cmd =
      "compute A all dsph/approx v_f cutoff " + dsph_test::fmt17(support) + " method " + dsph::method_name(c.method);
  if (c.method == dsph::Method::dsph) cmd += std::string(" xk ") + dsph::key_point_name(c.key_point);
  return cmd + "\n";
}

void expect_compute_matches_core(const Case& c)
{
  const Bimaterial set = dsph_test::make_bimaterial(c.dim, c.dim == 3 ? 9 : 16, 0.2, 7);
  const double h = 1.3;
  const std::string dir = dsph_test::work_dir("library");
  const std::string data = dir + "/bimaterial" + std::to_string(c.dim) + "d.data";
  dsph_test::write_data_file(set, data);

  LammpsSession lmp;
  ASSERT_EQ(lmp.command(dsph_test::setup_commands(set, data, 2.0 * h) + compute_command(c, 2.0 * h) +
                        "thermo_style custom step c_A[1] c_A[2]\nrun 0\n"),
            "");
  const int n = set.particles.size();
  ASSERT_EQ(lammps_get_natoms(lmp.handle()), n);
  std::vector<double> lammps_rows(6 * n);
  lammps_gather(lmp.handle(), "c_A", 1, 6, lammps_rows.data());

  dsph::Summary summary;
  const auto reference =
      dsph::approximate_all(set.particles, dsph::CubicSplineKernel(c.dim, h), c.method, c.key_point, &summary);
  ASSERT_GT(summary.interface, 10);
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const auto& r = reference[i];
    const double* row = &lammps_rows[6 * i];
    EXPECT_EQ(row[0], r.interface ? 1.0 : 0.0) << "atom " << i + 1;
    EXPECT_EQ(row[5], r.fallback ? 1.0 : 0.0) << "atom " << i + 1;
    const double expected[4] = {r.f, r.grad[0], r.grad[1], r.grad[2]};
    for (int k = 0; k < 4; ++k) worst = std::max(worst, dsph_test::relative_difference(row[1 + k], expected[k]));
  }
  EXPECT_LT(worst, 1e-10);

  const auto* counts =
      static_cast<double*>(lammps_extract_compute(lmp.handle(), "A", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR));
  ASSERT_NE(counts, nullptr);
  EXPECT_EQ(counts[0], summary.interface);
  EXPECT_EQ(counts[1], summary.fallback);
}

}  // namespace

TEST(LibraryCompute, Dsph2dSelfMatchesCore)
{
  expect_compute_matches_core({2, dsph::Method::dsph, dsph::KeyPoint::self});
}
TEST(LibraryCompute, Dsph2dNearestMatchesCore)
{
  expect_compute_matches_core({2, dsph::Method::dsph, dsph::KeyPoint::nearest});
}
TEST(LibraryCompute, Dsph2dSecondMatchesCore)
{
  expect_compute_matches_core({2, dsph::Method::dsph, dsph::KeyPoint::second});
}
TEST(LibraryCompute, Cspm2dMatchesCore)
{
  expect_compute_matches_core({2, dsph::Method::cspm, dsph::KeyPoint::self});
}
TEST(LibraryCompute, Isph2dMatchesCore)
{
  expect_compute_matches_core({2, dsph::Method::isph, dsph::KeyPoint::self});
}
TEST(LibraryCompute, Dsph3dSelfMatchesCore)
{
  expect_compute_matches_core({3, dsph::Method::dsph, dsph::KeyPoint::self});
}
TEST(LibraryCompute, Dsph3dSecondMatchesCore)
{
  expect_compute_matches_core({3, dsph::Method::dsph, dsph::KeyPoint::second});
}
TEST(LibraryCompute, Cspm3dMatchesCore)
{
  expect_compute_matches_core({3, dsph::Method::cspm, dsph::KeyPoint::self});
}

// Bad input: each gives a LAMMPS error that says what was wrong.
namespace {
std::string error_of(const std::string& compute_args, const std::string& extra_setup = "")
{
  const Bimaterial set = dsph_test::make_bimaterial(2, 6, 0.1, 3);
  const std::string data = dsph_test::work_dir("library") + "/errors.data";
  dsph_test::write_data_file(set, data);
  LammpsSession lmp;
  const std::string setup = dsph_test::setup_commands(set, data, 2.6) + extra_setup;
  const std::string setup_error = lmp.command(setup);
  if (!setup_error.empty()) return "setup failed: " + setup_error;
  return lmp.command("compute A all dsph/approx " + compute_args + "\nthermo_style custom step c_A[1]\nrun 0\n");
}
}  // namespace

TEST(LibraryComputeErrors, UnknownMethod)
{
  EXPECT_NE(error_of("v_f cutoff 2.6 method sph").find("Unknown compute dsph/approx method sph"), std::string::npos);
}
TEST(LibraryComputeErrors, UnknownKeyPoint)
{
  EXPECT_NE(error_of("v_f cutoff 2.6 method dsph xk far").find("xk far"), std::string::npos);
}
TEST(LibraryComputeErrors, KeyPointNeedsDsph)
{
  EXPECT_NE(error_of("v_f cutoff 2.6 method cspm xk nearest").find("method dsph only"), std::string::npos);
}
TEST(LibraryComputeErrors, MissingMethod)
{
  EXPECT_NE(error_of("v_f cutoff 2.6 xk self").find("needs the keyword method"), std::string::npos);
}
TEST(LibraryComputeErrors, NonPositiveCutoff)
{
  EXPECT_NE(error_of("v_f cutoff -1 method dsph").find("cutoff must be a positive number"), std::string::npos);
}
TEST(LibraryComputeErrors, UnknownKeyword)
{
  EXPECT_NE(error_of("v_f cutoff 2.6 method dsph kernel wendland").find("Unknown compute dsph/approx keyword kernel"),
            std::string::npos);
}
TEST(LibraryComputeErrors, NotAVariable)
{
  EXPECT_NE(error_of("f cutoff 2.6 method dsph").find("must be an atom-style variable"), std::string::npos);
}
TEST(LibraryComputeErrors, EqualStyleVariable)
{
  EXPECT_NE(error_of("v_g cutoff 2.6 method dsph", "variable g equal 1.0\n").find("is not atom-style"),
            std::string::npos);
}
TEST(LibraryComputeErrors, MissingVariable)
{
  EXPECT_NE(
      error_of("v_nothere cutoff 2.6 method dsph").find("Variable nothere for compute dsph/approx does not exist"),
      std::string::npos);
}
TEST(LibraryComputeErrors, CutoffBeyondGhostRange)
{
  EXPECT_NE(error_of("v_f cutoff 6.0 method dsph").find("exceeds the ghost atom range"), std::string::npos);
}
TEST(LibraryComputeErrors, NonPositiveDensity)
{
  const std::string err = error_of("v_f cutoff 2.6 method dsph", "set atom 5 sph/rho 0.0\n");
  EXPECT_NE(err.find("atom 5 has non-positive"), std::string::npos) << err;
}

TEST(LibraryComputeErrors, WrongAtomStyle)
{
  LammpsSession lmp;
  const std::string err = lmp.command(
      "units lj\natom_style atomic\nregion b block 0 4 0 4 0 4\ncreate_box 1 b\n"
      "variable f atom x\ncompute A all dsph/approx v_f cutoff 2 method dsph\n");
  EXPECT_NE(err.find("requires an atom style with per-atom density"), std::string::npos) << err;
}
