// Material models of the DSPH core: equations of state, deviatoric strength with an
// objective (Jaumann) rate and von Mises radial return, and the reader of the
// `potentials/*.dsph` parameter files.  Independent of LAMMPS; `pair_style dsph` maps atom
// types to these materials and calls the free functions per particle.
//
// Conventions: stress is positive in tension, pressure positive in compression, so the
// Cauchy stress is sigma = -p I + s with s the (traceless) deviatoric stress.  All functions
// work on 3x3 tensors; in 2D the out-of-plane rows and columns of D and W are zero and the
// state is plane strain (s_zz is generally non-zero and must be carried).
//
// File format (`potentials/*.dsph`), line oriented, `#` starts a comment, blank lines ignored:
//
//   units si                       # once, before the first material: the LAMMPS unit style
//                                  # (lj real metal si cgs electron micro nano) of all numbers
//   material water                 # starts an entry; name unique within the file
//     density      1000            # rho0, reference density            (required, > 0)
//     eos          tait            # tait | ideal_gas | mie_gruneisen   (required)
//     sound_speed  1480            # c0  (tait, mie_gruneisen: required, > 0)
//     gamma        7               # tait exponent (optional, default 7, > 0);
//                                  # ideal_gas ratio of specific heats (required, > 1)
//     background_pressure 0        # tait only (optional, default 0)
//     reference_energy 2.15e5      # ideal_gas only (optional, >= 0): e for the reference c
//     hugoniot_slope 1.49          # mie_gruneisen s in Us = c0 + s up (required, >= 0)
//     gruneisen     1.99           # mie_gruneisen Gamma0 (required, >= 0)
//     strength     none            # none | elastic | elastic_plastic | johnson_cook (required)
//     viscosity    1.0e-3          # none only: dynamic viscosity (optional, default 0, >= 0)
//     shear_modulus 47.7e9         # elastic, elastic_plastic, johnson_cook (required, > 0)
//     yield_stress  120e6          # elastic_plastic (required, > 0)
//     jc_A jc_B jc_n jc_C          # johnson_cook (required; A > 0, B >= 0, n > 0, C >= 0)
//     jc_strain_rate0 1            # johnson_cook reference strain rate (optional, default 1, > 0)
//     jc_m room_temperature melt_temperature
//                                  # johnson_cook thermal softening (optional, all three or
//                                  # none; m > 0, melt > room > 0)
//     specific_heat 383            # johnson_cook (optional, > 0): T = T_room + e / c_p
//     spall_strength 2.0e9         # any eos (optional, > 0): the pressure never falls below
//                                  # -spall_strength (a hydrodynamic tensile limit)
//
// Keys that do not apply to the chosen eos/strength are errors, so a typo or a value meant
// for another model cannot be silently ignored.
#pragma once

#include <Eigen/Dense>
#include <stdexcept>
#include <string>
#include <vector>

namespace dsph {

enum class EosType { tait, ideal_gas, mie_gruneisen };
enum class StrengthType { none, elastic, elastic_plastic, johnson_cook };

const char* eos_name(EosType type);
const char* strength_name(StrengthType type);
// Parse the file spelling of the names above; false for anything else.
bool parse_eos_type(const std::string& word, EosType& type);
bool parse_strength_type(const std::string& word, StrengthType& type);
// True for the LAMMPS `units` styles (lj real metal si cgs electron micro nano).
bool is_lammps_unit_style(const std::string& word);

struct EquationOfState {
  EosType type = EosType::tait;
  double c0 = 0.0;                   // tait, mie_gruneisen: reference sound speed
  double gamma = 7.0;                // tait exponent, or ideal_gas ratio of specific heats
  double background_pressure = 0.0;  // tait
  double reference_energy = 0.0;     // ideal_gas: specific internal energy for the reference c
  double s = 0.0;                    // mie_gruneisen: Hugoniot slope, Us = c0 + s up
  double gamma0 = 0.0;               // mie_gruneisen: Grueneisen parameter at rho0
  // Any eos: p >= -spall_strength (0: no limit).  A material cannot carry more tension than
  // its spall strength; beyond it voids open.  Without the limit the EOS's tension grows
  // without bound where an impact tears material apart, and the tensile instability of SPH
  // then drives single atoms to any density and energy (docs/choices.md, "Spall strength").
  double spall_strength = 0.0;
};

struct Strength {
  StrengthType type = StrengthType::none;
  double viscosity = 0.0;      // none: dynamic viscosity mu
  double shear_modulus = 0.0;  // G
  double yield_stress = 0.0;   // elastic_plastic: sigma_y
  // Johnson-Cook: sigma_y = (A + B eps_p^n)(1 + C ln(rate/rate0))(1 - T*^m)
  double jc_A = 0.0, jc_B = 0.0, jc_n = 1.0, jc_C = 0.0, jc_m = 1.0;
  double jc_strain_rate0 = 1.0;
  bool thermal_softening = false;  // jc_m, room and melt temperatures were given
  double room_temperature = 0.0;
  double melt_temperature = 0.0;
  double specific_heat = 0.0;  // 0: not given
};

struct Material {
  std::string name;
  std::string units;  // the LAMMPS unit style the numbers are in
  double rho0 = 0.0;
  EquationOfState eos;
  Strength strength;

  // Tait stiffness B = rho0 c0^2 / gamma (zero for the other EOS).
  double tait_B() const;
  // The sound speed at rho0 (and, for the ideal gas, at reference_energy): what a CFL time
  // step or an artificial viscosity uses before a particle has its own state.
  double reference_sound_speed() const;
  bool has_strength() const { return strength.type != StrengthType::none; }
  // Whether the pressure, the sound speed or the flow stress depend on the internal energy
  // (ideal gas, Mie-Grueneisen with Gamma0 != 0, Johnson-Cook heated through specific_heat):
  // where none does, the internal energy is a record that never acts back on the motion.
  bool energy_dependent() const;
  // Whether pressure p is at (or below) the spall limit: the material has failed in tension.
  bool at_spall_limit(double p) const { return eos.spall_strength > 0.0 && p <= -eos.spall_strength; }
};

// Pressure p(rho, e) with e the specific internal energy (energy per mass), at least
// -spall_strength when the material has one.  Throws
// std::domain_error for rho <= 0 or non-finite input, and for Mie-Grueneisen compressions at
// or beyond the Hugoniot singularity 1 - rho0/rho = 1/s.
double pressure(const Material& material, double rho, double specific_internal_energy);
// The adiabatic sound speed sqrt(dp/drho|_s); same domain as pressure().  Never negative:
// where the EOS gives dp/drho|_s < 0 (deep tension) it returns 0.
double sound_speed(const Material& material, double rho, double specific_internal_energy);
// Both from one evaluation of the EOS (what a pair style needs for every atom each step).
// At the spall limit the sound speed is still the EOS's: the speed at which the material
// recompresses, for time steps and artificial viscosity.
void pressure_and_sound_speed(const Material& material, double rho, double specific_internal_energy, double& p,
                              double& c);

// Johnson-Cook flow stress at equivalent plastic strain eps_p, equivalent strain rate
// `strain_rate` (same time unit as the file) and temperature T (ignored without thermal
// softening).  For elastic_plastic returns yield_stress; for none/elastic, +infinity.
double flow_stress(const Material& material, double eps_p, double strain_rate, double temperature);
// T = T_room + e / c_p for Johnson-Cook with specific_heat; T_room otherwise (no heating).
double temperature_from_energy(const Material& material, double specific_internal_energy);

struct StressUpdate {
  double plastic_strain_increment = 0.0;  // d eps_p of this step (>= 0)
  double plastic_work = 0.0;              // dissipated energy per unit volume this step
  double flow_stress = 0.0;               // sigma_y at the end of the step (0 if no yield)
  bool yielded = false;
};

// Advances the deviatoric stress s over dt from the strain rate D = sym(L) and spin
// W = skew(L) (L = grad v, L_ab = d v_a / d x_b):
//   none:            s = 2 mu dev(D) (Newtonian viscous stress, no history);
//   elastic:         objective Jaumann update;
//   elastic_plastic: Jaumann trial stress, then radial return to sqrt(3/2 s:s) = sigma_y;
//   johnson_cook:    the same with sigma_y(eps_p, strain rate, T) solved at the end of step.
// equivalent_plastic_strain is updated in place.  temperature is used only by Johnson-Cook
// with thermal softening (see temperature_from_energy).
StressUpdate update_deviatoric_stress(const Material& material, Eigen::Matrix3d& s, const Eigen::Matrix3d& D,
                                      const Eigen::Matrix3d& W, double dt, double& equivalent_plastic_strain,
                                      double temperature = 0.0);

// von Mises equivalent stress sqrt(3/2 s:s) of a deviatoric tensor.
double von_mises(const Eigen::Matrix3d& s);

// A parse or lookup error; what() names the file and, for parse errors, the line.
class MaterialFileError : public std::runtime_error {
 public:
  MaterialFileError(const std::string& file, int line, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 0 when not tied to a line

 private:
  std::string file_;
  int line_;
};

// Reads every material of a parameter file (format above).  Throws MaterialFileError.
std::vector<Material> read_material_file(const std::string& path);
// The same from text already in memory; `file` is the name used in error messages.
std::vector<Material> parse_material_text(const std::string& text, const std::string& file);
// The material called `name`; throws MaterialFileError listing the names in `file`.
const Material& find_material(const std::vector<Material>& materials, const std::string& name, const std::string& file);

}  // namespace dsph
