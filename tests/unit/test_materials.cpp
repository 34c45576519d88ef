// Material models (src/dsph_materials.h): equations of state, sound speeds, the Jaumann
// stress update with radial return, Johnson-Cook, and the parameter-file reader with its
// error messages.  The shipped potentials/*.dsph files are parsed too.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "dsph_materials.h"

namespace {

using dsph::Material;
using dsph::MaterialFileError;
using Eigen::Matrix3d;

// potentials/ at the repository root, found from this file's path (tests/unit/...).
std::string potentials_dir()
{
  std::string here = __FILE__;
  const std::string marker = "tests/unit/test_materials.cpp";
  return here.substr(0, here.size() - marker.size()) + "potentials/";
}

Material parse_one(const std::string& text)
{
  return dsph::parse_material_text(text, "test.dsph").at(0);
}

Material water()
{
  return parse_one("units si\nmaterial water\n density 1000\n eos tait\n sound_speed 1480\n strength none\n");
}

Material copper_epp()
{
  return parse_one(
      "units si\nmaterial cu\n density 8930\n eos mie_gruneisen\n sound_speed 3940\n hugoniot_slope 1.489\n"
      " gruneisen 2.02\n strength elastic_plastic\n shear_modulus 47.7e9\n yield_stress 120e6\n");
}

Material copper_jc(bool thermal)
{
  std::string text =
      "units si\nmaterial cu\n density 8930\n eos mie_gruneisen\n sound_speed 3940\n hugoniot_slope 1.489\n"
      " gruneisen 2.02\n strength johnson_cook\n shear_modulus 46e9\n jc_A 90e6\n jc_B 292e6\n jc_n 0.31\n"
      " jc_C 0.025\n";
  if (thermal) text += " jc_m 1.09\n room_temperature 294\n melt_temperature 1356\n specific_heat 383\n";
  return parse_one(text);
}

double frob(const Matrix3d& a)
{
  return std::sqrt(a.cwiseProduct(a).sum());
}

Matrix3d dev(const Matrix3d& a)
{
  return a - a.trace() / 3.0 * Matrix3d::Identity();
}

// --- Equations of state ------------------------------------------------------------------

TEST(MaterialEos, TaitIsZeroAtRho0AndMatchesFormulaAtOnePercent)
{
  const Material m = water();
  EXPECT_DOUBLE_EQ(m.tait_B(), 1000.0 * 1480.0 * 1480.0 / 7.0);
  EXPECT_EQ(dsph::pressure(m, 1000.0, 0.0), 0.0);
  const double b = 1000.0 * 1480.0 * 1480.0 / 7.0;
  const double expected = b * (std::pow(1.01, 7.0) - 1.0);  // about 22.6 MPa
  EXPECT_NEAR(dsph::pressure(m, 1010.0, 0.0), expected, 1e-9 * expected);
  EXPECT_NEAR(expected, 2.2572e7, 1e4);
  // Energy does not enter a barotropic EOS.
  EXPECT_DOUBLE_EQ(dsph::pressure(m, 1010.0, 5e5), dsph::pressure(m, 1010.0, 0.0));
}

TEST(MaterialEos, TaitBackgroundPressureAndSoundSpeed)
{
  const Material m = parse_one(
      "units si\nmaterial w\n density 1000\n eos tait\n sound_speed 10\n gamma 7\n background_pressure 250\n"
      " strength none\n");
  EXPECT_DOUBLE_EQ(dsph::pressure(m, 1000.0, 0.0), 250.0);
  EXPECT_DOUBLE_EQ(dsph::sound_speed(m, 1000.0, 0.0), 10.0);
  // c = c0 (rho/rho0)^((gamma-1)/2)
  EXPECT_NEAR(dsph::sound_speed(m, 1020.0, 0.0), 10.0 * std::pow(1.02, 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(m.reference_sound_speed(), 10.0);
}

// Whole exponents take repeated products instead of pow: the same pressure to a few ulp,
// for exponents from 1 to 16 and a fractional one (which keeps pow); and pressure and
// sound speed from one evaluation equal the separate calls.
TEST(MaterialEos, TaitWholeAndFractionalExponentsMatchPow)
{
  for (const char* gamma : {"1", "2", "7", "11", "16", "7.5"}) {
    const Material m =
        parse_one(std::string("units si\nmaterial w\n density 1000\n eos tait\n sound_speed 10\n gamma ") + gamma +
                  "\n strength none\n");
    for (double rho : {700.0, 999.0, 1000.0, 1013.7, 1300.0}) {
      const double expected = m.tait_B() * (std::pow(rho / 1000.0, m.eos.gamma) - 1.0);
      EXPECT_NEAR(dsph::pressure(m, rho, 0.0), expected, 1e-14 * m.tait_B() * std::pow(rho / 1000.0, m.eos.gamma))
          << "gamma " << gamma << " rho " << rho;
      double p = 0.0, c = 0.0;
      dsph::pressure_and_sound_speed(m, rho, 0.0, p, c);
      EXPECT_EQ(p, dsph::pressure(m, rho, 0.0));
      EXPECT_EQ(c, dsph::sound_speed(m, rho, 0.0));
    }
  }
}

TEST(MaterialEos, IdealGasPressureAndAdiabaticSoundSpeed)
{
  const Material m = parse_one("units lj\nmaterial gas\n density 1\n eos ideal_gas\n gamma 1.4\n strength none\n");
  EXPECT_DOUBLE_EQ(dsph::pressure(m, 1.0, 2.5), 0.4 * 1.0 * 2.5);
  EXPECT_DOUBLE_EQ(dsph::pressure(m, 0.25, 0.625), 0.4 * 0.25 * 0.625);
  EXPECT_NEAR(dsph::sound_speed(m, 0.25, 0.625), std::sqrt(1.4 * 0.4 * 0.625), 1e-14);
  EXPECT_EQ(m.reference_sound_speed(), 0.0);  // reference_energy defaults to 0
}

TEST(MaterialEos, MieGruneisenZeroAtReferenceAndOnTheHugoniot)
{
  const Material m = copper_epp();
  EXPECT_EQ(dsph::pressure(m, 8930.0, 0.0), 0.0);
  EXPECT_NEAR(dsph::sound_speed(m, 8930.0, 0.0), 3940.0, 1e-9);
  // Rankine-Hugoniot: a shock of particle speed up = 1 km/s into copper at rest has
  // Us = c0 + s up, density rho0 Us / (Us - up), pressure rho0 Us up and specific energy up^2/2.
  // On the Hugoniot the thermal term vanishes, so p(rho, e_H) must equal rho0 Us up.
  const double up = 1000.0, us = 3940.0 + 1.489 * up;
  const double rho = 8930.0 * us / (us - up);
  const double p_h = 8930.0 * us * up;  // 48.4 GPa
  EXPECT_NEAR(dsph::pressure(m, rho, 0.5 * up * up), p_h, 1e-9 * p_h);
  EXPECT_NEAR(p_h, 4.8483e10, 1e7);
  // The thermal part: +Gamma0 rho0 per unit of extra specific energy.
  EXPECT_NEAR(dsph::pressure(m, rho, 0.5 * up * up + 1000.0) - p_h, 2.02 * 8930.0 * 1000.0, 1e-3);
  // Tension: the linear continuation p = rho0 c0^2 eta (1 - Gamma0 eta / 2).
  const double eta = 1.0 - 8930.0 / 8800.0;
  const double k0 = 8930.0 * 3940.0 * 3940.0;
  EXPECT_NEAR(dsph::pressure(m, 8800.0, 0.0), k0 * eta * (1.0 - 1.01 * eta), 1e-6 * std::abs(k0 * eta));
}

TEST(MaterialEos, MieGruneisenSoundSpeedIsTheIsentropicSlope)
{
  const Material m = copper_epp();
  for (double rho : {8000.0, 8930.0, 10000.0, 12000.0}) {
    const double e = 2e4;
    const double p = dsph::pressure(m, rho, e);
    const double h = 1e-3;
    // Along an isentrope de = p / rho^2 drho.
    const double slope =
        (dsph::pressure(m, rho + h, e + p / (rho * rho) * h) - dsph::pressure(m, rho - h, e - p / (rho * rho) * h)) /
        (2.0 * h);
    const double c = dsph::sound_speed(m, rho, e);
    EXPECT_NEAR(c * c, slope, 1e-5 * slope) << "rho " << rho;
  }
}

// Where the internal energy acts on the state, and where it is only a record.
TEST(MaterialEos, EnergyDependentWhereTheEnergyActsOnPressureOrStrength)
{
  EXPECT_FALSE(water().energy_dependent());
  EXPECT_TRUE(
      parse_one("units lj\nmaterial gas\n density 1\n eos ideal_gas\n gamma 1.4\n strength none\n").energy_dependent());
  EXPECT_TRUE(copper_epp().energy_dependent());
  Material cold = copper_epp();
  cold.eos.gamma0 = 0.0;  // p on the Hugoniot alone
  EXPECT_FALSE(cold.energy_dependent());
  Material tait_jc = copper_jc(true);
  tait_jc.eos.type = dsph::EosType::tait;
  EXPECT_TRUE(tait_jc.energy_dependent());  // heated through specific_heat
  tait_jc.strength.specific_heat = 0.0;
  EXPECT_FALSE(tait_jc.energy_dependent());
  Material tait_cold_jc = copper_jc(false);
  tait_cold_jc.eos.type = dsph::EosType::tait;
  EXPECT_FALSE(tait_cold_jc.energy_dependent());
}

// spall_strength bounds the tension of any EOS and leaves compression and the sound speed
// alone: the Mie-Grueneisen copper expanded 5 % (p about -7 GPa) is held at -2 GPa.
TEST(MaterialEos, SpallStrengthBoundsTheTensionOnly)
{
  const Material plain = copper_epp();
  Material limited = plain;
  limited.eos.spall_strength = 2.0e9;
  const double expanded = plain.rho0 / 1.05, compressed = plain.rho0 * 1.05;
  ASSERT_LT(dsph::pressure(plain, expanded, 0.0), -5e9);
  EXPECT_EQ(dsph::pressure(limited, expanded, 0.0), -2.0e9);
  EXPECT_TRUE(limited.at_spall_limit(dsph::pressure(limited, expanded, 0.0)));
  EXPECT_FALSE(plain.at_spall_limit(dsph::pressure(plain, expanded, 0.0)));
  EXPECT_EQ(dsph::pressure(limited, compressed, 0.0), dsph::pressure(plain, compressed, 0.0));
  EXPECT_FALSE(limited.at_spall_limit(dsph::pressure(limited, compressed, 0.0)));
  double p = 0.0, c = 0.0, c_plain = 0.0;
  dsph::pressure_and_sound_speed(limited, expanded, 0.0, p, c);
  dsph::pressure_and_sound_speed(plain, expanded, 0.0, p, c_plain);
  EXPECT_EQ(c, c_plain);
  // The file key, for every eos; it must be positive.
  EXPECT_EQ(parse_one("units si\nmaterial w\n density 1000\n eos tait\n sound_speed 1480\n strength none\n"
                      " spall_strength 1e5\n")
                .eos.spall_strength,
            1e5);
  EXPECT_THROW(parse_one("units si\nmaterial w\n density 1000\n eos tait\n sound_speed 1480\n strength none\n"
                         " spall_strength 0\n"),
               MaterialFileError);
}

TEST(MaterialEos, InvalidStatesThrow)
{
  const Material m = copper_epp();
  EXPECT_THROW(dsph::pressure(m, 0.0, 0.0), std::domain_error);
  EXPECT_THROW(dsph::pressure(m, -1.0, 0.0), std::domain_error);
  EXPECT_THROW(dsph::pressure(m, std::nan(""), 0.0), std::domain_error);
  // Beyond the Hugoniot singularity eta = 1/s.
  EXPECT_THROW(dsph::pressure(m, 8930.0 / (1.0 - 1.0 / 1.489) * 1.01, 0.0), std::domain_error);
}

// --- Deviatoric stress --------------------------------------------------------------------

Material elastic_steel()
{
  return parse_one(
      "units si\nmaterial s\n density 7830\n eos mie_gruneisen\n sound_speed 4569\n hugoniot_slope 1.49\n"
      " gruneisen 2.17\n strength elastic\n shear_modulus 80e9\n");
}

TEST(MaterialStress, PureRotationKeepsTheNormAndRotatesTheStress)
{
  const Material m = elastic_steel();
  Matrix3d s;
  s << 100e6, 30e6, -20e6, 30e6, -40e6, 10e6, -20e6, 10e6, -60e6;
  const double norm0 = frob(s);
  const double vm0 = dsph::von_mises(s);
  Matrix3d W;
  W << 0, -2000.0, 500.0, 2000.0, 0, -300.0, -500.0, 300.0, 0;  // large spin, 1/s
  double eps_p = 0.0;
  const double dt = 1e-4;
  Matrix3d s1 = s;
  for (int step = 0; step < 1000; ++step) dsph::update_deviatoric_stress(m, s1, Matrix3d::Zero(), W, dt, eps_p);
  EXPECT_NEAR(frob(s1), norm0, 1e-12 * norm0);
  EXPECT_NEAR(dsph::von_mises(s1), vm0, 1e-12 * vm0);
  EXPECT_NEAR(s1.trace(), 0.0, 1e-12 * norm0);
  EXPECT_GT(frob(s1 - s), 0.1 * norm0);  // it did rotate
  EXPECT_EQ(eps_p, 0.0);
  // One small step agrees with the Jaumann rate W s - s W to first order.
  Matrix3d s2 = s;
  const double small = 1e-8;
  dsph::update_deviatoric_stress(m, s2, Matrix3d::Zero(), W, small, eps_p);
  const Matrix3d rate = W * s - s * W;
  EXPECT_LT(frob((s2 - s) / small - rate), 1e-4 * frob(rate));
}

TEST(MaterialStress, ElasticShearStepIsTwoGDtDevD)
{
  const Material m = elastic_steel();
  Matrix3d D;
  D << 0.3, 50.0, 0.0, 50.0, -0.1, 0.0, 0.0, 0.0, 0.4;  // with a volumetric part
  Matrix3d s = Matrix3d::Zero();
  double eps_p = 0.0;
  const double dt = 1e-6;
  const dsph::StressUpdate r = dsph::update_deviatoric_stress(m, s, D, Matrix3d::Zero(), dt, eps_p);
  const Matrix3d expected = 2.0 * 80e9 * dt * dev(D);
  EXPECT_LT(frob(s - expected), 1e-12 * frob(expected));
  EXPECT_NEAR(s(0, 1), 2.0 * 80e9 * dt * 50.0, 1e-6);  // 8 MPa of shear
  EXPECT_NEAR(s.trace(), 0.0, 1e-6);
  EXPECT_FALSE(r.yielded);
}

TEST(MaterialStress, RadialReturnLandsOnTheYieldSurface)
{
  const Material m = copper_epp();
  const double G = 47.7e9, sy = 120e6;
  Matrix3d D;
  D << 0.0, 1e4, 0.0, 1e4, 0.0, 0.0, 0.0, 0.0, 0.0;  // pure shear
  Matrix3d s = Matrix3d::Zero();
  double eps_p = 0.01;
  const double dt = 1e-6;
  const Matrix3d trial = 2.0 * G * dt * D;
  const double trial_vm = dsph::von_mises(trial);
  ASSERT_GT(trial_vm, sy);  // about 165 MPa
  const dsph::StressUpdate r = dsph::update_deviatoric_stress(m, s, D, Matrix3d::Zero(), dt, eps_p);
  EXPECT_TRUE(r.yielded);
  EXPECT_NEAR(std::sqrt(1.5 * s.cwiseProduct(s).sum()), sy, 1e-9 * sy);
  const double d_eps = (trial_vm - sy) / (3.0 * G);
  EXPECT_NEAR(r.plastic_strain_increment, d_eps, 1e-15);
  EXPECT_NEAR(eps_p, 0.01 + d_eps, 1e-15);
  EXPECT_NEAR(r.plastic_work, sy * d_eps, 1e-9 * sy * d_eps);
  // The return is radial: same direction as the trial stress.
  EXPECT_LT(frob(s / frob(s) - trial / frob(trial)), 1e-12);
  // Below yield nothing plastic happens.
  Matrix3d s_small = Matrix3d::Zero();
  double eps2 = 0.0;
  const dsph::StressUpdate r2 = dsph::update_deviatoric_stress(m, s_small, 0.5 * D, Matrix3d::Zero(), 1e-7, eps2);
  EXPECT_FALSE(r2.yielded);
  EXPECT_EQ(eps2, 0.0);
}

TEST(MaterialStress, JohnsonCookFlowStressAtKnownPoints)
{
  const Material m = copper_jc(true);
  // eps_p = 0.1, rate 1000/s, room temperature: (90 + 292 0.1^0.31)(1 + 0.025 ln 1000) MPa.
  const double hard = 90e6 + 292e6 * std::pow(0.1, 0.31);
  const double rate = 1.0 + 0.025 * std::log(1000.0);
  EXPECT_NEAR(dsph::flow_stress(m, 0.1, 1000.0, 294.0), hard * rate, 1e-6);
  EXPECT_NEAR(hard * rate, 2.7326e8, 1e5);
  // Below the reference rate the rate term is 1; half-way to melt, (1 - 0.5^1.09).
  EXPECT_NEAR(dsph::flow_stress(m, 0.1, 0.01, 294.0), hard, 1e-6);
  const double half = 0.5 * (294.0 + 1356.0);
  EXPECT_NEAR(dsph::flow_stress(m, 0.1, 1.0, half), hard * (1.0 - std::pow(0.5, 1.09)), 1e-6);
  EXPECT_EQ(dsph::flow_stress(m, 0.1, 1.0, 2000.0), 0.0);
  EXPECT_NEAR(dsph::temperature_from_energy(m, 383.0 * 100.0), 394.0, 1e-12);
  // Without thermal softening the temperature is ignored.
  EXPECT_NEAR(dsph::flow_stress(copper_jc(false), 0.1, 1000.0, 5000.0), hard * rate, 1e-6);
}

TEST(MaterialStress, JohnsonCookReturnSolvesConsistencyWithHardening)
{
  const Material m = copper_jc(false);
  const double G = 46e9;
  Matrix3d D;
  D << 2e4, 0.0, 0.0, 0.0, -1e4, 0.0, 0.0, 0.0, -1e4;  // uniaxial-like deviatoric stretching
  for (double eps0 : {0.0, 0.05, 0.5}) {
    Matrix3d s = Matrix3d::Zero();
    double eps_p = eps0;
    const double dt = 2e-7;
    const double trial_vm = dsph::von_mises(2.0 * G * dt * dev(D));
    const double rate = std::sqrt(2.0 / 3.0 * dev(D).cwiseProduct(dev(D)).sum());  // 2e4 /s
    EXPECT_NEAR(rate, 2e4, 1e-8);
    const dsph::StressUpdate r = dsph::update_deviatoric_stress(m, s, D, Matrix3d::Zero(), dt, eps_p);
    ASSERT_TRUE(r.yielded) << eps0;
    const double sy = dsph::flow_stress(m, eps_p, rate, 0.0);
    EXPECT_NEAR(dsph::von_mises(s), sy, 1e-9 * sy) << eps0;
    // Consistency: trial - 3 G d eps_p = sigma_y(eps_p + d eps_p).
    EXPECT_NEAR(trial_vm - 3.0 * G * r.plastic_strain_increment, sy, 1e-9 * sy) << eps0;
    EXPECT_GT(r.plastic_strain_increment, 0.0);
    EXPECT_NEAR(eps_p, eps0 + r.plastic_strain_increment, 1e-15);
  }
}

TEST(MaterialStress, FluidGetsNewtonianViscousStress)
{
  const Material m =
      parse_one("units si\nmaterial w\n density 1000\n eos tait\n sound_speed 1480\n strength none\n viscosity 1e-3\n");
  Matrix3d D;
  D << 1.0, 2.0, 0.0, 2.0, 0.5, 0.0, 0.0, 0.0, 0.0;
  Matrix3d s = Matrix3d::Constant(7.0);  // no memory: overwritten
  double eps_p = 0.0;
  dsph::update_deviatoric_stress(m, s, D, Matrix3d::Zero(), 1e-3, eps_p);
  EXPECT_LT(frob(s - 2e-3 * dev(D)), 1e-15);
}

// --- Shipped parameter files ----------------------------------------------------------------

TEST(MaterialFile, ShippedFluidsParse)
{
  const std::string path = potentials_dir() + "fluids.dsph";
  const std::vector<Material> mats = dsph::read_material_file(path);
  const Material& w = dsph::find_material(mats, "water", path);
  EXPECT_EQ(w.units, "si");
  EXPECT_EQ(w.eos.type, dsph::EosType::tait);
  EXPECT_DOUBLE_EQ(w.rho0, 1000.0);
  EXPECT_DOUBLE_EQ(w.eos.gamma, 7.0);
  const Material& oil = dsph::find_material(mats, "light_oil", path);
  EXPECT_EQ(oil.eos.type, dsph::EosType::tait);
  EXPECT_LT(oil.rho0, w.rho0);
  const Material& air = dsph::find_material(mats, "air", path);
  EXPECT_EQ(air.eos.type, dsph::EosType::ideal_gas);
  EXPECT_DOUBLE_EQ(air.eos.gamma, 1.4);
  EXPECT_NEAR(air.reference_sound_speed(), 343.2, 0.5);
}

TEST(MaterialFile, ShippedMetalsParse)
{
  const std::string path = potentials_dir() + "metals.dsph";
  const std::vector<Material> mats = dsph::read_material_file(path);
  for (const char* base : {"copper", "steel_4340", "aluminium_6061_t6", "tungsten"}) {
    const Material& jc = dsph::find_material(mats, base, path);
    const Material& epp = dsph::find_material(mats, std::string(base) + "_epp", path);
    EXPECT_EQ(jc.units, "si");
    EXPECT_EQ(jc.eos.type, dsph::EosType::mie_gruneisen) << base;
    EXPECT_EQ(jc.strength.type, dsph::StrengthType::johnson_cook) << base;
    EXPECT_TRUE(jc.strength.thermal_softening) << base;
    EXPECT_EQ(epp.strength.type, dsph::StrengthType::elastic_plastic) << base;
    EXPECT_EQ(jc.eos.c0, epp.eos.c0) << base;
    EXPECT_GT(jc.strength.shear_modulus, 1e10) << base;
    EXPECT_EQ(dsph::pressure(jc, jc.rho0, 0.0), 0.0) << base;
  }
  EXPECT_DOUBLE_EQ(dsph::find_material(mats, "copper", path).strength.jc_B, 292e6);
  EXPECT_DOUBLE_EQ(dsph::find_material(mats, "tungsten_epp", path).strength.yield_stress, 2.2e9);
}

// --- Parse errors -------------------------------------------------------------------------

// Parses `text` as "bad.dsph" and returns the error message (fails if nothing is thrown).
std::string error_of(const std::string& text)
{
  try {
    dsph::parse_material_text(text, "bad.dsph");
  } catch (const MaterialFileError& e) {
    EXPECT_EQ(e.file(), "bad.dsph");
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

const char* kGood = "units si\nmaterial w\n density 1000\n eos tait\n sound_speed 1480\n strength none\n";

void expect_error(const std::string& text, const std::string& where, const std::string& what)
{
  const std::string msg = error_of(text);
  EXPECT_NE(msg.find("bad.dsph"), std::string::npos) << msg;
  EXPECT_NE(msg.find(where), std::string::npos) << "expected '" << where << "' in: " << msg;
  EXPECT_NE(msg.find(what), std::string::npos) << "expected '" << what << "' in: " << msg;
}

TEST(MaterialFile, GoodTextParsesWithCommentsAndBlankLines)
{
  const auto mats = dsph::parse_material_text(
      "# header\n\nunits metal   # trailing\nmaterial a\n  density 2.7 # g/cm^3\n\n  eos tait\n"
      "  sound_speed 5\n  strength none\nmaterial b\n density 1\n eos ideal_gas\n gamma 1.67\n strength none\n",
      "x");
  ASSERT_EQ(mats.size(), 2u);
  EXPECT_EQ(mats[0].units, "metal");
  EXPECT_EQ(mats[1].name, "b");
  EXPECT_DOUBLE_EQ(mats[0].rho0, 2.7);
}

TEST(MaterialFile, ErrorsNameFileLineAndWhatIsAllowed)
{
  expect_error(std::string(kGood) + " densty 3\n", "line 7", "unknown key 'densty'; allowed:");
  expect_error(std::string(kGood) + " viscosity\n", "line 7", "missing value for key 'viscosity'");
  expect_error(std::string(kGood) + " viscosity 1e-3 2\n", "line 7", "exactly one value");
  expect_error("units si\nmaterial w\n density abc\n eos tait\n sound_speed 1480\n strength none\n", "line 3",
               "'abc' of key 'density' is not a finite number");
  expect_error("units si\nmaterial w\n density -5\n eos tait\n sound_speed 1480\n strength none\n", "line 3",
               "'density' must be > 0");
  expect_error("units si\nmaterial w\n density 1000\n eos tait\n sound_speed 0\n strength none\n", "line 5",
               "'sound_speed' must be > 0");
  expect_error("units si\nmaterial w\n density 1000\n eos tait\n sound_speed 1\n strength elastic\n shear_modulus -1\n",
               "line 7", "'shear_modulus' must be > 0");
  expect_error("units si\nmaterial w\n density 1000\n eos stiffened\n", "line 4",
               "unknown eos 'stiffened'; allowed: tait ideal_gas mie_gruneisen");
  expect_error("units si\nmaterial w\n density 1000\n eos tait\n strength plastic\n", "line 5",
               "unknown strength 'plastic'; allowed: none elastic elastic_plastic johnson_cook");
  expect_error(std::string(kGood) + "material w\n density 1\n eos tait\n sound_speed 1\n strength none\n", "line 7",
               "duplicate material 'w' (first defined at line 2)");
  expect_error("units si\nmaterial w\n density 1000\n eos tait\n strength none\n", "line 2",
               "missing required key 'sound_speed'");
  expect_error("units si\nmaterial w\n eos tait\n sound_speed 1\n strength none\n", "line 2",
               "missing required key 'density'");
  expect_error(
      "units si\n\nmaterial cu\n density 8930\n eos mie_gruneisen\n sound_speed 3940\n gruneisen 2\n"
      " strength none\n",
      "line 3", "missing required key 'hugoniot_slope'");
  expect_error(std::string(kGood) + " yield_stress 1e6\n", "line 7", "does not apply to strength none");
  expect_error(std::string(kGood) + " hugoniot_slope 1.5\n", "line 7", "does not apply to eos tait");
  expect_error("units si\nmaterial g\n density 1\n eos ideal_gas\n gamma 1\n strength none\n", "line 5", "must be > 1");
  expect_error("material w\n density 1000\n", "line 1", "no 'units' line");
  expect_error("units furlongs\n", "line 1", "unknown units 'furlongs'; allowed: lj real metal si");
  expect_error(std::string(kGood) + "units si\n", "line 7", "'units' given twice");
  expect_error("units si\n density 1\n", "line 2", "before any 'material NAME' line");
  expect_error(std::string(kGood) + " density 2\n", "line 7", "key 'density' given twice");
  expect_error("units si\n# nothing\n", "bad.dsph", "no 'material NAME' entries");
  expect_error(
      "units si\nmaterial cu\n density 8930\n eos mie_gruneisen\n sound_speed 3940\n hugoniot_slope 1.5\n"
      " gruneisen 2\n strength johnson_cook\n shear_modulus 46e9\n jc_A 90e6\n jc_B 292e6\n jc_n 0.31\n"
      " jc_C 0.025\n jc_m 1.09\n",
      "line 2", "'room_temperature' is missing");
}

TEST(MaterialFile, UnknownMaterialAndMissingFile)
{
  const auto mats = dsph::parse_material_text(kGood, "bad.dsph");
  try {
    dsph::find_material(mats, "mercury", "bad.dsph");
    FAIL() << "no error";
  } catch (const MaterialFileError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.dsph"), std::string::npos) << msg;
    EXPECT_NE(msg.find("no material 'mercury'; materials in this file: w"), std::string::npos) << msg;
  }
  try {
    dsph::read_material_file("/nonexistent/x.dsph");
    FAIL() << "no error";
  } catch (const MaterialFileError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.dsph"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

}  // namespace
