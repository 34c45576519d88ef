// Interface dynamics as a user runs it (lmp, mpirun): a reduced problem A of
// examples/multilayer-impact (a tungsten rod at 800 m/s into a steel plate bonded on an
// aluminium plate, 2D, at fix dsph's stable step) long past the moment the stress wave
// crosses the bonded steel/aluminium interface, and the same run on 1 and 2 ranks.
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
#include "pair_test_support.h"
#include "test_files.h"

namespace {

using dsph_test::thermo_table;

struct ThermoRow {
  double step, time, dt, ke, esum, etot, emin, tip_y, rod_vy, stable_dt;
};

// The thermo rows of examples/multilayer-impact/in.impact-2d (12 columns).
std::vector<ThermoRow> thermo_rows(const std::string& output)
{
  std::vector<ThermoRow> rows;
  for (const auto& v : thermo_table(output, "c_esum", 12))
    rows.push_back({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[11]});
  return rows;
}

dsph_test::RunResult run_reduced_a(int ranks, const std::string& name, const std::string& mode,
                                   const std::string& t_end, const std::string& density = "continuity")
{
  const std::string dir = dsph_test::work_dir("lmp-interface-dynamics");
  // 1 mm spacing: plates 20 x 10 particles each (thick enough to hold the rod to the end),
  // rod 5 x 10.
  const std::string script = "variable mode string " + mode + "\nvariable density string " + density +
                             "\nvariable dx string 1.0e-3\n"
                             "variable nx_plate string 20\nvariable ny_plate string 10\nvariable nx_rod string 5\n"
                             "variable ny_rod string 10\nvariable t_end string " +
                             t_end +
                             "\nvariable thermo_every string 10\n"
                             "variable extra string \"viscosity 1.0 1.0 artificial_stress 0.3\"\n" +
                             dsph_test::include_example("multilayer-impact/in.impact-2d");
  return dsph_test::run_lmp(ranks, dir, name, script);
}

}  // namespace

// The wave reaches the steel/aluminium interface about 3.5 us in (contact at 1.25 us, 10 mm
// of steel at 4.6 km/s); the run goes on for more than 600 steps after that.  Total energy
// (kinetic + internal) is conserved to round-off (fix dsph's compatible energy update) in
// both density modes, and the internal energy of single atoms stays above zero to
// round-off.
TEST(LmpInterfaceDynamics, ReducedImpactPastBondedInterfaceKeepsEnergy)
{
  for (const std::string density : {"continuity", "summation"})
    for (const std::string mode : {"isph", "cspm", "dsph", "adaptive"}) {
      const auto run = run_reduced_a(1, "impact-" + density + "-" + mode, mode, "50.0e-6", density);
      ASSERT_EQ(run.status, 0) << run.output;
      ASSERT_NE(run.output.find("Fix halt condition"), std::string::npos) << "did not reach t_end:\n" << run.output;
      const auto rows = thermo_rows(run.output);
      ASSERT_GT(rows.size(), 10u);
      const double e0 = rows.front().etot;
      double worst = 0.0, worst_after = 0.0, e_crossing = 0.0, steps_after_crossing = 0.0, emin = 0.0;
      for (const auto& r : rows) {
        worst = std::max(worst, std::fabs(r.etot - e0) / e0);
        emin = std::min(emin, r.emin);
        if (r.time > 3.5e-6 && steps_after_crossing == 0.0) {
          steps_after_crossing = -r.step;
          e_crossing = r.etot;
        }
        if (steps_after_crossing != 0.0) worst_after = std::max(worst_after, std::fabs(r.etot - e_crossing) / e0);
      }
      steps_after_crossing += rows.back().step;
      std::printf(
          "measured: reduced problem A, %s %s: %.0f steps to t = %.3g s (%.0f after the wave crosses "
          "the bonded interface), worst relative energy change %.3g (%.3g after the crossing), lowest esph %.3g "
          "J (sum %.4g J), rod tip at y = %.4g m moving at %.4g m/s\n",
          mode.c_str(), density.c_str(), rows.back().step, rows.back().time, steps_after_crossing, worst, worst_after,
          emin, rows.back().esum, rows.back().tip_y, rows.back().rod_vy);
      EXPECT_GT(steps_after_crossing, 600.0) << mode;
      // adjust_dt: every step takes fix dsph's stable step (cfl 0.3) of the step before, not the
      // input's 1e-9 s.
      for (const auto& r : rows) {
        if (r.step == 0.0) continue;
        EXPECT_GT(r.dt, 0.7 * r.stable_dt) << mode << " step " << r.step;
        EXPECT_LT(r.dt, 1.3 * r.stable_dt) << mode << " step " << r.step;
      }
      EXPECT_LT(worst_after, 1e-10) << mode;
      EXPECT_LT(worst, 1e-10) << mode;
      // isph's forces are the adjoint of its gradient (stress_form auto = corrected): each
      // atom's work is its own strain's.  The others take their own strain's power first away
      // from interfaces (work_split auto; cspm at interfaces too) and draw the rest's cooling,
      // and an interface pair's, from the atoms that hold internal energy.  So no atom's
      // internal energy goes below zero beyond round-off in any mode (lowest -1e-14 J of
      // 2.4e5 J; with the rest shared by the own terms' sizes -0.04 to -5.4 J, the shortfall
      // docs/choices.md records).
      EXPECT_GT(emin, -1e-12 * rows.back().esum) << mode << " " << density;
      // The rod is slowed down by the plates (it arrives at 800 m/s).
      EXPECT_GT(rows.back().rod_vy, -750.0) << mode;
    }
}

// 1 rank and 2 ranks give the same impact through the interface (global sums and the
// rod's tip, 100 steps at the stable step, past contact and the crossing).
TEST(LmpInterfaceDynamics, ReducedImpactOneAndTwoRanksAgree)
{
  std::vector<ThermoRow> last;
  for (int ranks : {1, 2}) {
    const auto run = run_reduced_a(ranks, "impact-np" + std::to_string(ranks), "dsph", "7.0e-6");
    ASSERT_EQ(run.status, 0) << run.output;
    const auto rows = thermo_rows(run.output);
    ASSERT_GT(rows.size(), 5u);
    last.push_back(rows.back());
  }
  const auto relative = [](double a, double b) { return std::fabs(a - b) / std::max(std::fabs(a), 1e-300); };
  const double worst = std::max({relative(last[0].step, last[1].step), relative(last[0].time, last[1].time),
                                 relative(last[0].ke, last[1].ke), relative(last[0].esum, last[1].esum),
                                 relative(last[0].tip_y, last[1].tip_y), relative(last[0].rod_vy, last[1].rod_vy)});
  std::printf("measured: reduced problem A, 1 rank vs 2 ranks at step %.0f, worst relative difference %.3g\n",
              last[0].step, worst);
  EXPECT_LT(worst, 1e-10);
}

// ---------------------------------------------------------------------------------------
// Problem B of examples/wave-interface: a linear acoustic pulse (u0/c = 1e-3) from the
// light into the heavy Tait fluid (4:1 density, equal sound speed, spacing 1, interface at
// x = 200), at the stable step.  Transmitted and reflected stress against linear acoustics (T = 1.6, R = 0.6), each
// divided by the same pulse run in the light fluid alone (the same distance travelled at
// the same speed and resolution: the numerical attenuation cancels).

namespace {

// Column-averaged pressure perturbation p(x) of wave-final.dump (rows: type x y vx rho); the
// heavy fluid (type 2) is `ratio` times denser than the light one.
std::map<long, double> pressure_by_column(const std::string& dump, double ratio)
{
  std::map<long, std::pair<double, int>> sums;
  for (const auto& row : dsph_test::read_dump_rows(dump)) {
    const double rho0 = row[0] == 2.0 ? ratio : 1.0;
    const double p = dsph_test::tait_pressure(row[4], rho0, 10.0);
    auto& s = sums[std::lround(row[1] * 1e3)];
    s.first += p;
    ++s.second;
  }
  std::map<long, double> out;
  for (const auto& [key, s] : sums) out[key] = s.first / s.second;
  return out;
}

double peak_in(const std::map<long, double>& p, double from, double to)
{
  double best = -INFINITY;
  for (const auto& [key, value] : p)
    if (key * 1e-3 > from && key * 1e-3 < to) best = std::max(best, value);
  return best;
}

struct WaveRun {
  double T, R, energy_change, ke_ratio;
};

// The heavy fluid: an entry of wave-interface-lj.dsph and its density over the light one's.
struct HeavyFluid {
  std::string name;
  double ratio;
};

WaveRun run_wave(const std::string& mode, const std::string& density = "continuity", const std::string& extra = "",
                 const HeavyFluid& heavy = {"heavy", 4.0})
{
  double incident = 0.0;
  WaveRun out{};
  for (int single : {1, 0}) {
    const std::string name = "wave-" + mode + "-" + density + "-" + heavy.name + (single ? "-reference" : "");
    const std::string dir = dsph_test::work_dir("lmp-interface-dynamics/" + name);
    // Problem B as it was posed, u0/c = 1e-3 per pulse (the example runs a linear 1e-5).
    const std::string script =
        "variable mode string " + mode + "\nvariable single string " + std::to_string(single) +
        "\nvariable density string " + density + "\nvariable out string " + dir + "\nvariable extra string \"" + extra +
        "\"\nvariable heavy string " + heavy.name + "\nvariable ratio string " + std::to_string(heavy.ratio) +
        "\nvariable amplitude string 2e-3\n" + dsph_test::include_example("wave-interface/in.wave-fluid");
    std::remove((dir + "/wave-final.dump").c_str());
    const auto run = dsph_test::run_lmp(1, dir, name, script);
    EXPECT_EQ(run.status, 0) << run.output;
    const auto p = pressure_by_column(dir + "/wave-final.dump", heavy.ratio);
    if (single) {
      incident = peak_in(p, 205.0, 400.0);
      continue;
    }
    out.T = peak_in(p, 205.0, 400.0) / incident;
    // Between the interface and the left-running half (near x = 10 at t = 14), as analyse.py.
    out.R = peak_in(p, 86.0, 195.0) / incident;
    // The thermo rows of the run: step time ke esum etot de emin interfaces.
    const auto rows = thermo_table(run.output, "v_de", 8);
    EXPECT_GT(rows.size(), 5u);
    if (rows.empty()) continue;
    const double first_ke = rows.front()[2], last_ke = rows.back()[2], last_de = rows.back()[5];
    out.energy_change = last_de;
    out.ke_ratio = last_ke / first_ke;
  }
  return out;
}

// T and R within 3 % of linear acoustics, energy to round-off, and the pulses neither grow
// nor are damped away (no viscosity): the velocity bump that starts them has only kinetic
// energy, travelling pulses half kinetic and half elastic (and the transmitted and reflected
// ones carry the incident energy, 0.36 + 1.6^2 / 4).
void expect_pulse_as_acoustics_says(const std::string& mode, const std::string& density, const std::string& extra)
{
  const WaveRun w = run_wave(mode, density, extra);
  std::printf(
      "measured: problem B, %s %s: T %.4f (theory 1.6, %+.2f %%), R %.4f (theory 0.6, %+.2f %%), energy change "
      "%.3g, kinetic energy end/start %.4f (0.5)\n",
      mode.c_str(), density.c_str(), w.T, 100.0 * (w.T / 1.6 - 1.0), w.R, 100.0 * (w.R / 0.6 - 1.0), w.energy_change,
      w.ke_ratio);
  EXPECT_NEAR(w.T, 1.6, 0.03 * 1.6) << mode << " " << density;
  EXPECT_NEAR(w.R, 0.6, 0.03 * 0.6) << mode << " " << density;
  EXPECT_LT(std::fabs(w.energy_change), 1e-10) << mode << " " << density;
  EXPECT_NEAR(w.ke_ratio, 0.5, 0.025) << mode << " " << density;
}

}  // namespace

// With the defaults (between the fluids the acoustic interface stress, here the
// density-weighted one: equal sound speeds).
TEST(LmpInterfaceDynamics, PulseThroughDensityJumpMatchesAcoustics)
{
  for (const char* mode : {"dsph", "adaptive"}) expect_pulse_as_acoustics_says(mode, "continuity", "");
}

// Density summation with the defaults, every interface mode: the number-density sum of isph
// and cspm (the stock mass sum turns this interface into a source of kinetic energy: 0.009
// to 400), calibrated as dsph's and adaptive's own-material sums are.
TEST(LmpInterfaceDynamics, SummationPulseThroughDensityJumpInEveryMode)
{
  for (const char* mode : {"isph", "cspm", "dsph", "adaptive"}) expect_pulse_as_acoustics_says(mode, "summation", "");
}

// The criterion in dynamics (examples/wave-interface, criterion.md): problem B with the
// heavy fluid as dense as the light one (an interface with no jump) and 10 times denser,
// with the defaults.  Where there is no jump DSPH's own-material gradients reflect a little
// of the pulse (cspm does not); at 10:1 DSPH transmits as acoustics says and cspm falls
// short.  adaptive follows the better of the two: T and R within 0.05 of its.
TEST(LmpInterfaceDynamics, AdaptiveFollowsBetterFromNoJumpToTenfold)
{
  for (const HeavyFluid heavy : {HeavyFluid{"heavy_x1", 1.0}, HeavyFluid{"heavy_x10", 10.0}}) {
    const double t_theory = 2.0 * heavy.ratio / (1.0 + heavy.ratio);
    const double r_theory = (heavy.ratio - 1.0) / (heavy.ratio + 1.0);
    std::map<std::string, WaveRun> runs;
    for (const char* mode : {"cspm", "dsph", "adaptive"}) {
      runs[mode] = run_wave(mode, "continuity", "", heavy);
      std::printf("measured: pulse into %s, %s: T %.4f (theory %.4f), R %+.4f (theory %+.4f), energy change %.3g\n",
                  heavy.name.c_str(), mode, runs[mode].T, t_theory, runs[mode].R, r_theory, runs[mode].energy_change);
      EXPECT_LT(std::fabs(runs[mode].energy_change), 1e-10) << mode;
    }
    const auto closer = [](double a, double b, double target) {
      return std::fabs(a - target) <= std::fabs(b - target) ? a : b;
    };
    const double best_t = closer(runs["cspm"].T, runs["dsph"].T, t_theory);
    const double best_r = closer(runs["cspm"].R, runs["dsph"].R, r_theory);
    EXPECT_NEAR(runs["adaptive"].T, best_t, 0.05) << heavy.name;
    EXPECT_NEAR(runs["adaptive"].R, best_r, 0.05) << heavy.name;
    if (heavy.ratio == 1.0) {
      EXPECT_LT(std::fabs(runs["cspm"].R), 0.005);
      EXPECT_GT(std::fabs(runs["dsph"].R), 0.01);
    } else {
      EXPECT_NEAR(runs["dsph"].T, t_theory, 0.01 * t_theory);
      EXPECT_LT(runs["cspm"].T, 0.98 * t_theory);
    }
  }
}

// stress_form squared, and the stock mass summation of isph and cspm, across a density jump
// larger than 2 are unstable (problem B): the pair says so at set-up.
// Problem A in 3D with pair dsph's defaults (no artificial viscosity) at the stable step:
// the shock has nothing to dissipate it, and kinetic energy grows out of internal energy
// where the pairs' work is taken from atoms that hold none.  work_split auto covers what an
// atom lacks from its neighbours' energy, so the defaults run to the end with the energy
// conserved; with `work_split own`, which does not, and the product form between the
// metals, the run breaks down (an atom's specific internal energy below -c0^2 / 2, or, as
// now, the tungsten compressed past the Hugoniot limit at step 117: the metals' spall
// strengths bound the tension, so no density goes negative), and the stop names the
// missing viscosity rather than the time step.
TEST(LmpInterfaceDynamics, ImpactWithoutViscosityRunsOrStopsNamingIt)
{
  const std::string dir = dsph_test::work_dir("lmp-interface-dynamics");
  const auto run_3d = [&](const std::string& name, const std::string& extra) {
    return dsph_test::run_lmp(
        2, dir, name,
        "variable dx string 0.5e-3\nvariable nx_plate string 16\nvariable ny_plate string 8\nvariable nx_rod "
        "string 8\nvariable ny_rod string 16\nvariable extra string \"" +
            extra + "\"\nvariable out string " + dir + "\n" +
            dsph_test::include_example("multilayer-impact/in.impact-3d"));
  };
  const auto defaults = run_3d("no-viscosity", "");
  ASSERT_EQ(defaults.status, 0) << defaults.output;
  ASSERT_NE(defaults.output.find("Fix halt condition"), std::string::npos) << defaults.output;
  const auto rows = thermo_rows(defaults.output);
  ASSERT_GT(rows.size(), 5u);
  double worst = 0.0, emin = 0.0;
  for (const auto& r : rows) {
    worst = std::max(worst, std::fabs(r.etot - rows.front().etot) / rows.front().etot);
    emin = std::min(emin, r.emin);
  }
  std::printf(
      "measured: problem A 3D without viscosity: t = %.3g s, energy change %.3g, lowest esph %.3g J, rod "
      "at %.4g m/s\n",
      rows.back().time, worst, emin, rows.back().rod_vy);
  EXPECT_LT(worst, 1e-10);
  EXPECT_GT(emin, -1e-12 * rows.back().esum);

  // (With the defaults' acoustic interface stress work_split own runs to the end too; with
  // the product form between the metals it does not.)
  const auto run = run_3d("no-viscosity-own", "work_split own stress_form product");
  EXPECT_NE(run.status, 0) << run.output;
  const auto at = run.output.find("ERROR: ");
  ASSERT_NE(at, std::string::npos) << run.output;
  const std::string error = run.output.substr(at, run.output.find('\n', at) - at);
  std::printf("measured: %s\n", error.c_str());
  EXPECT_TRUE(error.find("has specific internal energy") != std::string::npos ||
              error.find("Hugoniot limit") != std::string::npos)
      << error;
  EXPECT_NE(error.find("the time step was within the stable step, and pair dsph has no artificial viscosity "
                       "(viscosity 0 0, the default), which a shock or an impact needs: set e.g. viscosity 1.0 "
                       "1.0 in pair_style dsph"),
            std::string::npos)
      << error;
}

TEST(LmpInterfaceDynamics, UnsafeStressFormsAcrossALargeJumpWarn)
{
  const std::string root = DSPH_SOURCE_DIR;
  const std::string dir = dsph_test::work_dir("lmp-interface-dynamics/squared-warning");
  // The output of `run 0` on the two Tait fluids of problem B with `pair_style`.
  const auto set_up = [&](const std::string& name, const std::string& pair_style) {
    const auto run = dsph_test::run_lmp(
        1, dir, name,
        "units lj\natom_style sph\ndimension 2\nboundary p p p\nlattice sq 1.0\nregion box block 0 10 0 4 -0.5 "
        "0.5\ncreate_box 2 box\ncreate_atoms 1 box\nset type 1 sph/rho 1.0\nmass * 1.0\n" +
            pair_style + "\npair_coeff * * " + root +
            "/potentials/wave-interface-lj.dsph light heavy\nfix int all dsph\nfix 2d all enforce2d\nrun 0\n");
    EXPECT_EQ(run.status, 0) << run.output;
    return run.output;
  };
  const std::string squared = set_up("squared", "pair_style dsph 2.6 stress_form squared");
  EXPECT_NE(squared.find("WARNING: Pair style dsph stress_form squared with materials light and heavy"),
            std::string::npos)
      << squared;
  // product at dsph's bonded interface (impedance ratio 4): a mode grows; with cspm it does not.
  const std::string product = set_up("product", "pair_style dsph 2.6 interface dsph stress_form product");
  EXPECT_NE(product.find("WARNING: Pair style dsph stress_form product with interface dsph and materials light "
                         "and heavy bonded (reference impedance ratio 4 > 2)"),
            std::string::npos)
      << product;
  const std::string cspm_product = set_up("cspm-product", "pair_style dsph 2.6 interface cspm stress_form product");
  EXPECT_EQ(cspm_product.find("WARNING: Pair style dsph"), std::string::npos) << cspm_product;
  const std::string quiet = set_up("auto", "pair_style dsph 2.6");
  EXPECT_EQ(quiet.find("WARNING: Pair style dsph"), std::string::npos) << quiet;
  const std::string mass_sum =
      set_up("mass-sum", "pair_style dsph 2.6 interface isph density summation summation_form mass");
  EXPECT_NE(mass_sum.find("WARNING: Pair style dsph summation_form mass with materials light and heavy"),
            std::string::npos)
      << mass_sum;
}

// ---------------------------------------------------------------------------------------
// examples/contact-rebound: an elastic steel disc at 5 m/s onto an aluminium plate (2D, far
// below yield).  With `contact yes` the bodies only push on each other: the disc comes back
// and, once apart, no force at all acts between them.  Bonded (the default) the plate holds
// the disc with tensile forces.

namespace {

// Time, the lowest single-atom esph, the moving body's mean velocity and the force on it
// (thermo columns 1, 6, 7 and 9 of the contact-rebound inputs, whose thermo has 12 columns
// and `force_column` in its header).
struct ContactRow {
  double time, emin, velocity, force;
};

std::vector<ContactRow> run_contact_example(const std::string& input, const std::string& contact,
                                            const std::string& variables, const std::string& force_column)
{
  const std::string dir = dsph_test::work_dir("lmp-interface-dynamics/" + input + "-contact-" + contact);
  const std::string script = variables + "variable extra string \"viscosity 0.1 0.0 artificial_stress 0.3 contact " +
                             contact + "\"\n" + dsph_test::include_example("contact-rebound/" + input);
  const auto run = dsph_test::run_lmp(1, dir, input, script);
  EXPECT_EQ(run.status, 0) << run.output;
  std::vector<ContactRow> rows;
  for (const auto& v : thermo_table(run.output, force_column, 12)) rows.push_back({v[1], v[6], v[7], v[9]});
  return rows;
}

std::vector<ContactRow> run_disc(const std::string& contact)
{
  return run_contact_example("in.disc-plate", contact, "variable dx string 1.0e-3\nvariable t_end string 130e-6\n",
                             "c_fdisc");
}

}  // namespace

TEST(LmpInterfaceDynamics, DiscReboundsWithContactAndSticksBonded)
{
  const auto rows = run_disc("yes");
  ASSERT_GT(rows.size(), 20u);
  // Parted: the first output after the peak force with no force between the bodies.
  const auto parted_at = [](const std::vector<ContactRow>& rows, double& peak) {
    peak = 0.0;
    double peak_time = 0.0;
    for (const auto& r : rows)
      if (r.force > peak) {
        peak = r.force;
        peak_time = r.time;
      }
    for (const auto& r : rows)
      if (r.time > peak_time && std::fabs(r.force) < 1e-9 * peak) return r.time;
    return -1.0;
  };
  double peak = 0.0, pull_after = 0.0, push_after = 0.0;
  const double parted = parted_at(rows, peak);
  for (const auto& r : rows)
    if (parted >= 0.0 && r.time >= parted) {
      pull_after = std::min(pull_after, r.force);
      push_after = std::max(push_after, r.force);
    }
  std::printf(
      "measured: disc at 5 m/s, contact yes: rebounds at %.4f m/s, contact force peak %.4g N, parted at %.3g "
      "s; after that the largest pull %.3g N and push %.3g N (grazing as the plate rings)\n",
      rows.back().velocity, peak, parted, pull_after, push_after);
  EXPECT_GT(rows.back().velocity, 0.1);
  EXPECT_GT(parted, 0.0);
  EXPECT_GT(pull_after, -1e-9 * peak);

  const auto bonded = run_disc("no");
  ASSERT_GT(bonded.size(), 20u);
  double pull = 0.0, bonded_peak = 0.0;
  for (const auto& r : bonded) pull = std::min(pull, r.force);
  const double bonded_parted = parted_at(bonded, bonded_peak);
  std::printf(
      "measured: disc at 5 m/s, bonded: ends at %.4f m/s, largest pull of the plate on the disc %.4g N, "
      "parted: %s\n",
      bonded.back().velocity, pull, bonded_parted < 0.0 ? "never" : "yes");
  EXPECT_LT(bonded_parted, 0.0);
  EXPECT_LT(pull, -0.01 * bonded_peak);

  // The atoms on the contact hold nothing when the disc lands, and the pairs' work of the
  // squared form with DSPH's gradients is not their own compression's: work_split auto
  // covers what an atom lacks from its neighbours' energy (without that -0.57 J/m bonded
  // and -0.50 J/m with contact, against the disc's 7.7 J/m of kinetic energy).
  for (const auto* run : {&rows, &bonded}) {
    double emin = 0.0;
    for (const auto& r : *run) emin = std::min(emin, r.emin);
    std::printf("measured: disc at 5 m/s, contact %s: lowest single-atom esph %.3g J/m\n", run == &rows ? "yes" : "no",
                emin);
    EXPECT_GT(emin, -1e-12);
  }
}

// fix dsph adjust_dt gives a step the stable time step of the forces before it, and
// cover_shortfalls predicts an atom's energy over the step with the time step of its forces:
// where the step then grows (a short step after a transient, or a user's small timestep
// under adjust_dt), fix dsph's first half kick covers what the longer step takes.  The disc
// on the plate, halfway through the landing (atoms on the contact at zero), continued from
// timestep 1e-13 s: the first step takes the stable 7.4e-8 s (without the kick's cover the
// lowest esph was -1.1e-6 J/m with contact and -3.5e-8 J/m bonded).
TEST(LmpInterfaceDynamics, TimeStepGrowingUnderAdjustDtKeepsEveryAtomAboveZero)
{
  for (const std::string contact : {"yes", "no"}) {
    const std::string dir = dsph_test::work_dir("lmp-interface-dynamics/dt-jump-" + contact);
    const std::string script =
        "variable dx string 1.0e-3\nvariable t_end string 45e-6\n"
        "variable extra string \"viscosity 0.1 0.0 artificial_stress 0.3 contact " +
        contact + "\"\n" + dsph_test::include_example("contact-rebound/in.disc-plate") +
        "unfix stop\ntimestep 1e-13\nthermo 1\nrun 20\n";
    const auto run = dsph_test::run_lmp(1, dir, "in.disc-plate", script);
    ASSERT_EQ(run.status, 0) << run.output;
    const auto rows = thermo_table(run.output, "c_fdisc", 12);
    ASSERT_GT(rows.size(), 20u);
    const auto& last = rows.back();
    double emin = 0.0, worst = 0.0;
    for (const auto& r : rows) {
      emin = std::min(emin, r[6]);
      worst = std::max(worst, std::fabs(r[5] - rows.front()[5]) / rows.front()[5]);
    }
    std::printf(
        "measured: disc at 5 m/s, contact %s, continued from timestep 1e-13 s under adjust_dt: time step %.3g s at "
        "the end, lowest single-atom esph %.3g J/m, worst relative energy change %.3g\n",
        contact.c_str(), last[2], emin, worst);
    EXPECT_GT(last[2], 1e-8);  // the step took the stable time step
    EXPECT_GT(emin, -1e-12);
    EXPECT_LT(worst, 1e-10);
  }
}

// examples/contact-rebound/in.bar-impact: an aluminium striker (10 mm) at 5 m/s onto a steel
// bar end on, uniaxial strain, against the one-dimensional elastic-wave solution.  Z = rho
// c_L with c_L^2 = c0^2 + 4 G / (3 rho0) (metals.dsph): Z_Al = 2703 x 6408.8, Z_steel =
// 7830 x 5899.6; contact stress Z1 Z2 v0 / (Z1 + Z2) = 62.99 MPa, contact 2 L1 / c1 = 3.121
// us, striker after v0 (Z1 - Z2) / (Z1 + Z2) = -2.273 m/s.  With contact yes the striker
// parts at that time and nothing pulls after; bonded the bar holds it.

namespace {

std::vector<ContactRow> run_bar(const std::string& contact)
{
  return run_contact_example("in.bar-impact", contact, "variable t_end string 10e-6\nvariable thermo_every string 1\n",
                             "c_fstriker");
}

}  // namespace

TEST(LmpInterfaceDynamics, StrikerPartsFromTheBarAsElasticWavesSay)
{
  constexpr double kStress = 62.99e6, kContact = 3.121e-6, kVelocityAfter = -2.273, kWidth = 3.0e-3;
  for (const std::string contact : {"yes", "no"}) {
    const auto rows = run_bar(contact);
    ASSERT_GT(rows.size(), 100u) << contact;
    // The contact stress: the mean push over the middle half of the contact, over the width.
    double push_sum = 0.0;
    int count = 0;
    for (const auto& r : rows)
      if (r.time > 0.25 * kContact && r.time < 0.75 * kContact) {
        push_sum += -r.force;
        ++count;
      }
    const double stress = push_sum / count / kWidth;
    // The release: the last time the push exceeds half the contact force; after it, the
    // largest pull (positive force on the striker).
    double released = 0.0, pull = 0.0;
    for (const auto& r : rows)
      if (-r.force > 0.5 * stress * kWidth) released = r.time;
    for (const auto& r : rows)
      if (r.time > released) pull = std::max(pull, r.force);
    std::printf(
        "measured: striker on bar, contact %s: contact stress %.4g MPa (theory 62.99), released at %.4g us "
        "(theory 3.121), striker at %.4f m/s (theory -2.273), largest pull after %.3g N/m\n",
        contact.c_str(), stress / 1e6, released * 1e6, rows.back().velocity, pull);
    EXPECT_NEAR(stress, kStress, 0.03 * kStress) << contact;
    if (contact == "yes") {
      EXPECT_NEAR(released, kContact, 0.05 * kContact);
      EXPECT_NEAR(rows.back().velocity, kVelocityAfter, 0.02 * std::fabs(kVelocityAfter));
      EXPECT_LT(pull, 1e-9 * stress * kWidth);
    } else {
      // Bonded: the returning tension crosses the interface; the bar pulls the striker back.
      EXPECT_GT(pull, 0.3 * stress * kWidth);
      EXPECT_GT(rows.back().velocity, 0.5 * kVelocityAfter);
    }
  }
}

// Two runs continue one exactly where the pressure depends on the energy (Mie-Grueneisen):
// examples/wave-interface/in.wave-metal splits its run at t_kink, and the ghosts (periodic
// images across the strip) must see the energy the set-up forces use.  t_kink = 0 (a run 0
// first, then the whole run) against a split half-way: the same final state.
TEST(LmpInterfaceDynamics, TwoRunsEqualOneWithEnergyDependentPressure)
{
  std::vector<std::vector<double>> finals[2];
  const char* kinks[2] = {"0", "1.0e-6"};
  for (int k = 0; k < 2; ++k) {
    const std::string dir = dsph_test::work_dir(std::string("lmp-interface-dynamics/two-runs-") + std::to_string(k));
    const std::string script = std::string("variable dx string 1.0e-3\nvariable mode string dsph\n") +
                               "variable m1 string steel_4340_epp\nvariable m2 string aluminium_6061_t6_epp\n"
                               "variable rho1 string 7830.0\nvariable rho2 string 2703.0\n"
                               "variable t_end string 2.0e-6\nvariable t_kink string " +
                               kinks[k] + "\nvariable out string " + dir + "\n" +
                               dsph_test::include_example("wave-interface/in.wave-metal");
    std::remove((dir + "/wave-final.dump").c_str());
    const auto run = dsph_test::run_lmp(1, dir, "metal", script);
    ASSERT_EQ(run.status, 0) << run.output;
    finals[k] = dsph_test::read_dump_rows(dir + "/wave-final.dump");
  }
  ASSERT_EQ(finals[0].size(), finals[1].size());
  ASSERT_GT(finals[0].size(), 100u);
  double worst = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < finals[0].size(); ++i) {
    worst = std::max(worst, std::fabs(finals[0][i][3] - finals[1][i][3]));  // vx
    scale = std::max(scale, std::fabs(finals[0][i][3]));
  }
  std::printf("measured: metal pulse, one run against two: largest vx difference %.3g (largest vx %.3g)\n", worst,
              scale);
  EXPECT_LT(worst, 1e-12 * scale);
}

// A bonded steel/aluminium interface (density ratio 2.9) carries the elastic pulse of
// examples/wave-interface back and forth for 60 us (the strip is periodic in x, so the pulse
// crosses the interface and its periodic image twice): with the defaults no mode grows.
// The plane pulse has no transverse motion, so its largest |v_y| is round-off; with the
// product form between the two metals a mode grows from it at about c / (25 h) until it
// spoils the run (docs/choices.md, "A stable bonded interface").
TEST(LmpInterfaceDynamics, BondedSteelAluminiumCarriesAPulseWithoutGrowingAMode)
{
  for (const char* mode : {"dsph", "adaptive"}) {
    const std::string name = std::string("steel-aluminium-60us-") + mode;
    const std::string dir = dsph_test::work_dir("lmp-interface-dynamics/" + name);
    const std::string script = std::string("variable dx string 0.5e-3\nvariable mode string ") + mode +
                               "\nvariable m1 string steel_4340_epp\nvariable m2 string aluminium_6061_t6_epp\n"
                               "variable rho1 string 7830.0\nvariable rho2 string 2703.0\n"
                               "variable t_end string 60.0e-6\nvariable t_kink string 3.878e-6\n"
                               "variable out string " +
                               dir + "\n" + dsph_test::include_example("wave-interface/in.wave-metal");
    const auto run = dsph_test::run_lmp(1, dir, name, script);
    ASSERT_EQ(run.status, 0) << run.output;
    // step time ke esum etot de emin interfaces vy_max
    const auto rows = thermo_table(run.output, "c_vy_max", 9);
    ASSERT_GT(rows.size(), 10u) << run.output;
    double vy_max = 0.0, worst_de = 0.0;
    for (const auto& row : rows) {
      vy_max = std::max(vy_max, row[8]);
      worst_de = std::max(worst_de, std::fabs(row[5]));
    }
    std::printf(
        "measured: steel/aluminium pulse, %s, 60 us: largest |v_y| %.3g m/s (pulse 1 m/s), largest energy "
        "change %.3g, interface atoms %g\n",
        mode, vy_max, worst_de, rows.back()[7]);
    EXPECT_LT(vy_max, 1e-8) << mode;
    EXPECT_LT(worst_de, 1e-10) << mode;
    EXPECT_GT(rows.back()[7], 0.0) << mode;  // the interface is there (DSPH's terms act)
  }
}

// Velocity noise (1e-3 m/s, random in x and y) on a bonded interface between two metals at
// rest, no artificial viscosity, 0.125 mm, for 40 us (about 3700 steps): with the defaults
// the noise stays at its level or decays and no energy is drawn out of the atoms (the sum of
// esph stays >= 0), for copper/steel (nearly equal impedances) and tungsten/steel (2.2:1).
// Without the interface traction's velocity terms (interface_dissipation 0) DSPH's bonded
// interface pumps internal energy into the noise until the run breaks down (copper/steel at
// 40 us: kinetic energy x8e8 with dsph, x2e5 with adaptive; docs/choices.md, "Interface
// dissipation").
TEST(LmpInterfaceDynamics, BondedInterfacesDampNoiseInsteadOfPumpingIt)
{
  const std::string root = DSPH_SOURCE_DIR;
  struct Pair {
    const char *name, *m1, *m2;
    double rho1, rho2;
  };
  const Pair pairs[] = {{"copper-steel", "copper_epp", "steel_4340_epp", 8930.0, 7830.0},
                        {"tungsten-steel", "tungsten_epp", "steel_4340_epp", 19300.0, 7830.0}};
  const auto run_noise = [&](const Pair& pair, const std::string& mode, const std::string& extra) {
    const std::string name = std::string("noise-") + pair.name + "-" + mode + (extra.empty() ? "" : "-undamped");
    const std::string dir = dsph_test::work_dir("lmp-interface-dynamics/" + name);
    const std::string script =
        "units si\natom_style sph\natom_modify map array\ndimension 2\nboundary p p p\n"
        "variable dx equal 1.25e-4\nlattice sq ${dx} origin 0.5 0.5 0.0\n"
        "region box block 0 $(80*v_dx) 0 $(6*v_dx) $(-0.5*v_dx) $(0.5*v_dx) units box\ncreate_box 2 box\n"
        "region left block 0 $(40*v_dx) INF INF INF INF units box\n"
        "region right block $(40*v_dx) INF INF INF INF INF units box\n"
        "create_atoms 1 region left\ncreate_atoms 2 region right\n"
        "mass 1 $(" +
        std::to_string(pair.rho1) + "*v_dx*v_dx)\nmass 2 $(" + std::to_string(pair.rho2) +
        "*v_dx*v_dx)\nset type 1 sph/rho " + std::to_string(pair.rho1) + "\nset type 2 sph/rho " +
        std::to_string(pair.rho2) +
        "\nvariable ux atom 1e-3*random(-1,1,4711)\nvariable uy atom 1e-3*random(-1,1,4712)\n"
        "velocity all set v_ux v_uy 0.0 units box\n"
        "pair_style dsph $(2.6*v_dx) interface " +
        mode + " " + extra + "\npair_coeff * * " + root + "/potentials/metals.dsph " + pair.m1 + " " + pair.m2 +
        "\nneighbor $(0.3*v_dx) bin\nneigh_modify every 1 delay 0 check yes\n"
        "fix int all dsph cfl 0.3\nfix 2d all enforce2d\n"
        "compute e all property/atom esph\ncompute esum all reduce sum c_e\n"
        "variable etot equal ke+c_esum\ntimestep 1e-9\nrun 0\nvariable dt equal f_int[4]\ntimestep ${dt}\n"
        "thermo_style custom step time ke c_esum v_etot\nthermo_modify norm no format float %.10g\n"
        "thermo 200\nrun $(floor(40e-6/v_dt))\n";
    const auto run = dsph_test::run_lmp(1, dir, name, script);
    return std::make_pair(run.status, run.output);
  };
  for (const Pair& pair : pairs)
    for (const std::string mode : {"dsph", "adaptive"}) {
      const auto [status, output] = run_noise(pair, mode, "");
      ASSERT_EQ(status, 0) << output;
      const auto rows = thermo_table(output, "v_etot", 5);  // step time ke esum etot
      ASSERT_GT(rows.size(), 15u) << output;
      double ke_max = 0.0, esum_min = 0.0, worst_de = 0.0;
      for (std::size_t k = 1; k < rows.size(); ++k) {
        ke_max = std::max(ke_max, rows[k][2]);
        esum_min = std::min(esum_min, rows[k][3]);
        worst_de = std::max(worst_de, std::fabs(rows[k][4] - rows[0][4]) / rows[0][4]);
      }
      const double ke0 = rows.front()[2];
      std::printf(
          "measured: noise on a bonded %s interface, %s, 40 us: kinetic energy %.3g at the end, largest %.3g "
          "(start %.3g), lowest sum of esph %.3g, energy change %.2g\n",
          pair.name, mode.c_str(), rows.back()[2], ke_max, ke0, esum_min, worst_de);
      EXPECT_LT(ke_max, 1.05 * ke0) << pair.name << " " << mode;
      EXPECT_LT(rows.back()[2], 0.5 * ke0) << pair.name << " " << mode;
      EXPECT_GE(esum_min, -1e-6 * ke0) << pair.name << " " << mode;
      EXPECT_LT(worst_de, 1e-6) << pair.name << " " << mode;
    }
  // The case that would break: copper/steel without the terms.
  for (const std::string mode : {"dsph", "adaptive"}) {
    const auto [status, output] = run_noise(pairs[0], mode, "interface_dissipation 0");
    const auto rows = thermo_table(output, "v_etot", 5);
    ASSERT_GT(rows.size(), 2u) << output;
    double ke_max = 0.0;
    for (const auto& row : rows) ke_max = std::max(ke_max, row[2]);
    std::printf(
        "measured: noise on a bonded copper-steel interface, %s, interface_dissipation 0: largest kinetic "
        "energy %.3g (start %.3g)\n",
        mode.c_str(), ke_max, rows.front()[2]);
    EXPECT_GT(ke_max, 100.0 * rows.front()[2]) << mode;
  }
}
