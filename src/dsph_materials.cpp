// Material models of the DSPH core; see dsph_materials.h for the conventions and the file
// format.
#include "dsph_materials.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace dsph {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

void check_state(double rho, double e)
{
  if (!(rho > 0.0) || !std::isfinite(rho) || !std::isfinite(e)) {
    std::ostringstream msg;
    msg << "material state out of range: density " << rho << " (must be finite and > 0), specific energy " << e
        << " (must be finite)";
    throw std::domain_error(msg.str());
  }
}

// The Hugoniot reference curve of the Mie-Grueneisen EOS and its slope, in the volumetric
// compression eta = 1 - rho0/rho.  Compression: the linear Us-up relation Us = c0 + s up
// together with mass and momentum conservation across a shock (eta = up/Us,
// p_H = rho0 Us up) eliminates the velocities and gives p_H = rho0 c0^2 eta / (1 - s eta)^2,
// which diverges at eta = 1/s where the linear Us-up fit stops making sense.  Tension: the
// Hugoniot has no meaning, so the curve continues with its tangent at rho0 (bulk modulus
// rho0 c0^2), the usual choice in hydrocodes; it keeps p and dp/drho continuous at rho0.
void hugoniot(const EquationOfState& eos, double rho0, double eta, double& p_h, double& dp_h_deta)
{
  const double k0 = rho0 * eos.c0 * eos.c0;
  if (eta <= 0.0) {
    p_h = k0 * eta;
    dp_h_deta = k0;
    return;
  }
  const double denom = 1.0 - eos.s * eta;
  if (!(denom > 0.0)) {
    std::ostringstream msg;
    msg << "Mie-Grueneisen EOS: compression 1 - rho0/rho = " << eta << " (density " << rho0 / (1.0 - eta)
        << ") is at or beyond the Hugoniot limit 1/s = " << 1.0 / eos.s << " (the EOS holds for densities below "
        << "rho0 s / (s - 1) = " << rho0 * eos.s / (eos.s - 1.0) << ")";
    throw std::domain_error(msg.str());
  }
  p_h = k0 * eta / (denom * denom);
  // d/deta [eta (1 - s eta)^-2] = (1 + s eta) / (1 - s eta)^3
  dp_h_deta = k0 * (1.0 + eos.s * eta) / (denom * denom * denom);
}

// x^gamma.  By repeated squaring where gamma is a whole number from 1 to 16 (Tait's usual 7:
// every atom evaluates it every step), which agrees with pow to a few ulp.
double power(double x, double gamma)
{
  if (gamma >= 1.0 && gamma <= 16.0 && gamma == std::floor(gamma)) {
    int n = static_cast<int>(gamma);
    double result = 1.0, base = x;
    while (n > 0) {
      if (n & 1) result *= base;
      base *= base;
      n >>= 1;
    }
    return result;
  }
  return std::pow(x, gamma);
}

// p and the two partial derivatives that the adiabatic sound speed needs.
void eos_state(const Material& m, double rho, double e, double& p, double& dp_drho, double& dp_de)
{
  check_state(rho, e);
  const EquationOfState& eos = m.eos;
  switch (eos.type) {
    case EosType::tait: {
      // Tait/Cole: a stiff barotropic fluid whose bulk modulus at rho0 is rho0 c0^2, so c0 is
      // the small-amplitude sound speed.  The background pressure only shifts p (to keep a
      // free-surface-less fluid from going into tension); it does not change the stiffness.
      const double ratio = rho / m.rho0;
      const double b = m.tait_B();
      const double pw = power(ratio, eos.gamma);
      p = b * (pw - 1.0) + eos.background_pressure;
      dp_drho = b * eos.gamma * pw / rho;  // = c0^2 (rho/rho0)^(gamma-1)
      dp_de = 0.0;
      return;
    }
    case EosType::ideal_gas:
      // Calorically perfect gas: p = (gamma - 1) rho e.  Note that the stock LAMMPS
      // sph/idealgas style uses c = sqrt((gamma - 1) e) (the isothermal value); the adiabatic
      // value below is larger by sqrt(gamma).
      p = (eos.gamma - 1.0) * rho * e;
      dp_drho = (eos.gamma - 1.0) * e;
      dp_de = (eos.gamma - 1.0) * rho;
      return;
    case EosType::mie_gruneisen: {
      // Mie-Grueneisen about the Hugoniot: p = p_H + Gamma rho (e - e_H) with
      // Gamma rho = Gamma0 rho0 (constant, the common approximation) and the Hugoniot energy
      // from the Rankine-Hugoniot energy jump e_H = p_H (1/rho0 - 1/rho) / 2 = p_H eta / (2 rho0).
      // Substituting gives p = p_H (1 - Gamma0 eta / 2) + Gamma0 rho0 e, zero at rho0, e = 0.
      const double eta = 1.0 - m.rho0 / rho;
      double p_h = 0.0, dp_h = 0.0;
      hugoniot(eos, m.rho0, eta, p_h, dp_h);
      const double g = eos.gamma0;
      p = p_h * (1.0 - 0.5 * g * eta) + g * m.rho0 * e;
      const double deta_drho = m.rho0 / (rho * rho);
      dp_drho = (dp_h * (1.0 - 0.5 * g * eta) - 0.5 * g * p_h) * deta_drho;
      dp_de = g * m.rho0;
      return;
    }
  }
  throw std::logic_error("unknown EOS type");
}

Eigen::Matrix3d deviator(const Eigen::Matrix3d& a)
{
  return a - (a.trace() / 3.0) * Eigen::Matrix3d::Identity();
}

// Equivalent (von Mises) strain rate sqrt(2/3 dev(D):dev(D)): the rate that a uniaxial
// plastic test at the same equivalent stress would report, which is what Johnson-Cook's
// rate term was fitted against.
double equivalent_strain_rate(const Eigen::Matrix3d& D)
{
  const Eigen::Matrix3d d = deviator(D);
  return std::sqrt(2.0 / 3.0 * d.cwiseProduct(d).sum());
}

// Johnson-Cook factors other than the strain-hardening one (they are constant within a step).
double jc_rate_thermal_factor(const Strength& st, double strain_rate, double temperature)
{
  // The log term is clipped at rate0: below the reference rate the fit is not valid and an
  // unclipped log would go to -infinity (soften without bound) as the rate goes to zero.
  const double rate_ratio = strain_rate / st.jc_strain_rate0;
  const double rate = 1.0 + st.jc_C * (rate_ratio > 1.0 ? std::log(rate_ratio) : 0.0);
  double thermal = 1.0;
  if (st.thermal_softening) {
    // Homologous temperature T*, clipped to [0, 1]: no hardening below room temperature
    // (outside the fit), and no strength at or above melt.
    double t_star = (temperature - st.room_temperature) / (st.melt_temperature - st.room_temperature);
    t_star = std::min(1.0, std::max(0.0, t_star));
    thermal = 1.0 - std::pow(t_star, st.jc_m);
  }
  return rate * thermal;
}

// The pressure with the material's tensile limit.
double spall_limited(const Material& material, double p)
{
  return material.at_spall_limit(p) ? -material.eos.spall_strength : p;
}

}  // namespace

const char* eos_name(EosType type)
{
  switch (type) {
    case EosType::tait: return "tait";
    case EosType::ideal_gas: return "ideal_gas";
    case EosType::mie_gruneisen: return "mie_gruneisen";
  }
  return "?";
}

const char* strength_name(StrengthType type)
{
  switch (type) {
    case StrengthType::none: return "none";
    case StrengthType::elastic: return "elastic";
    case StrengthType::elastic_plastic: return "elastic_plastic";
    case StrengthType::johnson_cook: return "johnson_cook";
  }
  return "?";
}

bool parse_eos_type(const std::string& word, EosType& type)
{
  for (EosType t : {EosType::tait, EosType::ideal_gas, EosType::mie_gruneisen})
    if (word == eos_name(t)) {
      type = t;
      return true;
    }
  return false;
}

bool parse_strength_type(const std::string& word, StrengthType& type)
{
  for (StrengthType t :
       {StrengthType::none, StrengthType::elastic, StrengthType::elastic_plastic, StrengthType::johnson_cook})
    if (word == strength_name(t)) {
      type = t;
      return true;
    }
  return false;
}

bool is_lammps_unit_style(const std::string& word)
{
  for (const char* u : {"lj", "real", "metal", "si", "cgs", "electron", "micro", "nano"})
    if (word == u) return true;
  return false;
}

double Material::tait_B() const
{
  // B makes the bulk modulus rho dp/drho equal rho0 c0^2 at rho0.
  return eos.type == EosType::tait ? rho0 * eos.c0 * eos.c0 / eos.gamma : 0.0;
}

double Material::reference_sound_speed() const
{
  if (eos.type == EosType::ideal_gas) return sound_speed(*this, rho0, eos.reference_energy);
  return eos.c0;
}

double pressure(const Material& material, double rho, double specific_internal_energy)
{
  double p, dp_drho, dp_de;
  eos_state(material, rho, specific_internal_energy, p, dp_drho, dp_de);
  return spall_limited(material, p);
}

void pressure_and_sound_speed(const Material& material, double rho, double specific_internal_energy, double& p,
                              double& c)
{
  double dp_drho, dp_de;
  eos_state(material, rho, specific_internal_energy, p, dp_drho, dp_de);
  // Along an isentrope de = (p / rho^2) drho (first law with no heat), so
  // c^2 = dp/drho|_s = dp/drho|_e + (p / rho^2) dp/de|_rho.
  const double c2 = dp_drho + p / (rho * rho) * dp_de;
  c = c2 > 0.0 ? std::sqrt(c2) : 0.0;
  p = spall_limited(material, p);
}

double sound_speed(const Material& material, double rho, double specific_internal_energy)
{
  double p, c;
  pressure_and_sound_speed(material, rho, specific_internal_energy, p, c);
  return c;
}

bool Material::energy_dependent() const
{
  const bool heated =
      strength.type == StrengthType::johnson_cook && strength.thermal_softening && strength.specific_heat > 0.0;
  switch (eos.type) {
    case EosType::tait: return heated;
    case EosType::ideal_gas: return true;
    case EosType::mie_gruneisen: return eos.gamma0 != 0.0 || heated;
  }
  return true;
}

double temperature_from_energy(const Material& material, double specific_internal_energy)
{
  const Strength& st = material.strength;
  // Adiabatic heating: all specific internal energy above the reference state is taken as
  // heat at constant c_p.  This over-counts the (small, recoverable) elastic compression
  // energy, which is the usual approximation when the EOS carries no temperature.
  if (st.type == StrengthType::johnson_cook && st.specific_heat > 0.0)
    return st.room_temperature + std::max(0.0, specific_internal_energy) / st.specific_heat;
  return st.room_temperature;
}

double flow_stress(const Material& material, double eps_p, double strain_rate, double temperature)
{
  const Strength& st = material.strength;
  switch (st.type) {
    case StrengthType::none:
    case StrengthType::elastic: return kInfinity;
    case StrengthType::elastic_plastic: return st.yield_stress;
    case StrengthType::johnson_cook: {
      const double hardening = st.jc_A + st.jc_B * std::pow(std::max(0.0, eps_p), st.jc_n);
      return hardening * jc_rate_thermal_factor(st, strain_rate, temperature);
    }
  }
  return kInfinity;
}

double von_mises(const Eigen::Matrix3d& s)
{
  return std::sqrt(1.5 * s.cwiseProduct(s).sum());
}

StressUpdate update_deviatoric_stress(const Material& material, Eigen::Matrix3d& s, const Eigen::Matrix3d& D,
                                      const Eigen::Matrix3d& W, double dt, double& equivalent_plastic_strain,
                                      double temperature)
{
  const Strength& st = material.strength;
  StressUpdate result;
  if (st.type == StrengthType::none) {
    // A Newtonian fluid has no stress memory: the deviatoric stress is the viscous one.
    s = 2.0 * st.viscosity * deviator(D);
    return result;
  }

  // Objective rate.  The material derivative of s is not frame indifferent: a rigidly
  // spinning body would build up stress.  The Jaumann rate s_J = s_dot - W s + s W removes
  // the spin, and hypoelasticity sets s_J = 2 G dev(D), i.e.
  //   s_dot = 2 G dev(D) + W s - s W.
  // Integrating the rotational part with forward Euler (s += dt (W s - s W)) lets |s| grow
  // by O(dt^2) per step under pure rotation.  The Hughes-Winget update instead rotates s by
  // the Cayley transform Q = (I - dt W/2)^-1 (I + dt W/2), which is exactly orthogonal for
  // skew W and agrees with exp(dt W) to second order, so Q s Q^T = s + dt (W s - s W) + O(dt^2)
  // is consistent with the rate yet keeps every invariant of s (incremental objectivity).
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d half = 0.5 * dt * W;
  const Eigen::Matrix3d Q = (I - half).inverse() * (I + half);
  const Eigen::Matrix3d trial = Q * s * Q.transpose() + 2.0 * st.shear_modulus * dt * deviator(D);

  if (st.type == StrengthType::elastic) {
    s = trial;
    return result;
  }

  // Radial return (Wilkins 1964; Simo & Hughes 1998, Box 3.2).  With an associated von Mises
  // flow rule the plastic strain increment is along s, so the corrected stress is the trial
  // stress scaled towards the origin.  Each unit of equivalent plastic strain removes 3G of
  // equivalent stress (sqrt(3/2) |2G dev(d eps_p)| with |dev(d eps_p)| = sqrt(3/2) d eps_p),
  // hence the consistency condition
  //   f(d) = sigma_trial - 3 G d - sigma_y(eps_p + d) = 0.
  const double sigma_trial = von_mises(trial);
  const double eps0 = equivalent_plastic_strain;
  const double rate = st.type == StrengthType::johnson_cook ? equivalent_strain_rate(D) : 0.0;
  const double sigma_y0 = flow_stress(material, eps0, rate, temperature);
  if (sigma_trial <= sigma_y0) {
    s = trial;
    return result;
  }

  const double three_g = 3.0 * st.shear_modulus;
  double d = (sigma_trial - sigma_y0) / three_g;  // perfectly plastic value, an upper bound
  double sigma_y = sigma_y0;
  if (st.type == StrengthType::johnson_cook && st.jc_B > 0.0) {
    // Hardening: sigma_y grows with eps_p, so f decreases monotonically and the root lies in
    // [0, d].  Newton on f, falling back to bisection where the step leaves the bracket
    // (the hardening slope B n eps^(n-1) is infinite at eps = 0 for n < 1).
    const double factor = jc_rate_thermal_factor(st, rate, temperature);
    auto sigma_of = [&](double x) { return (st.jc_A + st.jc_B * std::pow(eps0 + x, st.jc_n)) * factor; };
    double lo = 0.0, hi = d;
    double x = d;
    for (int iter = 0; iter < 100; ++iter) {
      const double f = sigma_trial - three_g * x - sigma_of(x);
      if (std::abs(f) <= 1e-14 * sigma_trial) break;
      if (f > 0.0)
        lo = x;
      else
        hi = x;
      const double eps = eps0 + x;
      const double slope = eps > 0.0 ? st.jc_B * st.jc_n * std::pow(eps, st.jc_n - 1.0) * factor : kInfinity;
      double next = x + f / (three_g + slope);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (hi - lo <= 1e-16 * std::max(1.0, hi)) {
        x = next;
        break;
      }
      x = next;
    }
    d = x;
    sigma_y = sigma_of(d);
  }
  // Scale the trial stress onto the yield surface sqrt(3/2 s:s) = sigma_y.
  if (sigma_y > 0.0)
    s = (sigma_y / sigma_trial) * trial;
  else
    s.setZero();  // at or above melt: no strength left
  equivalent_plastic_strain = eps0 + d;
  result.plastic_strain_increment = d;
  // Dissipation s : d eps_p with d eps_p = (3/2) d s / sigma_y, which is sigma_y d.
  result.plastic_work = sigma_y * d;
  result.flow_stress = sigma_y;
  result.yielded = true;
  return result;
}

// ----------------------------------------------------------------------------------------
// Parameter file reader.

MaterialFileError::MaterialFileError(const std::string& file, int line, const std::string& message)
    : std::runtime_error("material file '" + file + "'" + (line > 0 ? " line " + std::to_string(line) : "") + ": " +
                         message),
      file_(file),
      line_(line)
{
}

namespace {

enum Applies : unsigned {
  kTait = 1u << 0,
  kIdeal = 1u << 1,
  kMieGruneisen = 1u << 2,
  kNone = 1u << 3,
  kElastic = 1u << 4,
  kPlastic = 1u << 5,
  kJohnsonCook = 1u << 6,
  kAnyEos = kTait | kIdeal | kMieGruneisen,
  kAnyStrength = kNone | kElastic | kPlastic | kJohnsonCook,
  kAll = kAnyEos | kAnyStrength,
};

struct KeyInfo {
  const char* name;
  unsigned applies;  // which eos/strength types accept the key
  bool numeric;
};

const KeyInfo kKeys[] = {
    {"density", kAll, true},
    {"eos", kAll, false},
    {"strength", kAll, false},
    {"sound_speed", kTait | kMieGruneisen, true},
    {"gamma", kTait | kIdeal, true},
    {"background_pressure", kTait, true},
    {"reference_energy", kIdeal, true},
    {"hugoniot_slope", kMieGruneisen, true},
    {"gruneisen", kMieGruneisen, true},
    {"viscosity", kNone, true},
    {"shear_modulus", kElastic | kPlastic | kJohnsonCook, true},
    {"yield_stress", kPlastic, true},
    {"jc_A", kJohnsonCook, true},
    {"jc_B", kJohnsonCook, true},
    {"jc_n", kJohnsonCook, true},
    {"jc_C", kJohnsonCook, true},
    {"jc_m", kJohnsonCook, true},
    {"jc_strain_rate0", kJohnsonCook, true},
    {"room_temperature", kJohnsonCook, true},
    {"melt_temperature", kJohnsonCook, true},
    {"specific_heat", kJohnsonCook, true},
    {"spall_strength", kAll, true},
};

std::string all_key_names()
{
  std::string out;
  for (const KeyInfo& k : kKeys) out += (out.empty() ? "" : " ") + std::string(k.name);
  return out;
}

std::string key_names_for(unsigned flag)
{
  std::string out;
  for (const KeyInfo& k : kKeys)
    if (k.applies & flag) out += (out.empty() ? "" : " ") + std::string(k.name);
  return out;
}

const KeyInfo* find_key(const std::string& name)
{
  for (const KeyInfo& k : kKeys)
    if (name == k.name) return &k;
  return nullptr;
}

unsigned eos_flag(EosType t)
{
  switch (t) {
    case EosType::tait: return kTait;
    case EosType::ideal_gas: return kIdeal;
    case EosType::mie_gruneisen: return kMieGruneisen;
  }
  return 0;
}

unsigned strength_flag(StrengthType t)
{
  switch (t) {
    case StrengthType::none: return kNone;
    case StrengthType::elastic: return kElastic;
    case StrengthType::elastic_plastic: return kPlastic;
    case StrengthType::johnson_cook: return kJohnsonCook;
  }
  return 0;
}

struct Entry {
  std::string key;
  std::string word;
  double value = 0.0;
  int line = 0;
};

struct PendingMaterial {
  std::string name;
  int line = 0;
  std::vector<Entry> entries;

  const Entry* get(const char* key) const
  {
    for (const Entry& e : entries)
      if (e.key == key) return &e;
    return nullptr;
  }
};

std::vector<std::string> tokenize(const std::string& raw)
{
  std::string text = raw.substr(0, raw.find('#'));
  std::istringstream in(text);
  std::vector<std::string> tokens;
  std::string token;
  while (in >> token) tokens.push_back(token);
  return tokens;
}

bool parse_number(const std::string& word, double& value)
{
  errno = 0;
  char* end = nullptr;
  value = std::strtod(word.c_str(), &end);
  return end != word.c_str() && *end == '\0' && errno == 0 && std::isfinite(value);
}

Material finish(const PendingMaterial& pm, const std::string& units, const std::string& file)
{
  auto fail = [&](int line, const std::string& msg) { throw MaterialFileError(file, line, msg); };
  const std::string who = "material '" + pm.name + "'";

  Material m;
  m.name = pm.name;
  m.units = units;

  const Entry* eos = pm.get("eos");
  const Entry* strength = pm.get("strength");
  const Entry* density = pm.get("density");
  if (!density) fail(pm.line, who + " is missing required key 'density' (reference density, > 0)");
  if (!eos) fail(pm.line, who + " is missing required key 'eos' (tait, ideal_gas or mie_gruneisen)");
  if (!strength)
    fail(pm.line, who + " is missing required key 'strength' (none, elastic, elastic_plastic or johnson_cook)");
  m.eos.type = EosType::tait;
  parse_eos_type(eos->word, m.eos.type);  // validated when read
  parse_strength_type(strength->word, m.strength.type);
  const unsigned eflag = eos_flag(m.eos.type);
  const unsigned sflag = strength_flag(m.strength.type);

  // Every key must belong to the chosen models.
  for (const Entry& e : pm.entries) {
    const KeyInfo* info = find_key(e.key);
    const bool eos_key = (info->applies & kAnyEos) != 0;
    const bool strength_key = (info->applies & kAnyStrength) != 0;
    if (eos_key && strength_key) continue;
    if (eos_key && !(info->applies & eflag))
      fail(e.line, "key '" + e.key + "' does not apply to eos " + eos_name(m.eos.type) +
                       "; keys for it: " + key_names_for(eflag));
    if (strength_key && !(info->applies & sflag))
      fail(e.line, "key '" + e.key + "' does not apply to strength " + strength_name(m.strength.type) +
                       "; keys for it: " + key_names_for(sflag));
  }

  // Value helpers: required or optional, with a range check reported at the key's line.
  auto need = [&](const char* key, const char* model, const char* meaning) -> const Entry& {
    const Entry* e = pm.get(key);
    if (!e) fail(pm.line, who + " (" + model + ") is missing required key '" + key + "' (" + meaning + ")");
    return *e;
  };
  auto positive = [&](const Entry& e) {
    if (!(e.value > 0.0)) fail(e.line, "'" + e.key + "' must be > 0, got " + e.word);
    return e.value;
  };
  auto non_negative = [&](const Entry& e) {
    if (!(e.value >= 0.0)) fail(e.line, "'" + e.key + "' must be >= 0, got " + e.word);
    return e.value;
  };

  m.rho0 = positive(*density);
  if (const Entry* spall = pm.get("spall_strength")) m.eos.spall_strength = positive(*spall);

  const std::string eos_model = std::string("eos ") + eos_name(m.eos.type);
  switch (m.eos.type) {
    case EosType::tait:
      m.eos.c0 = positive(need("sound_speed", eos_model.c_str(), "reference sound speed c0, > 0"));
      if (const Entry* g = pm.get("gamma")) m.eos.gamma = positive(*g);
      if (const Entry* pb = pm.get("background_pressure")) m.eos.background_pressure = pb->value;
      break;
    case EosType::ideal_gas: {
      const Entry& g = need("gamma", eos_model.c_str(), "ratio of specific heats, > 1");
      if (!(g.value > 1.0)) fail(g.line, "'gamma' of an ideal gas must be > 1, got " + g.word);
      m.eos.gamma = g.value;
      if (const Entry* e0 = pm.get("reference_energy")) m.eos.reference_energy = non_negative(*e0);
      break;
    }
    case EosType::mie_gruneisen:
      m.eos.c0 = positive(need("sound_speed", eos_model.c_str(), "bulk sound speed c0, > 0"));
      m.eos.s = non_negative(need("hugoniot_slope", eos_model.c_str(), "s in Us = c0 + s up, >= 0"));
      m.eos.gamma0 = non_negative(need("gruneisen", eos_model.c_str(), "Grueneisen parameter Gamma0, >= 0"));
      break;
  }

  Strength& st = m.strength;
  const std::string s_model = std::string("strength ") + strength_name(st.type);
  const char* sm = s_model.c_str();
  switch (st.type) {
    case StrengthType::none:
      if (const Entry* mu = pm.get("viscosity")) st.viscosity = non_negative(*mu);
      break;
    case StrengthType::elastic: st.shear_modulus = positive(need("shear_modulus", sm, "shear modulus G, > 0")); break;
    case StrengthType::elastic_plastic:
      st.shear_modulus = positive(need("shear_modulus", sm, "shear modulus G, > 0"));
      st.yield_stress = positive(need("yield_stress", sm, "von Mises yield stress, > 0"));
      break;
    case StrengthType::johnson_cook: {
      st.shear_modulus = positive(need("shear_modulus", sm, "shear modulus G, > 0"));
      st.jc_A = positive(need("jc_A", sm, "initial yield stress A, > 0"));
      st.jc_B = non_negative(need("jc_B", sm, "hardening modulus B, >= 0"));
      st.jc_n = positive(need("jc_n", sm, "hardening exponent n, > 0"));
      st.jc_C = non_negative(need("jc_C", sm, "strain-rate coefficient C, >= 0"));
      if (const Entry* r = pm.get("jc_strain_rate0")) st.jc_strain_rate0 = positive(*r);
      const Entry* jm = pm.get("jc_m");
      const Entry* tr = pm.get("room_temperature");
      const Entry* tm = pm.get("melt_temperature");
      if (jm || tr || tm) {
        const char* group = "thermal softening needs jc_m, room_temperature and melt_temperature together";
        if (!jm) fail(pm.line, who + ": " + group + "; 'jc_m' is missing");
        if (!tr) fail(pm.line, who + ": " + group + "; 'room_temperature' is missing");
        if (!tm) fail(pm.line, who + ": " + group + "; 'melt_temperature' is missing");
        st.thermal_softening = true;
        st.jc_m = positive(*jm);
        st.room_temperature = positive(*tr);
        st.melt_temperature = positive(*tm);
        if (!(st.melt_temperature > st.room_temperature))
          fail(tm->line, "'melt_temperature' must exceed room_temperature (" + tr->word + "), got " + tm->word);
      }
      if (const Entry* cp = pm.get("specific_heat")) {
        if (!st.thermal_softening)
          fail(cp->line, "'specific_heat' needs thermal softening (jc_m, room_temperature, melt_temperature)");
        st.specific_heat = positive(*cp);
      }
      break;
    }
  }
  return m;
}

}  // namespace

std::vector<Material> parse_material_text(const std::string& text, const std::string& file)
{
  auto fail = [&](int line, const std::string& msg) { throw MaterialFileError(file, line, msg); };
  std::vector<Material> materials;
  std::vector<int> material_lines;
  std::string units;
  int units_line = 0;
  bool have_pending = false;
  PendingMaterial pending;

  auto flush = [&]() {
    if (!have_pending) return;
    for (std::size_t i = 0; i < materials.size(); ++i)
      if (materials[i].name == pending.name)
        fail(pending.line, "duplicate material '" + pending.name + "' (first defined at line " +
                               std::to_string(material_lines[i]) + "); material names must be unique in a file");
    materials.push_back(finish(pending, units, file));
    material_lines.push_back(pending.line);
    have_pending = false;
  };

  std::istringstream in(text);
  std::string raw;
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    const std::vector<std::string> tok = tokenize(raw);
    if (tok.empty()) continue;
    const std::string& key = tok[0];

    if (key == "units") {
      if (tok.size() < 2) fail(line, "missing value for 'units'; allowed: lj real metal si cgs electron micro nano");
      if (tok.size() > 2) fail(line, "'units' takes exactly one value, got " + std::to_string(tok.size() - 1));
      if (units_line) fail(line, "'units' given twice (first at line " + std::to_string(units_line) + ")");
      if (have_pending || !materials.empty()) fail(line, "'units' must come before the first 'material' line");
      if (!is_lammps_unit_style(tok[1]))
        fail(line, "unknown units '" + tok[1] + "'; allowed: lj real metal si cgs electron micro nano");
      units = tok[1];
      units_line = line;
      continue;
    }

    if (key == "material") {
      if (tok.size() < 2) fail(line, "missing material name after 'material'");
      if (tok.size() > 2)
        fail(line, "'material' takes exactly one name (no spaces), got " + std::to_string(tok.size() - 1));
      if (!units_line)
        fail(line,
             "no 'units' line before the first material; add e.g. 'units si' (allowed: lj real metal si cgs "
             "electron micro nano)");
      flush();
      pending = PendingMaterial{};
      pending.name = tok[1];
      pending.line = line;
      have_pending = true;
      continue;
    }

    const KeyInfo* info = find_key(key);
    if (!info) fail(line, "unknown key '" + key + "'; allowed: units material " + all_key_names());
    if (!have_pending) fail(line, "key '" + key + "' before any 'material NAME' line");
    if (tok.size() < 2) fail(line, "missing value for key '" + key + "'");
    if (tok.size() > 2) fail(line, "key '" + key + "' takes exactly one value, got " + std::to_string(tok.size() - 1));
    if (const Entry* prev = pending.get(info->name))
      fail(line, "key '" + key + "' given twice in material '" + pending.name + "' (first at line " +
                     std::to_string(prev->line) + ")");
    Entry e;
    e.key = info->name;
    e.word = tok[1];
    e.line = line;
    if (info->numeric) {
      if (!parse_number(e.word, e.value))
        fail(line, "value '" + e.word + "' of key '" + key + "' is not a finite number");
    } else if (e.key == "eos") {
      EosType t;
      if (!parse_eos_type(e.word, t)) fail(line, "unknown eos '" + e.word + "'; allowed: tait ideal_gas mie_gruneisen");
    } else if (e.key == "strength") {
      StrengthType t;
      if (!parse_strength_type(e.word, t))
        fail(line, "unknown strength '" + e.word + "'; allowed: none elastic elastic_plastic johnson_cook");
    }
    pending.entries.push_back(e);
  }
  flush();
  if (materials.empty()) fail(0, "no 'material NAME' entries found");
  return materials;
}

std::vector<Material> read_material_file(const std::string& path)
{
  std::ifstream in(path);
  if (!in) throw MaterialFileError(path, 0, "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_material_text(text.str(), path);
}

const Material& find_material(const std::vector<Material>& materials, const std::string& name, const std::string& file)
{
  for (const Material& m : materials)
    if (m.name == name) return m;
  std::string names;
  for (const Material& m : materials) names += (names.empty() ? "" : " ") + m.name;
  throw MaterialFileError(file, 0, "no material '" + name + "'; materials in this file: " + names);
}

}  // namespace dsph
