// examples/taylor-bar as a user runs it (lmp, mpirun -np 2): the Abaqus Taylor bar, a copper
// rod (32.4 mm x 3.2 mm, von Mises perfectly plastic at 314 MPa) at 227 m/s onto a rigid
// frictionless wall, 3D, to 80 us, reduced to a coarser spacing.  It asserts what would
// break first: the run reaches 80 us at the stable step with no atom shaken off the foot's
// free edge (the foot radius), the energy is kept, and the final length and foot radius
// are those of the example's own run at this spacing (examples/taylor-bar/README.md).  And
// one rank and two give the same numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "lammps_test_support.h"
#include "lmp_run.h"
#include "test_files.h"

namespace {

// `extra`: the pair keywords instead of the example's (empty: the example's); `tag` names the
// run's folder apart from the example's; `lattice`: the input's lattice variable (empty: its
// default); `after`: commands run after the input; `cutoff`: the kernel support in spacings
// (empty: the input's 2.6).
dsph_test::RunResult run_taylor_bar(int ranks, const std::string& mode, const std::string& dx, const std::string& t_end,
                                    const std::string& input = "in.taylor-bar", const std::string& extra = "",
                                    const std::string& tag = "", const std::string& lattice = "",
                                    const std::string& after = "", const std::string& cutoff = "")
{
  const std::string dir =
      dsph_test::work_dir("lmp-taylor-bar/" + input + "-" + mode + "-" + dx + tag + "-np" + std::to_string(ranks));
  const std::string script = "variable mode string " + mode + "\nvariable dx string " + dx +
                             "\nvariable t_end string " + t_end + "\nvariable out string " + dir + "\n" +
                             (extra.empty() ? "" : "variable extra string \"" + extra + "\"\n") +
                             (lattice.empty() ? "" : "variable lattice string " + lattice + "\n") +
                             (cutoff.empty() ? "" : "variable cutoff string " + cutoff + "\n") +
                             dsph_test::include_example("taylor-bar/" + input) + after;
  return dsph_test::run_lmp(ranks, dir, "taylor-bar", script);
}

// The closing numbers of a run that ended (status 0, the closing line `name: ...` printed);
// none, with the failure recorded, otherwise.
std::map<std::string, double> ended_run_numbers(const dsph_test::RunResult& run, const std::string& name = "taylor-bar")
{
  if (run.status != 0) {
    ADD_FAILURE() << "exit status " << run.status << "\n" << run.output;
    return {};
  }
  const auto numbers = dsph_test::closing_numbers(run.output, name);
  if (numbers.count("energy_change")) return numbers;
  ADD_FAILURE() << "no closing line\n" << run.output;
  return {};
}

// The example's runs (./dsph run taylor-bar, taylor.md): the final length at its finest
// spacing (R/dx = 8) and the foot radius at this test's (R/dx = 4).
constexpr double kIsphLength = 19.34e-3, kIsphFoot = 8.94e-3;
constexpr double kDsphLength = 19.37e-3, kDsphFoot = 9.08e-3;
// The doc page's viscosity, without and with Balsara's switch; the switched dsph run's final
// length at R/dx = 8 (examples/taylor-bar/README.md).
constexpr const char* kDocPage = "viscosity 1.0 1.0 artificial_stress 0.3";
constexpr const char* kSwitched = "viscosity 1.0 1.0 artificial_stress 0.3 viscosity_switch balsara";
constexpr double kSwitchedLength = 19.51e-3;
// The doc page's viscosity with the shear switch (examples/taylor-bar/details.md, "The foot
// radius and the viscosity"): isph's foot radius at R/dx = 4 and its final length at R/dx =
// 8; and isph's foot at R/dx = 4 with Balsara's switch (README.md).
constexpr const char* kShear = "viscosity 1.0 1.0 artificial_stress 0.3 viscosity_switch shear";
constexpr double kShearFoot = 10.24e-3, kShearLength = 19.09e-3, kBalsaraFoot = 7.37e-3;
// The same at R/dx = 4 with a kernel support of 4.6 spacings (details.md, "The foot radius and the
// kernel support").
constexpr double kWideSupportFoot = 8.81e-3, kWideSupportLength = 18.44e-3;

}  // namespace

// R/dx = 4 (0.8 mm) with the example's settings (viscosity 0.2 0, artificial stress 0.3):
// the final length within 3 % of the example's finest run, the foot radius within 4 % of
// its run at this spacing.
TEST(LmpTaylorBar, ReachesTheEndKeepsEnergyAndMatchesTheExample)
{
  struct Expected {
    const char* mode;
    double length, foot;
  };
  for (const Expected expected : {Expected{"isph", kIsphLength, kIsphFoot}, Expected{"dsph", kDsphLength, kDsphFoot}}) {
    const auto run = run_taylor_bar(2, expected.mode, "0.8e-3", "80e-6");
    const auto numbers = ended_run_numbers(run);
    if (numbers.empty()) return;
    std::printf(
        "measured: Taylor bar, %s at R/dx = 4: %.0f steps to %.4g s, length %.5g m, foot radius %.5g m, largest "
        "plastic strain %.3g, energy change %.3g\n",
        expected.mode, numbers.at("steps"), numbers.at("time"), numbers.at("length"), numbers.at("foot_radius"),
        numbers.at("max_plastic_strain"), numbers.at("energy_change"));
    EXPECT_GE(numbers.at("time"), 80e-6) << expected.mode;
    EXPECT_LT(std::fabs(numbers.at("energy_change")), 1e-9) << expected.mode;
    EXPECT_NEAR(numbers.at("length"), expected.length, 0.03 * expected.length) << expected.mode;
    EXPECT_NEAR(numbers.at("foot_radius"), expected.foot, 0.04 * expected.foot) << expected.mode;
  }
}

// The first 10 us at R/dx = 4 on one rank and on two: the same thermo rows, with the
// example's settings and with Balsara's switch (its factors reach the ghosts by forward
// communication).
TEST(LmpTaylorBar, OneAndTwoRanksAgree)
{
  for (const std::string extra : {std::string(), std::string(kSwitched)}) {
    std::vector<std::vector<double>> last;
    for (int ranks : {1, 2}) {
      const auto run =
          run_taylor_bar(ranks, "dsph", "0.8e-3", "10e-6", "in.taylor-bar", extra, extra.empty() ? "" : "-switch");
      ASSERT_EQ(run.status, 0) << run.output;
      const auto rows = dsph_test::thermo_table(run.output, "v_foot", 10);
      ASSERT_GT(rows.size(), 1u) << run.output;
      last.push_back(rows.back());
    }
    const double worst = dsph_test::worst_relative_difference(last[0], last[1]);
    std::printf("measured: Taylor bar%s, 1 rank vs 2 ranks at step %.0f, worst relative difference %.3g\n",
                extra.empty() ? "" : " with Balsara's switch", last[0][0], worst);
    EXPECT_LT(worst, 1e-10) << extra;
  }
}

// The wall is the mirror image: on either lattice the two rods must stay each other's mirror
// images through the impact (10 us at R/dx = 4, 2 ranks), every atom's image within 1e-9 of
// a spacing, no atom across the plane, the energy kept.  fcc's (001) layers alternate
// between two patterns, so the input shifts the mirror's lattice; without that shift the
// image of the rod's first layer is not the mirror's first layer.  Any other lattice is an
// error that names the allowed ones.
TEST(LmpTaylorBar, EitherLatticeKeepsTheTwoRodsMirrorImages)
{
  const double dx = 0.8e-3;
  for (const std::string lattice : {"sc", "fcc"}) {
    const auto run = run_taylor_bar(2, "dsph", "0.8e-3", "10e-6", "in.taylor-bar", "", "-" + lattice, lattice,
                                    "write_dump all custom ${out}/all.final id x y z modify sort id\n");
    const auto numbers = ended_run_numbers(run);
    if (numbers.empty()) return;
    const std::string dir = dsph_test::work_dir("lmp-taylor-bar/in.taylor-bar-dsph-0.8e-3-" + lattice + "-np2");
    const auto rows = dsph_test::read_dump_rows(dir + "/all.final");
    std::vector<std::vector<double>> upper, lower;
    for (const auto& row : rows) (row[2] > 0.0 ? upper : lower).push_back(row);
    double worst = 0.0;
    for (const auto& a : upper) {
      double nearest = 1e300;
      for (const auto& b : lower) nearest = std::min(nearest, std::hypot(a[0] - b[0], a[1] - b[1], a[2] + b[2]));
      worst = std::max(worst, nearest);
    }
    double lowest = 1e300;
    for (const auto& a : upper) lowest = std::min(lowest, a[2]);
    std::printf(
        "measured: Taylor bar on %s, 10 us: %zu / %zu atoms above / below the wall, farthest from its "
        "mirror image %.3g spacings, lowest atom of the rod %.3g spacings above the wall, energy change "
        "%.3g\n",
        lattice.c_str(), upper.size(), lower.size(), worst / dx, lowest / dx, numbers.at("energy_change"));
    EXPECT_EQ(upper.size(), lower.size()) << lattice;
    EXPECT_LT(worst, 1e-9 * dx) << lattice;
    EXPECT_GT(lowest, 0.05 * dx) << lattice;
    EXPECT_LT(std::fabs(numbers.at("energy_change")), 1e-9) << lattice;
  }
  const auto wrong = run_taylor_bar(1, "dsph", "0.8e-3", "1e-6", "in.taylor-bar", "", "-bcc", "bcc");
  EXPECT_NE(wrong.status, 0);
  EXPECT_NE(wrong.output.find("lattice is bcc; allowed: sc, fcc"), std::string::npos) << wrong.output;
}

// The doc page's viscosity (1 1) at R/dx = 4 with dsph: without a switch Monaghan's term
// adds to the flow stress and the rod ends 11 % long (21.73 mm); with viscosity_switch
// balsara it is out of the plastic flow, and the length is within 3 % of the switched run at
// R/dx = 8 (19.51 mm; 19.35 mm measured at R/dx = 4; examples/taylor-bar/README.md).
TEST(LmpTaylorBar, BalsaraSwitchTakesTheViscosityOutOfThePlasticFlow)
{
  struct Settings {
    const char *extra, *tag;
  };
  double lengths[2] = {0.0, 0.0};
  int k = 0;
  for (const Settings settings : {Settings{kDocPage, "-doc-page"}, Settings{kSwitched, "-switch"}}) {
    const std::string extra = settings.extra;
    const auto run = run_taylor_bar(2, "dsph", "0.8e-3", "80e-6", "in.taylor-bar", extra, settings.tag);
    const auto numbers = ended_run_numbers(run);
    if (numbers.empty()) return;
    std::printf("measured: Taylor bar, dsph at R/dx = 4, %s: length %.5g m, foot radius %.5g m, energy change %.3g\n",
                extra.c_str(), numbers.at("length"), numbers.at("foot_radius"), numbers.at("energy_change"));
    EXPECT_GE(numbers.at("time"), 80e-6) << extra;
    EXPECT_LT(std::fabs(numbers.at("energy_change")), 1e-9) << extra;
    lengths[k++] = numbers.at("length");
  }
  EXPECT_GT(lengths[0], 1.1 * kSwitchedLength);
  EXPECT_NEAR(lengths[1], kSwitchedLength, 0.03 * kSwitchedLength);
}

// The doc page's viscosity with viscosity_switch shear at R/dx = 4 with isph: the foot's plastic
// flow closes in along the axis and opens radially at constant volume without curl, where
// Balsara's factor leaves Monaghan's term on; the shear switch takes it out.  With the input's
// kernel support (2.6 spacings) the foot radius is within 4 % of the measured 10.24 mm and at
// least a quarter wider than with Balsara's switch (7.37 mm), the length within 3 % of the
// shear switch's run at R/dx = 8 (19.09 mm; 18.75 mm measured at R/dx = 4).  With 4.6 spacings
// (details.md, "The foot radius and the kernel support") more neighbours give a narrower foot:
// within 4 % of the measured 8.81 mm and at least 10 % narrower than the 2.6 run's, the length
// within 2 % of the measured 18.44 mm.  Every run reaches 80 us and keeps the energy.
TEST(LmpTaylorBar, ShearSwitchTakesTheViscosityOutOfTheFootAndTheSupportSetsIt)
{
  struct Expected {
    const char* cutoff;  // empty: the input's 2.6
    double foot, length, length_tolerance;
  };
  std::map<std::string, double> foot;
  for (const Expected expected :
       {Expected{"", kShearFoot, kShearLength, 0.03}, Expected{"4.6", kWideSupportFoot, kWideSupportLength, 0.02}}) {
    const std::string cutoff = expected.cutoff;
    const std::string support = cutoff.empty() ? "2.6" : cutoff;
    const auto run = run_taylor_bar(2, "isph", "0.8e-3", "80e-6", "in.taylor-bar", kShear,
                                    cutoff.empty() ? "-shear" : "-shear-cutoff" + cutoff, "", "", cutoff);
    const auto numbers = ended_run_numbers(run);
    if (numbers.empty()) return;
    std::printf(
        "measured: Taylor bar, isph at R/dx = 4, support %s spacings, %s: length %.5g m, foot radius %.5g m, "
        "energy change %.3g, %.0f steps\n",
        support.c_str(), kShear, numbers.at("length"), numbers.at("foot_radius"), numbers.at("energy_change"),
        numbers.at("steps"));
    EXPECT_GE(numbers.at("time"), 80e-6) << support;
    EXPECT_LT(std::fabs(numbers.at("energy_change")), 1e-9) << support;
    EXPECT_NEAR(numbers.at("foot_radius"), expected.foot, 0.04 * expected.foot) << support;
    EXPECT_NEAR(numbers.at("length"), expected.length, expected.length_tolerance * expected.length) << support;
    foot[support] = numbers.at("foot_radius");
  }
  EXPECT_GT(foot.at("2.6"), 1.25 * kBalsaraFoot);
  EXPECT_LT(foot.at("4.6"), 0.9 * foot.at("2.6"));
}

// The same rod with the stock MACHDYN styles (in.taylor-bar-machdyn, details.md "MACHDYN on
// the same rod") at R/dx = 4: smd/tlsph with its hourglass control and smd/ulsph with the
// viscosity it needs to keep its energy both end longer, with a narrower foot, than the
// benchmark.  Asserted: each reaches 80 us, keeps its energy to 1 %, and gives the
// documented length and foot radius.
TEST(LmpTaylorBar, MachdynStylesOnTheSameRodGiveTheDocumentedShape)
{
  struct Expected {
    const char* style;
    double length, foot;
  };
  for (const Expected expected : {Expected{"tlsph", 20.86e-3, 6.07e-3}, Expected{"ulsph", 21.97e-3, 5.37e-3}}) {
    const std::string dir = dsph_test::work_dir(std::string("lmp-taylor-bar/machdyn-") + expected.style);
    const std::string script = std::string("variable style string ") + expected.style +
                               "\nvariable dx string 0.8e-3\n" +
                               dsph_test::include_example("taylor-bar/in.taylor-bar-machdyn");
    const auto numbers =
        ended_run_numbers(dsph_test::run_lmp(2, dir, "taylor-bar-machdyn", script), "taylor-bar-machdyn");
    if (numbers.empty()) return;
    std::printf("measured: Taylor bar, MACHDYN %s at R/dx = 4: length %.5g m, foot radius %.5g m, energy change %.3g\n",
                expected.style, numbers.at("length"), numbers.at("foot_radius"), numbers.at("energy_change"));
    EXPECT_GE(numbers.at("time"), 80e-6) << expected.style;
    EXPECT_LT(std::fabs(numbers.at("energy_change")), 1e-2) << expected.style;
    EXPECT_NEAR(numbers.at("length"), expected.length, 0.02 * expected.length) << expected.style;
    EXPECT_NEAR(numbers.at("foot_radius"), expected.foot, 0.04 * expected.foot) << expected.style;
  }
}

// The bonded steel/copper rod with dsph at the example's R/dx = 6 with the pair's defaults
// (work_split auto), through the rebound (45-60 us), where, without the steel's spall
// strength, auto's interface cooling drawn from the atom that holds plastic heat let the
// rod's internal energy run negative and its kinetic energy grow until a steel atom passed
// the Hugoniot limit: the run reaches 80 us, keeps the energy, its internal energy stays
// positive, and its final length and foot radius are the example's
// (examples/taylor-bar/README.md, bimetal table).
TEST(LmpTaylorBar, BimetalDsphRunsThroughTheRebound)
{
  const auto run = run_taylor_bar(2, "dsph", "0.5333333e-3", "80e-6", "in.taylor-bimetal");
  const auto numbers = ended_run_numbers(run);
  if (numbers.empty()) return;
  const auto rows = dsph_test::thermo_table(run.output, "v_foot", 10);
  ASSERT_GT(rows.size(), 1u) << run.output;
  double lowest_internal = rows.front()[4];  // thermo column c_esum
  for (const auto& row : rows) lowest_internal = std::min(lowest_internal, row[4]);
  std::printf(
      "measured: bimetal Taylor bar, dsph at R/dx = 6: %.0f steps to %.4g s, length %.5g m, foot radius %.5g m, "
      "energy change %.3g, lowest internal energy %.4g J (of %.4g J at the end)\n",
      numbers.at("steps"), numbers.at("time"), numbers.at("length"), numbers.at("foot_radius"),
      numbers.at("energy_change"), lowest_internal, rows.back()[4]);
  EXPECT_GE(numbers.at("time"), 80e-6);
  EXPECT_LT(std::fabs(numbers.at("energy_change")), 1e-9);
  EXPECT_GT(lowest_internal, -1e-6);
  EXPECT_NEAR(numbers.at("length"), 23.29e-3, 0.01 * 23.29e-3);
  EXPECT_NEAR(numbers.at("foot_radius"), 5.73e-3, 0.02 * 5.73e-3);
}
