// Hostile inputs in a running simulation (issue 12, section 2), through the LAMMPS library
// interface on one rank: each case, in 2D and 3D and in the interface and density modes where
// it matters, either runs on (every thermo value, dumped value and per-atom x, v, f, rho,
// esph and fix state finite, and the energy kept) or stops with an error that names the
// atom, the step and what to change.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include "hostile_inputs.h"
#include "lammps_session.h"
#include "lammps_test_support.h"
#include "pair_test_support.h"
#include "test_files.h"

using dsph_test::HostileBlock;
using dsph_test::LammpsSession;

namespace {

const char* const kModes[] = {"isph", "cspm", "dsph", "adaptive"};
const char* const kDensities[] = {"continuity", "summation"};

// The folder of the running test (its own, so that ctest -j can run the tests side by side).
std::string test_dir(const std::string& sub = "")
{
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  return dsph_test::work_dir("hostile/" + test + (sub.empty() ? "" : "/" + sub));
}

std::string materials_file()
{
  const std::string path = test_dir() + "/test-lj.dsph";
  dsph_test::write_text(path, dsph_test::test_materials_text());
  return path;
}

struct Outcome {
  std::string error;  // LAMMPS's, empty if none
  std::string log;
  dsph_test::ThermoTables thermo;
  int dump_not_finite = 0;
  std::string bad_atom;  // the first per-atom value that is not finite, if any
  int natoms = 0;
  std::vector<double> rho, fallback;  // by atom ID (index 0 unused)
  std::string restart_error;          // reading back the run's restart file, if any
  std::string restart_bad_atom;       // the first value read back that is not finite
};

// The first atom of session `h` with a value that is not finite (x, v, rho, esph, the
// columns of fix int and, after a run, f), "" if none.
std::string first_not_finite_atom(void* h, bool with_forces = true)
{
  const int nlocal = static_cast<int>(lammps_extract_setting(h, "nlocal"));
  const auto* id = static_cast<const int*>(lammps_extract_atom(h, "id"));
  auto** x = static_cast<double**>(lammps_extract_atom(h, "x"));
  auto** v = static_cast<double**>(lammps_extract_atom(h, "v"));
  auto** f = static_cast<double**>(lammps_extract_atom(h, "f"));
  const auto* rho = static_cast<const double*>(lammps_extract_atom(h, "rho"));
  const auto* esph = static_cast<const double*>(lammps_extract_atom(h, "esph"));
  auto** state = static_cast<double**>(lammps_extract_fix(h, "int", LMP_STYLE_ATOM, LMP_TYPE_ARRAY, 0, 0));
  for (int i = 0; i < nlocal && x && state; ++i) {
    std::vector<double> values = {rho[i], esph[i]};
    for (int a = 0; a < 3; ++a) values.insert(values.end(), {x[i][a], v[i][a], with_forces ? f[i][a] : 0.0});
    values.insert(values.end(), state[i], state[i] + 21);
    for (std::size_t k = 0; k < values.size(); ++k)
      if (!std::isfinite(values[k]))
        return "atom " + std::to_string(id[i]) + " value " + std::to_string(k) + " = " + std::to_string(values[k]);
  }
  return "";
}

// Runs `script` in a fresh instance logging to a file, then checks every per-atom value
// through the library and reads the log and the dump (${dumpfile}).
Outcome run_case(const std::string& name, const std::string& script)
{
  const std::string dir = test_dir(name);
  const std::string log = dir + "/log.lammps", dump = dir + "/atoms.dump", restart = dir + "/state.restart";
  std::remove(dump.c_str());
  std::remove(restart.c_str());
  Outcome out;
  {
    LammpsSession lmp;
    lmp.command("log " + log + "\nvariable dumpfile string " + dump + "\n");
    out.error = lmp.command(script);
    void* h = lmp.handle();
    const int nlocal = static_cast<int>(lammps_extract_setting(h, "nlocal"));
    out.natoms = nlocal;
    const auto* id = static_cast<const int*>(lammps_extract_atom(h, "id"));
    const auto* rho = static_cast<const double*>(lammps_extract_atom(h, "rho"));
    auto** state = static_cast<double**>(lammps_extract_fix(h, "int", LMP_STYLE_ATOM, LMP_TYPE_ARRAY, 0, 0));
    int max_id = 0;
    for (int i = 0; i < nlocal; ++i) max_id = std::max(max_id, id[i]);
    out.rho.assign(max_id + 1, NAN);
    out.fallback.assign(max_id + 1, NAN);
    out.bad_atom = first_not_finite_atom(h);
    for (int i = 0; i < nlocal && state; ++i) {
      out.rho[id[i]] = rho[i];
      out.fallback[id[i]] = state[i][14];
    }
    if (out.error.empty() && state) out.restart_error = lmp.command("write_restart " + restart + "\n");
  }
  // The restart file of a run that finished: atoms and fix int's per-atom state (which the
  // fix of the same ID takes back when it is defined) are finite.  A restart holds no
  // forces (LAMMPS computes them in the next run's set-up).
  if (out.error.empty() && out.restart_error.empty() && std::filesystem::exists(restart)) {
    LammpsSession back;
    out.restart_error = back.command("read_restart " + restart + "\nfix int all dsph\n");
    if (out.restart_error.empty()) out.restart_bad_atom = first_not_finite_atom(back.handle(), false);
  }
  out.log = dsph_test::read_text(log);
  out.thermo = dsph_test::thermo_tables(out.log);
  out.dump_not_finite = dsph_test::not_finite_words(dsph_test::read_text(dump));
  return out;
}

// Nothing in the log's thermo tables, the dump or the restart file is NaN or infinite.
void expect_finite_output(const Outcome& o, const std::string& what)
{
  EXPECT_TRUE(o.thermo.finite) << what << ": " << o.thermo.bad_line;
  EXPECT_EQ(o.dump_not_finite, 0) << what;
  EXPECT_EQ(o.restart_error, "") << what;
  EXPECT_EQ(o.restart_bad_atom, "") << what;
}

// The size of the energies of a run: the largest kinetic plus |internal| energy in it.
double energy_scale(const std::vector<std::vector<double>>& rows)
{
  double scale = 0.0;
  for (const auto& row : rows) scale = std::max(scale, std::fabs(row[2]) + std::fabs(row[3]));
  return scale;
}

// The run finished, everything finite, and kinetic plus internal energy (v_etot) kept in
// every run of the script (to round-off: the integration conserves it exactly).
void expect_runs_on(const Outcome& o, const std::string& what, bool energy_kept = true)
{
  EXPECT_EQ(o.error, "") << what;
  expect_finite_output(o, what);
  EXPECT_EQ(o.bad_atom, "") << what;  // x, v, f, rho, esph and the fix's columns
  ASSERT_FALSE(o.thermo.runs.empty()) << what;
  for (const auto& rows : o.thermo.runs) {
    ASSERT_GE(rows.size(), 2u) << what;
    if (!energy_kept) continue;
    const double first = rows.front()[dsph_test::kEnergyColumn], last = rows.back()[dsph_test::kEnergyColumn];
    EXPECT_LT(std::fabs(last - first), 1e-12 * energy_scale(rows)) << what;
  }
}

void expect_error(const Outcome& o, const std::string& what, std::initializer_list<std::string> parts)
{
  EXPECT_NE(o.error, "") << what;
  for (const auto& part : parts) EXPECT_NE(o.error.find(part), std::string::npos) << what << ": " << o.error;
  expect_finite_output(o, what);
}

std::string case_name(const HostileBlock& b, const std::string& mode, const std::string& density)
{
  return std::to_string(b.dim) + "d " + (b.solid ? "solid " : "fluid ") + mode + " " + density;
}

// Calls run_one(block, interface mode, density mode) for every case: 2D and 3D, fluid and
// solid, each interface mode and each density mode.
template <class RunOne>
void for_every_case(const RunOne& run_one)
{
  for (const int dim : {2, 3})
    for (const bool solid : {false, true})
      for (const char* mode : kModes)
        for (const char* density : kDensities) run_one(HostileBlock{dim, solid}, mode, density);
}

// The lattice site in the middle of the block: (4, 4) in 2D, (2, 2, 2) in 3D, and its atom ID.
std::string middle_site(const HostileBlock& b)
{
  return b.dim == 2 ? "4 4 0" : "2 2 2";
}
int middle_atom(const HostileBlock& b)
{
  return b.dim == 2 ? 45 : 87;
}

// ---------------------------------------------------------------------------------------
// Two atoms at the same position: the pair has no direction, so no force and no gradient
// term between them (grad W = 0 at r = 0); the kernel sums, volumes and interface terms see
// the second atom as one more neighbour.

void expect_coincident_atoms_run_on(int second_type)
{
  for_every_case([&](const HostileBlock& b, const std::string& mode, const std::string& density) {
    const std::string what = case_name(b, mode, density);
    const Outcome o = run_case(
        "coincident", dsph_test::hostile_geometry(b) + "create_atoms " + std::to_string(second_type) + " single " +
                          middle_site(b) + " units box\nset type " + std::to_string(second_type) + " sph/rho " +
                          std::to_string(b.rho0(second_type)) + "\n" + dsph_test::random_velocities(b) +
                          dsph_test::hostile_physics(b, materials_file(), mode, density) + "run 30\n");
    expect_runs_on(o, what);
    EXPECT_EQ(o.natoms, b.dim == 2 ? 101 : 217) << what;
  });
}

TEST(Hostile, CoincidentAtomsOfOneMaterialRunOn)
{
  expect_coincident_atoms_run_on(1);
}

TEST(Hostile, CoincidentAtomsOfTwoMaterialsRunOn)
{
  expect_coincident_atoms_run_on(2);
}

// ---------------------------------------------------------------------------------------
// A bad state at the set-up of a run: the error names the atom, step 0 and the command.

TEST(Hostile, NonPositiveDensityAtSetUpNamesTheAtom)
{
  for (const int dim : {2, 3})
    for (const char* rho : {"0", "-1"})
      for (const char* mode : {"isph", "dsph"})
        for (const char* density : kDensities) {
          const HostileBlock b{dim};
          const Outcome o =
              run_case("rho", dsph_test::hostile_geometry(b) + "set atom 5 sph/rho " + rho + "\n" +
                                  dsph_test::hostile_physics(b, materials_file(), mode, density) + "run 10\n");
          expect_error(o, case_name(b, mode, density),
                       {std::string("atom 5 has non-positive or non-finite density ") + rho + " at step 0",
                        "set atom 5 sph/rho VALUE"});
        }
}

// A kernel support that does not reach past the particle spacing (1 here, the types' mass /
// rho0 a unit volume): the run is refused before it starts, naming the type, its spacing and
// a cutoff that would do.
TEST(Hostile, CutoffNotAboveTheParticleSpacingIsRefused)
{
  for (const int dim : {2, 3})
    for (const char* cutoff : {"0.5", "1"}) {
      const HostileBlock b{dim};
      std::string physics = dsph_test::hostile_physics(b, materials_file(), "dsph", "summation");
      const std::string stock = "pair_style dsph 2.6 ";
      ASSERT_NE(physics.find(stock), std::string::npos);
      physics.replace(physics.find(stock), stock.size(), std::string("pair_style dsph ") + cutoff + " ");
      const Outcome o = run_case("cutoff", dsph_test::hostile_geometry(b) + physics + "run 10\n");
      expect_error(o, std::to_string(dim) + "d cutoff " + cutoff,
                   {std::string("Pair style dsph cutoff ") + cutoff +
                        " (the kernel support radius) is not above the particle spacing 1 of atom type 1",
                    "use a cutoff of 2-3 spacings (e.g. 2.6)"});
    }
}

// Masses are per type (atom_style sph): LAMMPS itself refuses a zero or negative one.
TEST(Hostile, NonPositiveMassIsRefusedByLammps)
{
  for (const char* mass : {"0.0", "-1.0"}) {
    const HostileBlock b{2};
    const Outcome o = run_case("mass", dsph_test::hostile_geometry(b) + "mass 1 " + mass + "\n");
    expect_error(o, mass, {std::string("Invalid atom mass value ") + (mass[0] == '0' ? "0" : "-1") + " for type 1"});
  }
}

// rho = 10 rho0 is beyond the Hugoniot limit of the Mie-Grueneisen EOS (rho0 s / (s - 1) =
// 3 rho0 for s = 1.5).
TEST(Hostile, DensityBeyondTheEosAtSetUpNamesTheAtomAndTheLimit)
{
  for (const int dim : {2, 3})
    for (const char* mode : {"isph", "adaptive"})
      for (const char* density : kDensities) {
        const HostileBlock b{dim, true};
        const Outcome o =
            run_case("eos", dsph_test::hostile_geometry(b) + "set atom 5 sph/rho 80\n" +
                                dsph_test::hostile_physics(b, materials_file(), mode, density) + "run 10\n");
        expect_error(o, case_name(b, mode, density),
                     {"atom 5 (material hard) at step 0", "(density 80) is at or beyond the Hugoniot limit",
                      "densities below rho0 s / (s - 1) = 24", "set atom 5 sph/rho VALUE"});
      }
}

// The Tait EOS has no upper limit, but at rho = 10 rho0 the atom's sound speed is 1000 times
// c0: the fixed time step is 75 times too long, which the fix says at set-up naming the
// atom, and continuity then stops at step 1.  At fix dsph's stable step (adjust_dt) every
// mode runs on: the atom expands, and the energy is kept.
TEST(Hostile, TaitAtTenTimesItsDensityWarnsOrRunsAtTheStableStep)
{
  for (const int dim : {2, 3}) {
    const HostileBlock b{dim};
    const std::string setup = dsph_test::hostile_geometry(b) + "set atom 5 sph/rho 20\n";
    const Outcome fixed =
        run_case("tait", setup + dsph_test::hostile_physics(b, materials_file(), "dsph", "continuity") + "run 10\n");
    EXPECT_NE(fixed.log.find("WARNING: Fix dsph int: at step 0 the time step 0.01 is longer than h / (c + |v|) = "
                             "0.00013 of atom 5"),
              std::string::npos)
        << dim;
    expect_error(fixed, "fixed step", {"at step 1 (must be positive and finite); reduce the time step"});
    for (const char* mode : kModes)
      for (const char* density : kDensities) {
        const Outcome o = run_case(
            "tait",
            setup + dsph_test::hostile_physics(b, materials_file(), mode, density, "", "adjust_dt yes") + "run 40\n");
        expect_runs_on(o, case_name(b, mode, density));
        EXPECT_EQ(o.log.find("WARNING: Fix dsph"), std::string::npos) << case_name(b, mode, density);
      }
  }
}

// ---------------------------------------------------------------------------------------
// A single atom of a material inside another: dsph and adaptive take its own-material sums,
// which hold only itself, so its gradient falls back to CSPM's; its density stays its
// material's.

TEST(Hostile, LoneAtomInAnotherMaterialRunsOn)
{
  for_every_case([&](const HostileBlock& b, const std::string& mode, const std::string& density) {
    const int lone = middle_atom(b);
    const std::string what = case_name(b, mode, density);
    const Outcome o = run_case("lone", dsph_test::hostile_geometry(b) + "set atom " + std::to_string(lone) +
                                           " type 2\nset type 2 sph/rho " + std::to_string(b.rho0(2)) + "\n" +
                                           dsph_test::random_velocities(b) +
                                           dsph_test::hostile_physics(b, materials_file(), mode, density) + "run 30\n");
    expect_runs_on(o, what);
    ASSERT_GT(o.rho.size(), static_cast<std::size_t>(lone)) << what;
    EXPECT_NEAR(o.rho[lone], b.rho0(2), 0.05 * b.rho0(2)) << what;
    const std::string m = mode;
    if (m == "dsph" || m == "adaptive") EXPECT_EQ(o.fallback[lone], 1.0) << what;
  });
}

// ---------------------------------------------------------------------------------------
// Mach 5 and above.  A uniform velocity of 5 times the sound speed (the fluid's c0 = 10, the
// solid's hard c = 5, soft 2.5: Mach 10) added to a random field changes nothing but the
// positions: every operator takes velocity differences.

TEST(Hostile, Mach5TranslationChangesNothingButThePositions)
{
  const auto state = [](const std::string& setup, double shift) {
    LammpsSession lmp;
    EXPECT_EQ(lmp.command("variable dumpfile string " + test_dir() + "/translation.dump\n" + setup +
                          "variable shifted atom vx+" + std::to_string(shift) +
                          "\nvelocity all set v_shifted NULL NULL units box\nrun 20\n"),
              "");
    void* h = lmp.handle();
    const int n = static_cast<int>(lammps_extract_setting(h, "nlocal"));
    auto** v = static_cast<double**>(lammps_extract_atom(h, "v"));
    auto** f = static_cast<double**>(lammps_extract_atom(h, "f"));
    const auto* rho = static_cast<const double*>(lammps_extract_atom(h, "rho"));
    const auto* esph = static_cast<const double*>(lammps_extract_atom(h, "esph"));
    std::vector<double> values;
    for (int i = 0; i < n; ++i)
      values.insert(values.end(), {rho[i], esph[i], v[i][0] - shift, v[i][1], v[i][2], f[i][0], f[i][1], f[i][2]});
    return values;
  };
  for_every_case([&](const HostileBlock& b, const std::string& mode, const std::string& density) {
    const std::string setup = dsph_test::hostile_geometry(b) +
                              "region upper block INF INF 4.5 INF INF INF units box\nset region upper type 2\n"
                              "set type 2 sph/rho " +
                              std::to_string(b.rho0(2)) + "\n" + dsph_test::random_velocities(b) +
                              dsph_test::hostile_physics(b, materials_file(), mode, density) + "undump d\n";
    const auto rest = state(setup, 0.0), moving = state(setup, b.solid ? 25.0 : 50.0);
    ASSERT_EQ(rest.size(), moving.size());
    double worst = 0.0, scale = 0.0;
    for (std::size_t k = 0; k < rest.size(); ++k) {
      worst = std::max(worst, std::fabs(rest[k] - moving[k]));
      scale = std::max(scale, std::fabs(rest[k]));
    }
    EXPECT_LT(worst, 1e-11 * scale) << case_name(b, mode, density);
  });
}

// The two halves of the block collide at 5 times the sound speed each (fluid +-50, solid
// +-25: Mach 5 in hard, 10 in soft).  At the stable step (adjust_dt) the fluid runs on in
// every mode; the solid runs on or stops naming the atom, the step and what to change (dsph
// and adaptive with continuity).  With a fixed step that the fluid's shock makes too long,
// the fix warns naming the atom and the step, and the run blows up: it stops at the step
// whose strain no step can follow, before the fleeing atoms grow the box without bound.
TEST(Hostile, Mach5CollisionsRunOnOrStopNamingTheAtom)
{
  for_every_case([&](const HostileBlock& b, const std::string& mode, const std::string& density) {
    const std::string what = case_name(b, mode, density);
    const std::string speed = b.solid ? "25" : "50";
    const std::string setup =
        dsph_test::hostile_geometry(b) + "region left block INF " + std::to_string(b.sites() / 2 - 0.5) +
        " INF INF INF INF units box\nset region left type 2\nset type 2 sph/rho " + std::to_string(b.rho0(2)) +
        "\ngroup left type 2\ngroup right type 1\n" + "velocity left set " + speed +
        " 0 0 units box\nvelocity right set -" + speed + " 0 0 units box\n";
    const Outcome o =
        run_case("mach", setup + dsph_test::hostile_physics(b, materials_file(), mode, density, "", "adjust_dt yes") +
                             "run 40\n");
    if (!b.solid || o.error.empty()) {
      expect_runs_on(o, what);
    } else {
      expect_error(o, what, {"atom ", " at step ", "time step"});
      std::printf("measured: Mach 5 solid collision, %s: %s\n", what.c_str(), o.error.c_str());
    }
    if (b.solid || b.dim == 3 || mode != "dsph") return;
    const Outcome fixed =
        run_case("mach", setup + dsph_test::hostile_physics(b, materials_file(), mode, density) + "run 40\n");
    EXPECT_NE(fixed.log.find("is longer than h / (c + |v|) = "), std::string::npos) << what;
    EXPECT_NE(fixed.log.find("reduce the time step (fix dsph output f_int[4] is a stable one)"), std::string::npos)
        << what;
    if (!fixed.error.empty())
      expect_error(fixed, what + " fixed step", {"atom ", " step ", "reduce the time step"});
    else
      expect_finite_output(fixed, what + " fixed step");
  });
}

// ---------------------------------------------------------------------------------------
// An atom leaving a non-periodic box through a fixed boundary.

// Calls run_one(block, interface mode, density mode, script) for a fluid block in a box with
// fixed boundaries (2D: f f p, 3D: f f f), dsph and adaptive, each density mode: the script
// sets up the physics with atom 1, on the x lo face, moving out of the box at 40.
template <class RunOne>
void for_every_escaping_atom(const RunOne& run_one)
{
  for (const int dim : {2, 3})
    for (const char* mode : {"dsph", "adaptive"})
      for (const char* density : kDensities) {
        const HostileBlock b{dim, false, dim == 2 ? "f f p" : "f f f"};
        run_one(b, mode, density,
                dsph_test::hostile_geometry(b) + "group one id 1\nvelocity one set -40 0 0 units box\n" +
                    dsph_test::hostile_physics(b, materials_file(), mode, density));
      }
}

// A force that is not finite (here fix addforce's, from step 3 on, on the middle atom) is
// named with the atom and the step in which it came, before the positions take it (LAMMPS
// would then stop with "Non-numeric atom coords" alone).
TEST(Hostile, NonFiniteForceIsNamedWithTheAtomAndTheStep)
{
  for_every_case([&](const HostileBlock& b, const std::string& mode, const std::string& density) {
    const std::string what = case_name(b, mode, density);
    const std::string atom = std::to_string(middle_atom(b));
    // 1e308 * 10 overflows to inf on that atom only (0 * 10 stays 0 on the others).
    const Outcome o = run_case("nonfinite", dsph_test::hostile_geometry(b) + dsph_test::random_velocities(b) +
                                                dsph_test::hostile_physics(b, materials_file(), mode, density) +
                                                "variable push atom (id==" + atom +
                                                ")*(step>=3)*1e308*10\nfix push all addforce v_push 0 0\nrun 30\n");
    expect_error(o, what, {"Fix dsph int: atom " + atom + " of ", "that are not all finite at step 3 (position"});
  });
}

// The stop is this step's: a library caller that catches it, takes the broken atom out and
// runs again is not stopped by the old message.
TEST(Hostile, RunAfterANonFiniteForceStartsClean)
{
  const HostileBlock b{2, true};
  const std::string atom = std::to_string(middle_atom(b));
  LammpsSession lmp;
  const std::string first = lmp.command(
      "variable dumpfile string " + test_dir() + "/atoms.dump\n" + dsph_test::hostile_geometry(b) +
      dsph_test::random_velocities(b) + dsph_test::hostile_physics(b, materials_file(), "dsph", "continuity") +
      "variable push atom (id==" + atom + ")*(step>=3)*1e308*10\nfix push all addforce v_push 0 0\nrun 30\n");
  EXPECT_NE(first.find("Fix dsph int: atom " + atom + " of "), std::string::npos) << first;
  EXPECT_EQ(lmp.command("unfix push\ngroup bad id " + atom + "\ndelete_atoms group bad\nrun 10\n"), "");
  EXPECT_EQ(first_not_finite_atom(lmp.handle()), "");
}

// The error comes at the reneighboring that would lose the atom: walls that put it back
// into the box first (fix wall/reflect at the box faces) are no error.
TEST(Hostile, AtomLeavingTheBoxIsNamedWithItsStep)
{
  for_every_escaping_atom([](const HostileBlock& b, const std::string& mode, const std::string& density,
                             const std::string& setup) {
    const std::string what = case_name(b, mode, density);
    const Outcome o = run_case("lost", setup + "run 60\n");
    expect_error(o, what,
                 {"Fix dsph int: atom 1 left the box through its fixed boundary x lo at step ", "enlarge the box",
                  "thermo_modify lost ignore"});
    const Outcome walled = run_case("lost", setup + "fix wall all wall/reflect xlo EDGE xhi EDGE ylo EDGE yhi EDGE" +
                                                (b.dim == 3 ? " zlo EDGE zhi EDGE" : "") + "\nrun 60\n");
    expect_runs_on(walled, what + " wall", false);  // the wall reverses the atom's momentum
    EXPECT_EQ(walled.natoms, b.dim == 2 ? 100 : 216) << what;
  });
}

TEST(Hostile, AtomsLostWithLostIgnoreRunOn)
{
  for_every_escaping_atom(
      [](const HostileBlock& b, const std::string& mode, const std::string& density, const std::string& setup) {
        const std::string what = case_name(b, mode, density);
        const Outcome o = run_case("lost-ignore", setup + "thermo_modify lost ignore\nrun 60\n");
        expect_runs_on(o, what, false);  // the lost atom takes its energy away
        const auto& rows = o.thermo.runs.back();
        EXPECT_EQ(rows.back()[dsph_test::kAtomsColumn], b.dim == 2 ? 99 : 215) << what;
        EXPECT_EQ(o.natoms, b.dim == 2 ? 99 : 215) << what;
      });
}

// ---------------------------------------------------------------------------------------
// Between runs: atoms deleted and created, the time step changed.

TEST(Hostile, DeleteAndCreateAtomsBetweenRuns)
{
  for (const int dim : {2, 3})
    for (const char* mode : kModes)
      for (const char* density : kDensities) {
        const HostileBlock b{dim};
        const std::string what = case_name(b, mode, density);
        const std::string first = dsph_test::hostile_geometry(b) + dsph_test::random_velocities(b) +
                                  dsph_test::hostile_physics(b, materials_file(), mode, density) +
                                  "run 20\ngroup gone id 1 2 3 50\ndelete_atoms group gone\nrun 20\n"
                                  "create_atoms 2 single 4.5 4.5 " +
                                  (dim == 2 ? "0" : "2.5") + " units box\n";
        // delete_atoms renumbers the atoms (compress yes), create_atoms gives the next ID and
        // leaves the density 0: the next run stops naming the new atom.
        const int created = dim == 2 ? 97 : 213;
        const Outcome without = run_case("delete-create", first + "run 20\n");
        expect_error(without, what,
                     {"atom " + std::to_string(created) + " has non-positive or non-finite density 0 at step 40",
                      "set atom " + std::to_string(created) + " sph/rho VALUE"});
        const Outcome with = run_case("delete-create", first + "set type 2 sph/rho 1.0\nrun 20\n");
        expect_runs_on(with, what);
        EXPECT_EQ(with.thermo.runs.size(), 3u) << what;
        EXPECT_EQ(with.natoms, dim == 2 ? 97 : 213) << what;
      }
}

TEST(Hostile, TimestepChangedBetweenRunsKeepsTheEnergy)
{
  for (const int dim : {2, 3})
    for (const char* mode : kModes)
      for (const char* density : kDensities) {
        const HostileBlock b{dim, dim == 3};
        const std::string what = case_name(b, mode, density);
        const Outcome o = run_case("timestep", dsph_test::hostile_geometry(b) + dsph_test::random_velocities(b) +
                                                   dsph_test::hostile_physics(b, materials_file(), mode, density) +
                                                   "run 20\ntimestep 0.005\nrun 20\ntimestep 0.02\nrun 20\n");
        expect_runs_on(o, what);
        ASSERT_EQ(o.thermo.runs.size(), 3u) << what;
        const double start = o.thermo.runs.front().front()[dsph_test::kEnergyColumn];
        const double end = o.thermo.runs.back().back()[dsph_test::kEnergyColumn];
        EXPECT_LT(std::fabs(end - start), 1e-10 * std::fabs(start)) << what;
      }
}

// ---------------------------------------------------------------------------------------
// fix deform on a periodic box.

// remap x (the default) moves the atoms with the box without a velocity: density summation
// follows (a fluid's pressure comes from it), continuity and the stresses would not.
TEST(Hostile, FixDeformRemapXNeedsSummationOfAFluid)
{
  for (const int dim : {2, 3}) {
    for (const bool solid : {false, true})
      for (const char* density : kDensities) {
        HostileBlock b{dim, solid};
        b.periodic = true;
        const std::string setup = dsph_test::hostile_geometry(b);
        const std::string what = case_name(b, "dsph", density);
        const Outcome o =
            run_case("deform-x", setup + dsph_test::random_velocities(b) +
                                     dsph_test::hostile_physics(b, materials_file(), "dsph", density) +
                                     "variable volume0 equal vol\nvariable rho0 equal " + std::to_string(b.rho0(1)) +
                                     "*${volume0}\nfix grow all deform 1 x scale 1.1 y scale 1.1 remap x\n"
                                     "compute mean all reduce ave c_e[1]\nvariable mean_rho equal c_mean\nrun 40\n"
                                     "variable expected equal v_rho0/vol\nprint \"DENSITY $(v_mean_rho:%.10g) "
                                     "EXPECTED $(v_expected:%.10g)\"\n");
        if (!solid && std::string(density) == "summation") {
          expect_runs_on(o, what);
          const auto at = o.log.rfind("DENSITY ");
          ASSERT_NE(at, std::string::npos) << what;
          double mean = 0.0, expected = 0.0;
          ASSERT_EQ(std::sscanf(o.log.c_str() + at, "DENSITY %lf EXPECTED %lf", &mean, &expected), 2);
          EXPECT_NEAR(mean, expected, 0.03 * expected) << what;  // the lattice sum at the new spacing
        } else {
          expect_error(o, what,
                       {"Fix dsph int with fix deform remap x or remap none",
                        solid ? "does not see" : "density continuity does not see", "use fix deform remap v"});
        }
      }
  }
}

// remap v: the atoms move with the flow in their velocities (velocity ramp), and their
// periodic images with the box edges: the continuity density follows the box exactly and
// the strain rate is the deformation's everywhere, at the periodic boundaries too.
TEST(Hostile, FixDeformRemapVFollowsTheFlowAcrossTheBoundaries)
{
  for (const int dim : {2, 3})
    for (const char* mode : kModes) {
      const int n = dim == 2 ? 10 : 6;
      const std::string z = dim == 2 ? "-0.5 0.5" : "0 " + std::to_string(n);
      const std::string what = std::to_string(dim) + "d " + mode;
      LammpsSession lmp;
      ASSERT_EQ(
          lmp.command("units lj\natom_style sph\natom_modify map array\ndimension " + std::to_string(dim) +
                      "\nboundary p p p\nlattice " + (dim == 2 ? "sq" : "sc") + " 1.0\nregion box block 0 " +
                      std::to_string(n) + " 0 " + std::to_string(n) + " " + z +
                      " units box\ncreate_box 1 box\ncreate_atoms 1 box\nmass 1 2.0\nset type 1 sph/rho 2.0\n"
                      "velocity all ramp vx " +
                      std::to_string(-0.05 * n) + " " + std::to_string(0.05 * n) + " x 0 " + std::to_string(n) +
                      " units box\npair_style dsph 2.6 interface " + mode + "\npair_coeff * * " + materials_file() +
                      " heavy\nfix int all dsph\n" + (dim == 2 ? "fix 2d all enforce2d\n" : "") +
                      "fix grow all deform 1 x erate 0.1 remap v\ntimestep 0.01\nrun 1\n"),
          "");
      void* h = lmp.handle();
      const int nlocal = static_cast<int>(lammps_extract_setting(h, "nlocal"));
      auto** state = static_cast<double**>(lammps_extract_fix(h, "int", LMP_STYLE_ATOM, LMP_TYPE_ARRAY, 0, 0));
      // D_xx = erate at every atom (fix deform's box rate is 0 in a run 0), to isph's
      // lattice error (1 %): across the boundaries the images move with the box.
      double worst_rate = 0.0;
      for (int i = 0; i < nlocal; ++i) worst_rate = std::max(worst_rate, std::fabs(state[i][6] - 0.1));
      EXPECT_LT(worst_rate, 0.002) << what;
      ASSERT_EQ(lmp.command("run 40\n"), "");
      const double volume = lammps_get_thermo(h, "vol");
      const auto* rho = static_cast<const double*>(lammps_extract_atom(h, "rho"));
      const double expected = 2.0 * std::pow(n, dim) / volume;
      double worst = 0.0;
      for (int i = 0; i < nlocal; ++i) worst = std::max(worst, std::fabs(rho[i] - expected));
      EXPECT_LT(worst, 1e-3 * expected) << what;
    }
}

}  // namespace
