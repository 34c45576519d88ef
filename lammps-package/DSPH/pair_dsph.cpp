/* ----------------------------------------------------------------------
   DSPH package for LAMMPS: discontinuous SPH operators at material interfaces.
------------------------------------------------------------------------- */

#include "pair_dsph.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "dsph_stop.h"
#include "error.h"
#include "fix_dsph.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

#include "dsph_interface_velocity.h"
#include "dsph_operator_sums.h"
#include "dsph_sph.h"
#include "dsph_work_split.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <initializer_list>
#include <new>
#include <type_traits>

using namespace LAMMPS_NS;

namespace {

// Fixed-point steps of the own-material volume at interface atoms (density summation).
constexpr int INTERFACE_VOLUME_STEPS = 3;

using dsph::share_of;

// Above this ratio of reference densities, stress_form squared and the stock (mass) summation
// of isph and cspm get a warning (measured: the squared form holds the two-layer column at 2
// and stops the pulse problem at 4 and the column at 10; the mass summation turns the pulse
// problem's 4:1 interface into a source of kinetic energy).
constexpr double kUnsafeDensityRatio = 2.0;
// Above this ratio of reference impedances rho0 c0, stress_form product at a bonded interface
// of dsph or adaptive gets a warning (measured: a mode grows from round-off at steel /
// aluminium, 2.5, at about c / (25 h); none at copper / steel, 1.02).
constexpr double kUnsafeImpedanceRatio = 2.0;

// The particle spacing a volume stands for, V^(1/d) (sqrt and cbrt are cheaper than pow).
double spacing_of(double volume, int dim)
{
  return dim == 2 ? std::sqrt(volume) : std::cbrt(volume);
}

// A scratch vector with at least n elements, its capacity grown to n exactly where it must
// grow (resize alone would double it).
template <class T> void grow_exactly(std::vector<T> &v, std::size_t n)
{
  if (v.size() >= n) return;
  v.reserve(n);
  v.resize(n);
}

// Bytes rounded up to whole doubles.
constexpr std::size_t whole_doubles(std::size_t bytes)
{
  return (bytes + sizeof(double) - 1) / sizeof(double) * sizeof(double);
}

}    // namespace

/* ---------------------------------------------------------------------- */

PairDSPH::PairDSPH(LAMMPS *lmp) :
    Pair(lmp), cutoff(0.0), interface_method(dsph::Method::dsph),
    jump_threshold(dsph::kDefaultJumpThreshold), summation(false), number_density_summation(true),
    stress_form(StressForm::AUTO), corrected_forces(false), pressure_only(false),
    interface_velocity(true), density_rate_all(false), contact_all(false),
    calibration_choice(CalibrationChoice::AUTO), summation_calibration(false), viscosity_alpha(0.0),
    viscosity_beta(0.0), artificial_stress_epsilon(0.0), xsph_epsilon(0.0), fix(nullptr),
    pair_count(0), pair_terms_current(false), pair_terms_step(-1), gradient_moments_step(-1),
    nmax(0), material(nullptr), volume(nullptr), pressure(nullptr), sound_speed(nullptr),
    inverse_density(nullptr), stress_over_rho(nullptr), artificial(nullptr), spacing(nullptr),
    summed_density(nullptr), velocity_gradient(nullptr), own_material(nullptr),
    at_interface(nullptr), interface_distance(nullptr), pair_force(nullptr),
    own_correction(nullptr), all_correction(nullptr), cooling_scale(nullptr),
    viscosity_switch(ViscositySwitch::NONE), shock_factor(nullptr), work_split(WorkSplit::AUTO),
    consistent_split(false)
{
  restartinfo = 0;    // like the sph styles: re-issue pair_style and pair_coeff after read_restart
  one_coeff = 1;
  single_enable = 0;
  // Pairs with ghosts are evaluated on both ranks (newton off, build_pair_terms) and ghosts get
  // no forces: the virial is tallied per pair, not by fdotr.
  no_virial_fdotr_compute = 1;
  // The largest stage: the state with the viscosity switch's factor and the interface
  // traction's inputs (21; the two D x D correction matrices and the flags take 2 D^2 + 1,
  // 19 in 3D).
  comm_forward = 21;
}

/* ---------------------------------------------------------------------- */

PairDSPH::~PairDSPH()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
  destroy_work_arrays();
  memory->destroy(pair_force);    // not a work array: sized by the local atoms
}

/* ----------------------------------------------------------------------
   pair_style dsph cutoff [interface M] [jump_threshold T] [density continuity|summation]
     [stress_form squared|product|auto|corrected|weighted] [viscosity alpha beta]
     [viscosity_switch none|balsara|shear] [artificial_stress eps] [xsph eps]
     [interface_velocity yes|no] [density_rate own|all] [contact yes|no|MAT1 MAT2]
     [summation_calibration yes|no|auto]
     [summation_form number|mass] [work_split half|own|auto|afford]
     [interface_dissipation beta]
------------------------------------------------------------------------- */

void PairDSPH::settings(int narg, char **arg)
{
  if (narg < 1) utils::missing_cmd_args(FLERR, "pair_style dsph (needs the cutoff)", error);
  cutoff = utils::numeric(FLERR, arg[0], false, lmp);
  if (!(cutoff > 0.0) || !std::isfinite(cutoff))
    error->all(FLERR, "Pair style dsph cutoff (kernel support radius) must be > 0, got {}", arg[0]);

  interface_method = dsph::Method::dsph;
  summation = false;
  number_density_summation = true;
  stress_form = StressForm::AUTO;
  interface_velocity = true;
  density_rate_all = false;
  contact_all = false;
  contact_names.clear();
  calibration_choice = CalibrationChoice::AUTO;
  work_split = WorkSplit::AUTO;
  viscosity_alpha = viscosity_beta = 0.0;
  viscosity_switch = ViscositySwitch::NONE;
  interface_dissipation = 1.0;
  dissipation_given = false;
  artificial_stress_epsilon = xsph_epsilon = 0.0;

  jump_threshold = dsph::kDefaultJumpThreshold;
  bool have_threshold = false;
  int iarg = 1;
  auto need = [&](int nvalues) {
    if (iarg + nvalues >= narg)
      utils::missing_cmd_args(FLERR, fmt::format("pair_style dsph {}", arg[iarg]), error);
  };
  auto non_negative = [&](int index, const char *what) {
    const double value = utils::numeric(FLERR, arg[index], false, lmp);
    if (!(value >= 0.0) || !std::isfinite(value))
      error->all(FLERR, index, "Pair style dsph {} must be >= 0, got {}", what, arg[index]);
    return value;
  };
  // A keyword whose value is one of `allowed`: its position there.
  auto choice_of = [&](int index, std::initializer_list<const char *> allowed) {
    const std::string value = arg[index];
    int position = 0;
    for (const char *name : allowed) {
      if (value == name) return position;
      ++position;
    }
    std::string names;
    for (const char *name : allowed) names += (names.empty() ? "" : ", ") + std::string(name);
    error->all(FLERR, index, "Unknown pair style dsph {} {} (allowed: {})", arg[index - 1], value,
               names);
    return -1;
  };
  while (iarg < narg) {
    const std::string keyword = arg[iarg];
    if (keyword == "interface") {
      need(1);
      if (!dsph::parse_method(arg[iarg + 1], interface_method))
        error->all(FLERR, iarg + 1,
                   "Unknown pair style dsph interface {} (allowed: isph, cspm, dsph, adaptive)",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (keyword == "jump_threshold") {
      need(1);
      jump_threshold = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!dsph::is_valid_jump_threshold(jump_threshold))
        error->all(FLERR, iarg + 1,
                   "Pair style dsph jump_threshold must be a positive number, got {}",
                   arg[iarg + 1]);
      have_threshold = true;
      iarg += 2;
    } else if (keyword == "stress_form") {
      need(1);
      stress_form = static_cast<StressForm>(
          choice_of(iarg + 1, {"squared", "product", "auto", "corrected", "weighted"}));
      iarg += 2;
    } else if (keyword == "summation_calibration") {
      need(1);
      const std::string value = arg[iarg + 1];
      if (value == "auto")
        calibration_choice = CalibrationChoice::AUTO;
      else
        calibration_choice = utils::logical(FLERR, value, false, lmp) == 1 ? CalibrationChoice::YES
                                                                           : CalibrationChoice::NO;
      iarg += 2;
    } else if (keyword == "work_split") {
      need(1);
      work_split = static_cast<WorkSplit>(choice_of(iarg + 1, {"half", "own", "auto", "afford"}));
      iarg += 2;
    } else if (keyword == "summation_form") {
      need(1);
      number_density_summation = choice_of(iarg + 1, {"number", "mass"}) == 0;
      iarg += 2;
    } else if (keyword == "contact") {
      need(1);
      const std::string value = arg[iarg + 1];
      if (value == "yes" || value == "no" || value == "on" || value == "off" || value == "true" ||
          value == "false") {
        contact_all = utils::logical(FLERR, value, false, lmp) == 1;
        if (!contact_all) contact_names.clear();
        iarg += 2;
      } else {
        if (iarg + 2 >= narg)
          error->all(FLERR,
                     "Pair style dsph contact {} needs a second material name (contact yes, "
                     "contact no, or contact MAT1 MAT2 for one pair of materials)",
                     value);
        contact_names.emplace_back(value, arg[iarg + 2]);
        iarg += 3;
      }
    } else if (keyword == "density_rate") {
      need(1);
      density_rate_all = choice_of(iarg + 1, {"own", "all"}) == 1;
      iarg += 2;
    } else if (keyword == "interface_velocity") {
      need(1);
      interface_velocity = utils::logical(FLERR, arg[iarg + 1], false, lmp) == 1;
      iarg += 2;
    } else if (keyword == "density") {
      need(1);
      summation = choice_of(iarg + 1, {"continuity", "summation"}) == 1;
      iarg += 2;
    } else if (keyword == "viscosity") {
      need(2);
      viscosity_alpha = non_negative(iarg + 1, "viscosity alpha");
      viscosity_beta = non_negative(iarg + 2, "viscosity beta");
      iarg += 3;
    } else if (keyword == "interface_dissipation") {
      need(1);
      interface_dissipation = non_negative(iarg + 1, "interface_dissipation factor");
      dissipation_given = true;
      iarg += 2;
    } else if (keyword == "viscosity_switch") {
      need(1);
      viscosity_switch =
          static_cast<ViscositySwitch>(choice_of(iarg + 1, {"none", "balsara", "shear"}));
      iarg += 2;
    } else if (keyword == "artificial_stress") {
      need(1);
      artificial_stress_epsilon = non_negative(iarg + 1, "artificial_stress epsilon");
      iarg += 2;
    } else if (keyword == "xsph") {
      need(1);
      xsph_epsilon = non_negative(iarg + 1, "xsph epsilon");
      if (xsph_epsilon > 1.0)
        error->all(FLERR, iarg + 1, "Pair style dsph xsph epsilon must be in [0, 1], got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, iarg,
                 "Unknown pair style dsph keyword {} (allowed: interface, jump_threshold, "
                 "interface_velocity, density_rate, contact, density, summation_calibration, "
                 "summation_form, stress_form, work_split, viscosity, viscosity_switch, "
                 "interface_dissipation, artificial_stress, xsph)",
                 keyword);
    }
  }
  // auto: yes unless isph or cspm sum the masses (summation_form mass).  The sums of dsph
  // and adaptive at an interface take the own material alone, and the number-density sums
  // of isph and cspm do not see the other material's masses: the input state differs from
  // the first sum only by the lattice's kernel sum.  The mass sums mix the materials at an
  // interface, and a calibration would carry that mixing with the atoms (measured in the
  // shock tube: contact error 2.2-3 times).
  summation_calibration = calibration_choice == CalibrationChoice::YES ||
                          (calibration_choice == CalibrationChoice::AUTO && !sums_stock_masses());
  // Corrected forces are the adjoint of isph's and CSPM's gradients.  DSPH's interface terms
  // extrapolate each side with its own gradient; their adjoint was measured unstable in an
  // impact, and without them the forces do not match DSPH's gradient (docs/choices.md).
  if (stress_form == StressForm::CORRECTED && interface_method != dsph::Method::isph &&
      interface_method != dsph::Method::cspm)
    error->all(FLERR,
               "Pair style dsph stress_form corrected applies to interface isph and cspm, not {} "
               "(use auto, product, weighted or squared)",
               dsph::method_name(interface_method));
  // auto: corrected for isph (its gradient's adjoint is the product form, and each atom's
  // work then is its own strain's: no atom's internal energy drifts below its start);
  // otherwise squared within one material and, between different ones, with dsph and
  // adaptive the density-weighted stress between fluids and the acoustic interface stress
  // between solids, product with cspm: init_style.
  corrected_forces = stress_form == StressForm::CORRECTED ||
                     (stress_form == StressForm::AUTO && interface_method == dsph::Method::isph);
  // work_split auto: own away from interfaces and with cspm, half at the interfaces of dsph
  // and adaptive (docs/choices.md, "Energy split": own everywhere was worse there).
  consistent_split = !corrected_forces && work_split != WorkSplit::HALF;
  if (have_threshold && interface_method != dsph::Method::adaptive)
    error->all(FLERR, "Pair style dsph keyword jump_threshold applies to interface adaptive only");
}

/* ----------------------------------------------------------------------
   pair_coeff * * FILE MAT1 ... MATn (one material name per atom type)
------------------------------------------------------------------------- */

void PairDSPH::coeff(int narg, char **arg)
{
  const int ntypes = atom->ntypes;
  if (narg < 3) utils::missing_cmd_args(FLERR, "pair_coeff * * FILE MAT1 ... (dsph)", error);
  if (strcmp(arg[0], "*") != 0 || strcmp(arg[1], "*") != 0)
    error->all(FLERR, "Pair style dsph takes one pair_coeff * * FILE MAT1 ... MAT{} line", ntypes);
  if (narg != 3 + ntypes)
    error->all(FLERR,
               "Pair_coeff * * {} for pair style dsph needs one material name per atom type: {} "
               "types, {} names given",
               arg[2], ntypes, narg - 3);
  std::vector<std::string> names(arg + 3, arg + narg);
  read_materials(arg[2], names);

  if (!allocated) {
    allocated = 1;
    memory->create(setflag, ntypes + 1, ntypes + 1, "pair:setflag");
    memory->create(cutsq, ntypes + 1, ntypes + 1, "pair:cutsq");
  }
  for (int i = 1; i <= ntypes; ++i)
    for (int j = 1; j <= ntypes; ++j) setflag[i][j] = 1;
}

/* ----------------------------------------------------------------------
   Rank 0 reads the file, every rank parses the same text: the same error everywhere.
------------------------------------------------------------------------- */

void PairDSPH::read_materials(const std::string &file, const std::vector<std::string> &names)
{
  std::string text;
  int length = -1;
  if (comm->me == 0) {
    const std::string path = utils::get_potential_file_path(file);
    std::ifstream in(path.empty() ? file : path);
    if (in) {
      std::ostringstream content;
      content << in.rdbuf();
      text = content.str();
      length = static_cast<int>(text.size());
    }
  }
  MPI_Bcast(&length, 1, MPI_INT, 0, world);
  if (length < 0)
    error->all(FLERR,
               "Pair style dsph cannot open material file {} (looked in the current directory "
               "and LAMMPS_POTENTIALS)",
               file);
  text.resize(length);
  MPI_Bcast(text.data(), length, MPI_CHAR, 0, world);

  std::vector<dsph::Material> in_file;
  try {
    in_file = dsph::parse_material_text(text, file);
  } catch (const dsph::MaterialFileError &e) {
    error->all(FLERR, "Pair style dsph: {}", e.what());
  }

  materials.clear();
  type_material.assign(atom->ntypes + 1, 0);
  for (int itype = 1; itype <= atom->ntypes; ++itype) {
    const std::string &name = names[itype - 1];
    int index = -1;
    for (std::size_t m = 0; m < materials.size(); ++m)
      if (materials[m].name == name) index = static_cast<int>(m);
    if (index < 0) {
      try {
        materials.push_back(dsph::find_material(in_file, name, file));
      } catch (const dsph::MaterialFileError &e) {
        error->all(FLERR, "Pair style dsph, atom type {}: {}", itype, e.what());
      }
      index = static_cast<int>(materials.size()) - 1;
    }
    type_material[itype] = index;
  }
  for (const auto &m : materials)
    if (m.units != update->unit_style)
      error->all(FLERR,
                 "Pair style dsph: material {} in {} is in units {}, but the simulation uses "
                 "units {}",
                 m.name, file, m.units, update->unit_style);
}

/* ---------------------------------------------------------------------- */

void PairDSPH::init_style()
{
  if (!atom->rho_flag || !atom->esph_flag || !atom->vest_flag)
    error->all(FLERR, "Pair style dsph requires atom_style sph (per-atom rho, esph and vest)");
  if (atom->rmass_flag)
    error->all(FLERR, "Pair style dsph uses per-type masses (atom_style sph), not per-atom rmass");
  for (int itype = 1; itype <= atom->ntypes; ++itype)
    if (!atom->mass_setflag[itype])
      error->all(FLERR, "Pair style dsph: mass of atom type {} is not set", itype);
  // A kernel support that does not reach past the particle spacing a type's mass stands for
  // at its material's reference density, (m / rho0)^(1/d), leaves its atoms without
  // neighbours at that spacing (and the artificial stress's W(r) / W(spacing) without a
  // denominator).
  for (int itype = 1; itype <= atom->ntypes; ++itype) {
    const dsph::Material &mat = materials[type_material[itype]];
    const double spacing = spacing_of(atom->mass[itype] / mat.rho0, domain->dimension);
    if (!(cutoff > spacing))
      error->all(FLERR,
                 "Pair style dsph cutoff {} (the kernel support radius) is not above the particle "
                 "spacing {:.6g} of atom type {} ((mass / rho0)^(1/{}), material {}): its atoms "
                 "have no neighbours at that spacing; use a cutoff of 2-3 spacings (e.g. {:.6g})",
                 cutoff, spacing, itype, domain->dimension, mat.name, 2.6 * spacing);
  }

  if (force->pair != this)
    error->all(FLERR,
               "Pair style dsph cannot be a sub-style of pair_style hybrid or hybrid/overlay");
  const auto fixes = modify->get_fix_by_style("^dsph$");
  if (fixes.size() != 1)
    error->all(FLERR,
               "Pair style dsph requires exactly one fix dsph (it integrates the state the pair "
               "uses), found {}",
               fixes.size());
  fix = dynamic_cast<FixDSPH *>(fixes[0]);

  // auto follows each atom's own internal energy (and keeps it from going below zero) where
  // it acts back on the motion, and in solids, where it is the plastic heating users read;
  // in a fluid whose state does not depend on it (Tait) only the sum is kept.
  const int nmaterials = static_cast<int>(materials.size());
  keeps_atom_energy.resize(nmaterials);
  for (int a = 0; a < nmaterials; ++a)
    keeps_atom_energy[a] = materials[a].energy_dependent() || materials[a].has_strength();
  any_keeps_atom_energy =
      std::any_of(keeps_atom_energy.begin(), keeps_atom_energy.end(), [](char keeps) {
        return keeps != 0;
      });
  // The squared form weighs each side's stress by its own density squared: across a large
  // density jump the two sides' terms no longer balance (docs/choices.md, "Interface
  // dynamics": every mode stops on the 4:1 pulse problem with it).  The product form's plain
  // mean of the two stresses pushes the first rows of a bonded interface apart under a
  // common acceleration (a layered column at rest: +0.34 g at a 2:1 jump); the weighted
  // form's density-weighted mean is the stress at the interface point when both sides
  // accelerate together, and it holds the column.  auto takes it between two fluids (no
  // strength) for dsph and adaptive.  Between solids auto with dsph and adaptive weighs each
  // side as its gradient takes the interface velocity (WEIGHTED_OWN_PAIR, compute_in: the
  // acoustic interface stress): with product a bonded steel/aluminium interface grows a mode
  // from round-off, and with weighted adaptive's copper/steel one.  cspm's column holds with
  // product.
  pair_rules.assign(nmaterials * nmaterials, PairRule{SQUARED_PAIR, false, false, false});
  for (int a = 0; a < nmaterials; ++a)
    for (int b = 0; b < nmaterials; ++b) {
      PairRule &rule = pair_rules[a * nmaterials + b];
      if (stress_form == StressForm::PRODUCT || corrected_forces)
        rule.form = PRODUCT_PAIR;
      else if (a == b)
        rule.form = SQUARED_PAIR;
      else if (stress_form == StressForm::WEIGHTED ||
               (stress_form == StressForm::AUTO && interface_method != dsph::Method::cspm &&
                !materials[a].has_strength() && !materials[b].has_strength()))
        rule.form = WEIGHTED_PAIR;
      else if (stress_form == StressForm::AUTO && interface_method != dsph::Method::cspm)
        rule.form = WEIGHTED_OWN_PAIR;
      else if (stress_form == StressForm::AUTO)
        rule.form = PRODUCT_PAIR;
      rule.energy_kept = keeps_atom_energy[a] || keeps_atom_energy[b];
      rule.contact = contact_all && a != b;    // and the named pairs below
    }
  const auto material_index = [&](const std::string &name) {
    for (int a = 0; a < nmaterials; ++a)
      if (materials[a].name == name) return a;
    std::string listed;
    for (const auto &m : materials) listed += " " + m.name;
    error->all(FLERR,
               "Pair style dsph contact names material {}, which pair_coeff does not "
               "assign to any atom type (materials:{})",
               name, listed);
    return -1;
  };
  for (const auto &names : contact_names) {
    const int a = material_index(names.first), b = material_index(names.second);
    if (a == b)
      error->all(FLERR, "Pair style dsph contact {} {}: contact is between two different materials",
                 names.first, names.second);
    pair_rules[a * nmaterials + b].contact = pair_rules[b * nmaterials + a].contact = true;
  }
  // In contact the interface velocity keeps only the normal gap (add_interface_velocity), so
  // the impedance shares are not the gradient's weights there: such pairs take product.
  // The acoustic interface traction's velocity terms go with it where the gradients see the
  // interface velocity (dsph and adaptive; isph has no interface point).
  impedance_share_pairs = dissipation_pairs = false;
  const bool riemann_interface =
      interface_velocity && interface_dissipation > 0.0 &&
      (interface_method == dsph::Method::dsph || interface_method == dsph::Method::adaptive);
  for (PairRule &rule : pair_rules) {
    if (rule.form == WEIGHTED_OWN_PAIR && rule.contact) rule.form = PRODUCT_PAIR;
    impedance_share_pairs = impedance_share_pairs || rule.form == WEIGHTED_OWN_PAIR;
    rule.dissipates = riemann_interface && rule.form == WEIGHTED_OWN_PAIR;
    dissipation_pairs = dissipation_pairs || rule.dissipates;
  }
  if (dissipation_given && interface_dissipation > 0.0 && !dissipation_pairs && comm->me == 0)
    error->warning(FLERR,
                   "Pair style dsph interface_dissipation {} has no effect here: it acts between "
                   "bonded materials with strength, with interface dsph or adaptive, "
                   "interface_velocity yes and stress_form auto",
                   interface_dissipation);
  const bool mass_summation = summation && sums_stock_masses();
  if ((stress_form == StressForm::SQUARED || mass_summation) && comm->me == 0) {
    for (std::size_t a = 0; a < materials.size(); ++a)
      for (std::size_t b = a + 1; b < materials.size(); ++b) {
        const double ratio = std::max(materials[a].rho0, materials[b].rho0) /
                             std::min(materials[a].rho0, materials[b].rho0);
        if (ratio <= kUnsafeDensityRatio) continue;
        if (stress_form == StressForm::SQUARED)
          error->warning(FLERR,
                         "Pair style dsph stress_form squared with materials {} and {} (reference "
                         "density ratio {:.3g} > {}): the squared form is unstable at such an "
                         "interface; stress_form product, weighted and auto (the default) are not",
                         materials[a].name, materials[b].name, ratio, kUnsafeDensityRatio);
        if (mass_summation)
          error->warning(FLERR,
                         "Pair style dsph summation_form mass with materials {} and {} (reference "
                         "density ratio {:.3g} > {}): the stock sum mixes their masses at the "
                         "interface and can turn it into a source of energy; summation_form "
                         "number (the default) does not",
                         materials[a].name, materials[b].name, ratio, kUnsafeDensityRatio);
      }
  }

  const bool interface_velocity_gradient =
      interface_velocity &&
      (interface_method == dsph::Method::dsph || interface_method == dsph::Method::adaptive);
  if (stress_form == StressForm::PRODUCT && interface_velocity_gradient && comm->me == 0) {
    for (int a = 0; a < nmaterials; ++a)
      for (int b = a + 1; b < nmaterials; ++b) {
        if (pair_rules[a * nmaterials + b].contact) continue;
        const double za = materials[a].rho0 * materials[a].reference_sound_speed();
        const double zb = materials[b].rho0 * materials[b].reference_sound_speed();
        const double ratio = std::max(za, zb) / std::min(za, zb);
        if (!(ratio > kUnsafeImpedanceRatio)) continue;
        error->warning(FLERR,
                       "Pair style dsph stress_form product with interface {} and materials {} and "
                       "{} bonded (reference impedance ratio {:.3g} > {}): a mode grows at such an "
                       "interface; stress_form auto (the default) weighs the stresses as the "
                       "interface velocity shares them and does not",
                       dsph::method_name(interface_method), materials[a].name, materials[b].name,
                       ratio, kUnsafeImpedanceRatio);
      }
  }

  // Fluids without viscosity carry no deviatoric stress (fix dsph never sets one for
  // them): their pair forces take the scalar path.
  pressure_only = artificial_stress_epsilon == 0.0;
  for (const auto &m : materials)
    if (m.has_strength() || m.strength.viscosity > 0.0) pressure_only = false;

  // One full list.  It serves the operators that need all neighbours of an atom at once
  // (the interface volumes and the adaptive choice) as it is; every sum that can be
  // gathered pair by pair takes its pairs j > i (build_pair_terms), which are the pairs of
  // a newton-off half list: a pair with a ghost is evaluated on both ranks, so nothing is
  // written to ghosts and nothing is reverse-communicated.
  neighbor->add_request(this, NeighConst::REQ_FULL);
}

/* ---------------------------------------------------------------------- */

double PairDSPH::init_one(int /*i*/, int /*j*/)
{
  return cutoff;
}

/* ---------------------------------------------------------------------- */

void PairDSPH::destroy_work_arrays()
{
  memory->destroy(material);
  memory->destroy(volume);
  memory->destroy(pressure);
  memory->destroy(sound_speed);
  memory->destroy(inverse_density);
  memory->destroy(stress_over_rho);
  memory->destroy(artificial);
  memory->destroy(spacing);
  memory->destroy(summed_density);
  memory->destroy(velocity_gradient);
  memory->destroy(own_material);
  memory->destroy(at_interface);
  memory->destroy(interface_distance);
  memory->destroy(own_correction);
  memory->destroy(all_correction);
  memory->destroy(cooling_scale);
  memory->destroy(shock_factor);
}

/* ---------------------------------------------------------------------- */

void PairDSPH::grow_work_arrays()
{
  // The arrays a setting needs and no other: a fluid without viscosity keeps one stress
  // component, isph no correction matrices (its gradient has none), and the artificial
  // stress, the cooling shares and the viscosity switch's factor exist only where they are on.
  // The density sums' scratch only with summation, the interface distances only where a
  // gradient can be DSPH's own-material one with the interface velocity (isph's and CSPM's
  // never are; add_interface_velocity and gradient_of), the forces only for local atoms.
  const WorkLayout wanted{pressure_only ? 1 : 6,
                          uses_corrections(),
                          artificial_stress_epsilon > 0.0,
                          limits_cooling(),
                          viscosity_switch != ViscositySwitch::NONE,
                          summation,
                          interface_velocity && interface_method != dsph::Method::isph &&
                              interface_method != dsph::Method::cspm};
  if (atom->nlocal > nmax_force) {
    // A sixteenth more: ranks trade atoms at every neighbour list build.
    nmax_force = atom->nlocal + atom->nlocal / 16 + 1;
    memory->grow(pair_force, nmax_force, 3, "dsph:pair_force");
  }
  if (atom->nmax <= nmax && wanted == layout) return;
  nmax = MAX(nmax, atom->nmax);
  layout = wanted;
  destroy_work_arrays();
  // Each array counted as it is made: memory_usage() reports what is held.
  work_bytes_per_atom = 0.0;
  const auto create_ints = [&](int *&array, const char *name) {
    memory->create(array, nmax, name);
    work_bytes_per_atom += sizeof(int);
  };
  const auto create_flags = [&](char *&array, const char *name) {
    memory->create(array, nmax, name);
    work_bytes_per_atom += sizeof(char);
  };
  const auto create_doubles = [&](double *&array, const char *name) {
    memory->create(array, nmax, name);
    work_bytes_per_atom += sizeof(double);
  };
  const auto create_columns = [&](double **&array, int columns, const char *name) {
    memory->create(array, nmax, columns, name);
    work_bytes_per_atom += columns * sizeof(double);
  };
  create_ints(material, "dsph:material");
  create_doubles(volume, "dsph:volume");
  create_doubles(pressure, "dsph:pressure");
  create_doubles(sound_speed, "dsph:sound_speed");
  create_doubles(inverse_density, "dsph:inverse_density");
  create_columns(stress_over_rho, layout.stress_columns, "dsph:stress_over_rho");
  if (layout.summation) create_doubles(summed_density, "dsph:summed_density");
  // D x D: in 2D the third row and column of L are zero (velocity_gradient_in).
  create_columns(velocity_gradient, domain->dimension * domain->dimension,
                 "dsph:velocity_gradient");
  create_flags(own_material, "dsph:own_material");
  create_flags(at_interface, "dsph:at_interface");
  if (layout.interface_distances) create_doubles(interface_distance, "dsph:interface_distance");
  if (layout.corrections) {
    // D x D: in 2D the third row and column would only ever hold the identity's.
    const int block = domain->dimension * domain->dimension;
    create_columns(own_correction, block, "dsph:own_correction");
    create_columns(all_correction, block, "dsph:all_correction");
  }
  if (layout.artificial_stress) {
    create_columns(artificial, 6, "dsph:artificial");
    create_doubles(spacing, "dsph:spacing");
  }
  if (layout.cooling) create_doubles(cooling_scale, "dsph:cooling_scale");
  if (layout.shock_factor) {
    create_doubles(shock_factor, "dsph:shock_factor");
    for (int i = 0; i < nmax; ++i) shock_factor[i] = 1.0;
  }
}

/* ----------------------------------------------------------------------
   Material and volume of atom i; a bad density stops the run naming the atom.
------------------------------------------------------------------------- */

void PairDSPH::point_volume(int i)
{
  const int itype = atom->type[i];
  const double rho = atom->rho[i];
  material[i] = type_material[itype];
  if (!(rho > 0.0) || !std::isfinite(rho)) {
    if (point_failure.empty())
      point_failure = fmt::format(
          "Pair style dsph: atom {} has non-positive or non-finite density {} at step {}; {}",
          atom->tag[i], rho, update->ntimestep, bad_state_advice(i));
    volume[i] = inverse_density[i] = 0.0;
    return;
  }
  volume[i] = atom->mass[itype] / rho;
  inverse_density[i] = 1.0 / rho;
}

/* ----------------------------------------------------------------------
   Material, volume, pressure and sound speed of atom i (what the velocity gradient needs:
   the impedances of the interface velocity).  A bad state is recorded in point_failure;
   stop_on_bad_points() stops the run after the loop over the atoms.
------------------------------------------------------------------------- */

void PairDSPH::point_eos(int i)
{
  point_volume(i);
  pressure[i] = sound_speed[i] = 0.0;
  if (!(volume[i] > 0.0)) return;
  const dsph::Material &mat = materials[material[i]];
  const double specific_energy = atom->esph[i] / atom->mass[atom->type[i]];
  try {
    dsph::pressure_and_sound_speed(mat, atom->rho[i], specific_energy, pressure[i], sound_speed[i]);
  } catch (const std::domain_error &e) {
    if (point_failure.empty())
      point_failure =
          fmt::format("Pair style dsph: atom {} (material {}) at step {}: {}; {}", atom->tag[i],
                      mat.name, update->ntimestep, e.what(), bad_state_advice(i));
  }
}

/* ----------------------------------------------------------------------
   What to change for a bad state of atom i: in the set-up of a run it is the input's (a
   `set` or data file value, or create_atoms, which leaves rho = 0); in a step, the
   integration's.
------------------------------------------------------------------------- */

std::string PairDSPH::bad_state_advice(int i) const
{
  if (update->setupflag)
    return fmt::format("at the start of a run every atom needs a density its material's EOS "
                       "accepts: set it, e.g. set atom {} sph/rho VALUE",
                       atom->tag[i]);
  return "the time integration went unstable: " + fix->bad_state_advice(i);
}

/* ----------------------------------------------------------------------
   After a loop of point_eos or point_state over the atoms: the first bad state of any rank
   stops the run on every rank (dsph_stop.h).
------------------------------------------------------------------------- */

void PairDSPH::stop_on_bad_points()
{
  stop_on_first_failure(error, world, point_failure, FLERR);
  point_failure.clear();
}

/* ----------------------------------------------------------------------
   Pointwise state of atom i: pressure and sound speed from the EOS, sigma / rho^2 and the
   artificial stress.  Computed for ghosts too: cheaper than communicating them.
------------------------------------------------------------------------- */

void PairDSPH::point_state(int i)
{
  point_eos(i);
  if (pressure_only) {
    // sigma = -p I: the pair terms read only the first diagonal component.
    stress_over_rho[i][0] = -pressure[i] * inverse_density[i];
    return;
  }
  const Eigen::Matrix3d sigma_over_rho =
      dsph::cauchy_stress(pressure[i],
                          dsph::symmetric_from_voigt(fix->state[i] + FixDSPH::STRESS)) *
      inverse_density[i];
  dsph::symmetric_to_voigt(sigma_over_rho, stress_over_rho[i]);
  if (artificial_stress_epsilon > 0.0) {
    dsph::symmetric_to_voigt(dsph::artificial_stress(sigma_over_rho * inverse_density[i],
                                                     artificial_stress_epsilon, domain->dimension),
                             artificial[i]);
    spacing[i] = spacing_of(volume[i], domain->dimension);
  }
}

/* ----------------------------------------------------------------------
   The pairs j > i of the full list inside the cutoff with their kernel terms, for every pass over
   the pairs in this step: sum_density() builds them (fix dsph's pre_force) and compute()
   uses them (positions do not move in between), or compute() builds them itself.
------------------------------------------------------------------------- */

void PairDSPH::build_pair_terms()
{
  build_pair_terms([](int, int, double, double) {
  });
}

/* ----------------------------------------------------------------------
   The same, handing each pair to visit(i, j, W, (dW/dr) / r) as it is found: the first
   pass of a step gathers its sums without reading the pairs back.
------------------------------------------------------------------------- */

template <class Visit> void PairDSPH::build_pair_terms(Visit &&visit)
{
  const dsph::CubicSplineKernel kernel(domain->dimension, smoothing_length());
  double **x = atom->x;
  const double cutoff_squared = cutoff * cutoff;
  // The pairs j > i of the full list, in its order: the newton-off half list LAMMPS
  // would build from it (npair_halffull), without storing it.  Only the pairs inside the
  // cutoff are kept (about half of those listed with the skin in 3D), so the store grows
  // when it must instead of holding room for every listed pair.
  std::size_t count = 0;
  pair_first.resize(list->inum + 1);
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    pair_first[ii] = count;
    if (pair_j.size() < count + jnum) {
      // reserve first: resize alone would double the capacity
      const std::size_t room = count + jnum + (count + jnum) / 8;
      pair_j.reserve(room);
      pair_j.resize(room);
      pair_w.reserve(room);
      pair_w.resize(room);
      pair_dw_over_r.reserve(room);
      pair_dw_over_r.resize(room);
    }
    for (int n = 0; n < jnum; ++n) {
      const int j = jlist[n] & NEIGHMASK;
      if (j <= i) continue;
      const double dx = xi - x[j][0], dy = yi - x[j][1], dz = zi - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      if (rsq >= cutoff_squared) continue;
      const double r = std::sqrt(rsq);
      double w, dw_dr;
      kernel.value_and_derivative(r, w, dw_dr);
      // grad_i W_ij = (dW/dr / r) x_ij; coincident particles have none.
      const double dw_over_r = r > 0.0 ? dw_dr / r : 0.0;
      pair_j[count] = j;
      pair_w[count] = w;
      pair_dw_over_r[count] = dw_over_r;
      ++count;
      visit(i, j, w, dw_over_r);
    }
  }
  pair_first[list->inum] = count;
  pair_count = count;
  pair_terms_current = true;
  pair_terms_step = update->ntimestep;
  interface_points_current = false;    // until the gradient pass finds them for these pairs
  gradient_moments_step = -1;
}

/* ---------------------------------------------------------------------- */

template <class Visit> inline void PairDSPH::for_each_pair(Visit &&visit) const
{
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    for (std::size_t p = pair_first[ii]; p < pair_first[ii + 1]; ++p) visit(p, i, pair_j[p]);
  }
}

/* ----------------------------------------------------------------------
   Whether a density summation would be the stock sum_j m_j W_ij (isph and cspm with
   summation_form mass), which gives an atom next to an interface the other material's
   masses.
------------------------------------------------------------------------- */

bool PairDSPH::sums_stock_masses() const
{
  return !number_density_summation &&
         (interface_method == dsph::Method::isph || interface_method == dsph::Method::cspm);
}

/* ----------------------------------------------------------------------
   The density of local atom i from its summed value: the summed value times the atom's
   calibration, which its first summation sets to make the input density come out.  A
   lattice's kernel sum is not exactly 1 / V (and an isph sum at a free surface not at
   all): without it, the first summation would replace the density the input set at rest
   by one with a pressure, which the run then releases as motion.
------------------------------------------------------------------------- */

void PairDSPH::set_summed_density(int i, double summed)
{
  if (!summation_calibration) {
    atom->rho[i] = summed;
    return;
  }
  double &calibration = fix->density_calibration(i);
  if (calibration == 0.0 && summed > 0.0) calibration = atom->rho[i] / summed;
  atom->rho[i] = calibration * summed;
}

/* ---------------------------------------------------------------------- */

void PairDSPH::sum_density()
{
  if (!summation) return;
  grow_work_arrays();
  if (domain->dimension == 2)
    sum_density_in<2>();
  else
    sum_density_in<3>();
}

/* ----------------------------------------------------------------------
   The density operator applied to f = m / V (or to the number density, times the own mass),
   its sums gathered over the step's pairs (build_pair_terms).
------------------------------------------------------------------------- */

template <int D> void PairDSPH::sum_density_in()
{
  using Field = Eigen::Matrix<double, 1, 1>;
  const int nall = atom->nlocal + atom->nghost;
  const int *type = atom->type;
  const double *mass = atom->mass;
  const dsph::CubicSplineKernel kernel(D, smoothing_length());

  // The number-density form sums f = n = 1 / V (isph: f = 1 with unit volumes) and takes
  // rho_i = m_i times the sum, so the other material's masses do not enter (Hu and Adams'
  // multi-phase density); the mass form sums f = m / V (isph: sum_j m_j W_ij).
  const bool number_form = number_density_summation && interface_method != dsph::Method::dsph &&
                           interface_method != dsph::Method::adaptive;
  const auto own_mass_factor = [&](int i) {
    return number_form ? mass[type[i]] : 1.0;
  };
  if (interface_method == dsph::Method::isph) {
    // sum_j (f_j / V_j) ... with V = 1: sum_j f_j W_ij whatever the volumes.
    for (int i = 0; i < nall; ++i) {
      material[i] = type_material[type[i]];
      volume[i] = 1.0;
      summed_density[i] = number_form ? 1.0 : mass[type[i]];
    }
    const auto *sums =
        gather_pair_sums<D, 1, dsph::kValueSums>(kernel, summed_density, 1, !pair_terms_fresh());
    for (int ii = 0; ii < list->inum; ++ii) {
      const int i = list->ilist[ii];
      set_summed_density(i, own_mass_factor(i) *
                                sums[i].finish(dsph::Method::isph, Field(summed_density[i])).f(0));
    }
    return;
  }

  compute_summation_volumes<D>(kernel);
  for (int i = 0; i < nall; ++i)
    summed_density[i] = (number_form ? 1.0 : mass[type[i]]) / volume[i];
  const auto *sums =
      gather_pair_sums<D, 1, dsph::kCorrectedValueSums>(kernel, summed_density, 1, false);
  const dsph::ParticleView view{atom->x[0], volume, material, summed_density};
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    const Field fi(summed_density[i]);
    if (interface_method == dsph::Method::adaptive && sums[i].foreign.count > 0) {
      // The adaptive choice needs the neighbours again (the own-material model fit).
      const int jnum = gather_candidates(i);
      set_summed_density(i, dsph::approximate(kernel, interface_method, view, i, candidates.data(),
                                              jnum, -1, jump_threshold)
                                .f);
    } else {
      set_summed_density(i, own_mass_factor(i) * sums[i].finish(interface_method, fi).f(0));
    }
  }
}

/* ----------------------------------------------------------------------
   The sums of the operator for the NF fields at field[stride * j + c] (with volume[] and
   material[] of local and ghost atoms), gathered over the step's pairs: each pair once, the
   kernel evaluated once for both atoms, written to local atoms only (a newton-off list
   holds a pair with a ghost on both ranks).  With `build`, this is the step's first pass:
   it finds the pairs (build_pair_terms) as it goes; otherwise it reads them.
------------------------------------------------------------------------- */

template <int D, int NF, unsigned Sums>
const dsph::ParticleSums<D, NF, Sums> *
PairDSPH::gather_pair_sums(const dsph::CubicSplineKernel &kernel, const double *field, int stride,
                           bool build)
{
  using Sum = dsph::ParticleSums<D, NF, Sums>;
  using Vec = Eigen::Matrix<double, D, 1>;
  using Fields = Eigen::Matrix<double, NF, 1>;
  const int nlocal = atom->nlocal;
  Sum *sums = sums_room<Sum>(nlocal);
  const auto fields_of = [&](int j) {
    return Fields(Eigen::Map<const Fields>(field + static_cast<long>(stride) * j));
  };
  const double w0 = kernel.value(0.0);
  for (int i = 0; i < nlocal; ++i) new (sums + i) Sum(w0 * volume[i], fields_of(i));
  sums = std::launder(sums);

  double **x = atom->x;
  const auto add = [&](int i, int j, double w, double dw_over_r) {
    Vec xij;
    for (int a = 0; a < D; ++a) xij(a) = x[i][a] - x[j][a];
    Vec grad_i = Vec::Zero();
    if constexpr (Sum::Set::kNeedsGradient) grad_i = dw_over_r * xij;
    dsph::add_pair<D, NF, Sums>(sums[i], j < nlocal ? &sums[j] : nullptr,
                                material[i] == material[j], w, grad_i, xij, volume[i], volume[j],
                                fields_of(i), fields_of(j));
  };
  if (build) {
    build_pair_terms(add);
  } else {
    for_each_pair([&](std::size_t p, int i, int j) {
      add(i, j, pair_w[p], pair_dw_over_r[p]);
    });
  }
  return sums;
}

/* ----------------------------------------------------------------------
   Room for n sums of one kind in the shared buffer, not yet constructed.  The kinds are
   plain values (trivially destructible): a pass constructs its own over the last pass's.
------------------------------------------------------------------------- */

template <class Sum> Sum *PairDSPH::sums_room(int n)
{
  static_assert(std::is_trivially_destructible_v<Sum>, "sums are overwritten, never destroyed");
  static_assert(alignof(Sum) <= alignof(std::max_align_t), "the buffer's alignment");
  return static_cast<Sum *>(buffer_room(static_cast<std::size_t>(n) * sizeof(Sum), false));
}

/* ----------------------------------------------------------------------
   The shared buffer with room for `bytes` from its start.  A pass's sums need nothing of
   what it held (keep false): a buffer that must grow is given up first and made again at
   exactly the size (resize alone would double it, and the kinds grow pass by pass in a
   step).  The interface weights grow it block by block and keep what is written (keep
   true): by an eighth at least, so that each block does not copy the whole.
------------------------------------------------------------------------- */

void *PairDSPH::buffer_room(std::size_t bytes, bool keep)
{
  const std::size_t words = (bytes + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t);
  if (sums_buffer.size() < words) {
    if (words > sums_buffer.capacity()) {
      if (keep) {
        sums_buffer.reserve(std::max(words, sums_buffer.capacity() + sums_buffer.capacity() / 8));
      } else {
        std::vector<std::max_align_t>().swap(sums_buffer);
        sums_buffer.reserve(words);
      }
    }
    sums_buffer.resize(words);
  }
  return sums_buffer.data();
}

/* ----------------------------------------------------------------------
   The volumes of density summation for the normalised operators (cspm, dsph, adaptive), in
   volume[] of local and ghost atoms; material[] filled too.
------------------------------------------------------------------------- */

template <int D> void PairDSPH::compute_summation_volumes(const dsph::CubicSplineKernel &kernel)
{
  const int nall = atom->nlocal + atom->nghost;
  const int *type = atom->type;
  for (int i = 0; i < nall; ++i) {
    material[i] = type_material[type[i]];
    volume[i] = 1.0;
    summed_density[i] = 1.0;
  }
  const bool refine =
      interface_method == dsph::Method::dsph || interface_method == dsph::Method::adaptive;

  // Volumes from the current positions, V = 1 / sum_k W (all materials): the value sums of
  // f = 1 with unit volumes.  With last step's m / rho instead, the normalised sums would
  // ignore compression altogether, and a continuity density filtered by them every step
  // drifts (measured in the shock tube).  The same pass finds the interface atoms.
  const auto *number_density =
      gather_pair_sums<D, 1, dsph::kWeightSum>(kernel, summed_density, 1, !pair_terms_fresh());
  interface_atoms.clear();
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    volume[i] = 1.0 / (number_density[i].same.w + number_density[i].foreign.w);
    if (number_density[i].foreign.count > 0) interface_atoms.push_back(i);
  }
  forward_volumes();
  if (!refine) return;

  // Where the spacing jumps at an interface, 1 / sum W is biased by the other material's
  // particles; a few fixed-point steps from the own material alone remove that bias.
  // The positions stay through the steps: each interface atom's kernel weights once.  They
  // go to the sums buffer, whose sums the volumes above have read and which the density's
  // sums (sum_density_in) overwrite next: one block per atom in interface_atoms' order, the
  // count of its neighbours in the support and the neighbours (ints, to a whole double),
  // then their weights.
  const dsph::ParticleView geometry{atom->x[0], volume, material, nullptr};
  const auto int_bytes = [](int count) {
    return whole_doubles((static_cast<std::size_t>(count) + 1) * sizeof(int));
  };
  const auto block_bytes = [&](int count) {
    return int_bytes(count) + static_cast<std::size_t>(count) * sizeof(double);
  };
  std::size_t used = 0;
  for (const int i : interface_atoms) {
    const int jnum = gather_candidates(i);
    // Room for all candidates; the weights then move down behind the neighbours kept.
    char *block = static_cast<char *>(buffer_room(used + block_bytes(jnum), true)) + used;
    int *header = reinterpret_cast<int *>(block);
    double *weights = reinterpret_cast<double *>(block + int_bytes(jnum));
    const int count = dsph::supported_weights(kernel, atom->x[0], i, candidates.data(), jnum,
                                              header + 1, weights);
    header[0] = count;
    std::memmove(block + int_bytes(count), weights,
                 static_cast<std::size_t>(count) * sizeof(double));
    used += block_bytes(count);
  }
  const double self_weight = kernel.value(0.0);
  const char *blocks = reinterpret_cast<const char *>(sums_buffer.data());
  for (int step = 0; step < INTERFACE_VOLUME_STEPS; ++step) {
    std::size_t at = 0;
    for (const int i : interface_atoms) {
      const int *header = reinterpret_cast<const int *>(blocks + at);
      const int count = header[0];
      const double *weights = reinterpret_cast<const double *>(blocks + at + int_bytes(count));
      summed_density[i] =
          dsph::own_material_volume(geometry, i, header + 1, weights, count, self_weight);
      at += block_bytes(count);
    }
    for (const int i : interface_atoms) volume[i] = summed_density[i];
    forward_volumes();
  }
}

/* ----------------------------------------------------------------------
   The neighbours of local atom i in candidates (the core's index list); returns their count.
------------------------------------------------------------------------- */

int PairDSPH::gather_candidates(int i)
{
  const int *jlist = list->firstneigh[i];
  const int jnum = list->numneigh[i];
  candidates.resize(jnum);
  for (int n = 0; n < jnum; ++n) candidates[n] = jlist[n] & NEIGHMASK;
  return jnum;
}

/* ---------------------------------------------------------------------- */

void PairDSPH::forward_volumes()
{
  comm_stage = CommStage::VOLUME;
  comm->forward_comm(this, 1);
  comm_stage = CommStage::STATE;
}

/* ----------------------------------------------------------------------
   The velocity gradient of every local atom by the interface operator, from the current
   velocities and positions: fix dsph calls it before each force evaluation (in a step,
   with the half-step velocity at the new positions, so that density and stress advance as
   leapfrog does) and in the set-up of a run (outputs only).  Writes the strain rate, spin,
   interface and fallback columns of fix dsph and drho = -rho tr L (0 with summation).
------------------------------------------------------------------------- */

bool PairDSPH::motion_needs_velocity_gradient() const
{
  return !summation || !pressure_only || viscosity_switch != ViscositySwitch::NONE ||
         interface_method != dsph::Method::isph || consistent_split;
}

void PairDSPH::compute_velocity_gradient(bool outputs)
{
  grow_work_arrays();
  // Ghosts need their owners' velocity and density (summed in pre_force just before; atom
  // style sph communicates rho, esph and vest at the start of the step only), and their
  // energy: in a run's set-up fix dsph takes the last half step of work out of it after the
  // ghosts were made (the set-up forces see the energy the last forces saw).
  comm_stage = CommStage::VELOCITY;
  comm->forward_comm(this, 5);
  comm_stage = CommStage::STATE;
  if (!outputs && !motion_needs_velocity_gradient()) {
    // The motion is the same without the pass (fix dsph strain_rate no); its outputs read 0.
    for (int ii = 0; ii < list->inum; ++ii) {
      const int i = list->ilist[ii];
      double *state = fix->state[i];
      std::fill(state + FixDSPH::STRAIN_RATE, state + FixDSPH::STRAIN_RATE + 6, 0.0);
      std::fill(state + FixDSPH::SPIN, state + FixDSPH::SPIN + 3, 0.0);
      state[FixDSPH::INTERFACE] = state[FixDSPH::FALLBACK] = 0.0;
      atom->drho[i] = 0.0;
    }
    fix->interface_count = fix->fallback_count = 0;
    fix->max_strain_rate = 0.0;
    return;
  }
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; ++i) point_eos(i);
  stop_on_bad_points();
  if (!pair_terms_fresh()) build_pair_terms();

  // ISPH's velocity gradient needs only the difference sums; the normalised operators need
  // the corrected ones.
  const bool isph = interface_method == dsph::Method::isph;
  if (domain->dimension == 2) {
    if (isph)
      velocity_gradient_in<2, dsph::kGradientSums>();
    else
      velocity_gradient_in<2, dsph::kCorrectedGradientSums>();
  } else {
    if (isph)
      velocity_gradient_in<3, dsph::kGradientSums>();
    else
      velocity_gradient_in<3, dsph::kCorrectedGradientSums>();
  }
}

/* ---------------------------------------------------------------------- */

template <int D, unsigned Sums> void PairDSPH::velocity_gradient_in()
{
  using Sum = dsph::ParticleSums<D, D, Sums>;
  using VecD = Eigen::Matrix<double, D, 1>;
  using Block = Eigen::Matrix<double, D, D, Eigen::RowMajor>;    // velocity_gradient's layout
  double **x = atom->x;
  double **v = atom->v;
  const double *rho = atom->rho;
  double *drho = atom->drho;
  const dsph::CubicSplineKernel kernel(D, smoothing_length());
  const auto *sums = gather_pair_sums<D, D, Sums>(kernel, v[0], 3, false);
  const auto velocity_of = [&](int j) {
    return VecD(Eigen::Map<const VecD>(v[j]));
  };

  // L(a, b) = d v_a / d x_b by the interface operator.
  const dsph::ParticleView view{x[0], volume, material, nullptr};
  int interfaces = 0, fallbacks = 0;
  bool any_own_material = false;
  const bool all_divergence_wanted = density_rate_all && !summation && Sum::Set::kMoment;
  if (all_divergence_wanted) grow_exactly(all_divergence, atom->nlocal);
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    Eigen::Map<Block> L(velocity_gradient[i]);
    L.setZero();
    bool interface, fallback, own;
    if (interface_method == dsph::Method::isph) {
      // Galilean invariant: sum (v_j - v_i) grad W V (the stock continuity form).  The
      // static contract's sum v_j grad W V would give a body in uniform motion a density
      // rate at its free surfaces.
      L = (sums[i].same.dg + sums[i].foreign.dg).transpose();
      interface = sums[i].foreign.count > 0;
      fallback = own = false;
    } else if (interface_method == dsph::Method::adaptive && sums[i].foreign.count > 0) {
      // The adaptive choice needs the neighbours again (the own-material model fit).
      const int jnum = gather_candidates(i);
      const dsph::VelocityGradient gradient = dsph::approximate_velocity_gradient(
          kernel, interface_method, view, v[0], i, candidates.data(), jnum, -1, jump_threshold);
      // Its rows and columns beyond D are zero.
      for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b) L(a, b) = gradient.L[a][b];
      interface = gradient.interface;
      fallback = gradient.fallback;
      own = gradient.own_material;
    } else {
      const dsph::FieldsResult<D, D> gradient = sums[i].finish(interface_method, velocity_of(i));
      // grad(a, c) = d v_c / d x_a, so L = grad^T.
      L = gradient.grad.transpose();
      interface = gradient.interface;
      fallback = gradient.fallback;
      own = gradient.own_material;
    }
    // density_rate all: CSPM's divergence over every material for the density of an atom
    // whose gradient is its own material's (docs/choices.md, "The penetration example").
    if (all_divergence_wanted && own)
      all_divergence[i] = sums[i].finish(dsph::Method::cspm, velocity_of(i)).grad.trace();
    own_material[i] = own;
    at_interface[i] = interface;
    any_own_material = any_own_material || own;
    fix->state[i][FixDSPH::INTERFACE] = interface ? 1.0 : 0.0;
    fix->state[i][FixDSPH::FALLBACK] = fallback ? 1.0 : 0.0;
    interfaces += interface;
    fallbacks += fallback;
  }
  if (interface_velocity) add_interface_velocity<D, Sum>(sums, any_own_material);
  if (Sum::Set::kMoment && summation) gradient_moments_step = update->ntimestep;

  // Strain rate, spin and density rate.
  double max_strain_rate = 0.0;
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    // The outputs and switches take L as 3 x 3, zero beyond D (as the gradient operators give).
    Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
    L.template topLeftCorner<D, D>() = Eigen::Map<const Block>(velocity_gradient[i]);
    const Eigen::Matrix3d Dij = 0.5 * (L + L.transpose());
    double *state = fix->state[i];
    dsph::symmetric_to_voigt(Dij, state + FixDSPH::STRAIN_RATE);
    dsph::skew_to_components(0.5 * (L - L.transpose()), state + FixDSPH::SPIN);
    const bool all = all_divergence_wanted && own_material[i];
    drho[i] = summation ? 0.0 : -rho[i] * (all ? all_divergence[i] : L.trace());
    // An atom at its material's spall limit has failed in tension: further expansion opens
    // voids instead of thinning the solid, so its density no longer falls.  (Without this,
    // continuity lets it fall without bound, and the volumes m / rho of the normalised sums
    // grow with it: docs/choices.md, "Spall strength".)
    if (drho[i] < 0.0 && materials[material[i]].at_spall_limit(pressure[i])) drho[i] = 0.0;
    max_strain_rate = MAX(max_strain_rate, dsph::strain_rate_norm(Dij));
    if (viscosity_switch == ViscositySwitch::BALSARA)
      shock_factor[i] = dsph::balsara_factor(L, sound_speed[i], smoothing_length());
    else if (viscosity_switch == ViscositySwitch::SHEAR)
      shock_factor[i] = dsph::shear_switch_factor(L, sound_speed[i], smoothing_length(), D);
  }
  fix->interface_count = interfaces;
  fix->fallback_count = fallbacks;
  fix->max_strain_rate = max_strain_rate;
}

/* ---------------------------------------------------------------------- */

void PairDSPH::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  grow_work_arrays();
  // Ghosts need the owners' current density (continuity or summation in pre_force),
  // velocity estimate (fix dsph may reset it in setup) and deviatoric stress.
  comm->forward_comm(this);

  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; ++i) point_state(i);
  stop_on_bad_points();
  if (!pair_terms_fresh()) build_pair_terms();
  // isph's gradient is its plain difference sum: it needs no matrices (gradient_of).
  if (uses_corrections()) {
    if (domain->dimension == 2)
      compute_corrections<2>();
    else
      compute_corrections<3>();
  }
  if (domain->dimension == 2)
    compute_in<2>();
  else
    compute_in<3>();
}

/* ----------------------------------------------------------------------
   One pass over the step's pairs: forces, energy rates and XSPH, each pair evaluated once and
   written to both atoms (to local atoms only: a newton-off list holds a pair with a ghost
   on both ranks).
------------------------------------------------------------------------- */

template <int D> void PairDSPH::compute_in()
{
  using VecD = Eigen::Matrix<double, D, 1>;
  double **x = atom->x;
  double **f = atom->f;
  double **vest = atom->vest;
  const double *rho = atom->rho;
  double *desph = atom->desph;
  const double *esph = atom->esph;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int nmaterials = static_cast<int>(materials.size());
  const double h = smoothing_length();
  const dsph::CubicSplineKernel kernel(D, h);
  const bool xsph = xsph_epsilon > 0.0;
  const bool artificial_stress = artificial_stress_epsilon > 0.0;

  const auto velocity_of = [&](int j) {
    return VecD(Eigen::Map<const VecD>(vest[j]));
  };
  // stress_form corrected: each side's stress acts through the matrix its velocity gradient
  // gives the pair (CSPM's M^-1, isph's identity), so that the pair force is the adjoint of
  // the two gradients and each side's share of the work is its own stress's power on its
  // own strain rate.
  // The correction matrices are stored D x D, row major (grow_work_arrays).
  using Block = Eigen::Matrix<double, D, D, Eigen::RowMajor>;
  // The matrix i's gradient applies to grad_i W_ij, times grad_w: its own material's (DSPH
  // at an interface), DSPH's interface-velocity weight of the raw velocities through all
  // neighbours' for a foreign pair, CSPM's over all neighbours otherwise (isph: I).
  const auto gradient_of = [&](int i, int j, const VecD &grad_w) -> VecD {
    if (interface_method == dsph::Method::isph) return grad_w;    // its difference sum
    if (material[i] == material[j]) return Eigen::Map<const Block>(own_correction[i]) * grad_w;
    const VecD through_all = Eigen::Map<const Block>(all_correction[i]) * grad_w;
    if (!own_material[i] || !interface_velocity || in_contact(i, j)) return through_all;
    return dsph::interface_gap_weight(rho[i] * sound_speed[i], rho[j] * sound_speed[j],
                                      interface_distance[i], interface_distance[j]) *
           through_all;
  };
  // Every side acts through grad W itself unless the forces are corrected by a matrix
  // (isph's is I): decided once, so that the common pair takes no call per side.
  const bool plain_sides = !corrected_forces || interface_method == dsph::Method::isph;
  // The interface traction needs this step's interface points (the gradient pass before the
  // forces finds them; a force evaluation without one takes none), for its pairs with a local
  // interface atom (those the gradient pass found them for).
  const bool traction_current = dissipation_pairs && interface_points_current && pair_terms_fresh();
  // Its limiters (dsph::interface_limiters) from what the forces see: the velocity estimate
  // and the velocity gradient of the state (fix dsph's strain rate and spin, which the stress
  // update took and a restart carries), so that a continued run's set-up forces are the last
  // ones.  Found pair by pair as the pass comes to them: it changes none of their inputs.
  const auto limiter_side_of = [&](int k) {
    dsph::InterfaceSide<D> side;
    const double *state = fix->state[k];
    const Eigen::Matrix3d L = dsph::symmetric_from_voigt(state + FixDSPH::STRAIN_RATE) +
                              dsph::skew_from_components(state + FixDSPH::SPIN);
    for (int a = 0; a < D; ++a) side.velocity(a) = vest[k][a];
    side.gradient = L.topLeftCorner<D, D>();
    side.impedance = 0.0;    // not read by the limiters
    side.distance = interface_distance[k];
    return side;
  };
  for (int i = 0; i < nlocal; ++i) {
    double *xsph_i = fix->state[i] + FixDSPH::XSPH;
    xsph_i[0] = xsph_i[1] = xsph_i[2] = 0.0;
  }

  // Only the in-plane block of a stress acts in 2D (grad W has no z component).
  using MatD = Eigen::Matrix<double, D, D>;
  const auto block_of = [](const double *voigt) {
    return MatD(dsph::symmetric_from_voigt(voigt).template topLeftCorner<D, D>());
  };
  for (int i = 0; i < nlocal; ++i) pair_force[i][0] = pair_force[i][1] = pair_force[i][2] = 0.0;
  const bool limited_cooling = limits_cooling();
  const double dt = update->dt;
  cooling_pairs.clear();
  if (limited_cooling) std::fill(cooling_scale, cooling_scale + nlocal, 0.0);
  // The pairs come grouped by i.  i's state is read once for its pairs (the writes to j's
  // force and energy rate would otherwise make the compiler read it again for every pair),
  // and its force and energy rate add up in locals, stored after its last pair.
  for (int ii = 0; ii < list->inum; ++ii) {
    if (pair_first[ii] == pair_first[ii + 1]) continue;
    const int i = list->ilist[ii];
    VecD x_i;
    for (int a = 0; a < D; ++a) x_i(a) = x[i][a];
    const VecD v_i = velocity_of(i);
    const double mi = mass[type[i]], rho_i = rho[i], sound_speed_i = sound_speed[i];
    const double inverse_density_i = inverse_density[i];
    const double held_i = std::max(esph[i], 0.0);
    const int material_i = material[i];
    VecD force_current = VecD::Zero();
    double desph_current = 0.0;
    for (std::size_t p = pair_first[ii]; p < pair_first[ii + 1]; ++p) {
      const int j = pair_j[p];
      const double pair_weight = pair_w[p], dw_over_r = pair_dw_over_r[p];
      // Coincident particles exert no force on each other.
      if (dw_over_r == 0.0) continue;
      const bool j_local = j < nlocal;
      VecD xij;
      for (int a = 0; a < D; ++a) xij(a) = x_i(a) - x[j][a];
      const VecD grad_w = dw_over_r * xij;
      const VecD vij = v_i - velocity_of(j);

      const double mj = mass[type[j]];
      // i's share of a cooling (a power > 0) that auto draws from the two atoms as they hold
      // internal energy, each within its bound for the step, the remainder by `fallback`.
      const auto held_share_of_i = [&](double fallback, double cooling) {
        return dsph::held_share(fallback, cooling * dt, held_i, std::max(esph[j], 0.0),
                                pair_weight * mj * inverse_density[j],
                                pair_weight * mi * inverse_density_i);
      };
      // The viscosity switch scales the linear term only: the quadratic one keeps atoms from
      // running through each other where the flow shears (docs/choices.md, "Viscosity switch").
      const double alpha =
          viscosity_switch != ViscositySwitch::NONE
              ? viscosity_alpha * dsph::switch_pair_factor(shock_factor[i], shock_factor[j])
              : viscosity_alpha;
      const double artificial_viscosity =
          dsph::monaghan_viscosity(alpha, viscosity_beta, cutoff, vij.dot(xij), xij.squaredNorm(),
                                   0.5 * (sound_speed_i + sound_speed[j]), 0.5 * (rho_i + rho[j]));
      // The force and the work rates of the two atoms (together minus the force's work, so
      // that energy is conserved): half each, or with stress_form corrected each side's own
      // stress term, which is its own power (docs/choices.md, "Interface dynamics").
      // Each side's sigma / rho times its weight: 1 / rho_i (squared), 1 / rho_j (product), or
      // 2 / (rho_i + rho_j) (weighted: the density-weighted interface stress, which balances a
      // bonded interface under a common acceleration; docs/choices.md, "Interface dynamics").
      const PairRule &rule = pair_rules[material_i * nmaterials + material[j]];
      const char form = rule.form;
      const bool contact = rule.contact;
      // auto follows each atom's own work (own split, cooling drawn by the energy held)
      // where an atom's energy is kept; between two Tait fluids only the sum is, and the
      // plain half split keeps it at less cost.
      const bool draw_held = work_split == WorkSplit::AUTO && rule.energy_kept;
      // Between bonded solids the acoustic interface traction's velocity terms (they only
      // heat, half and half as the viscosity): the normal one merged with the viscosity, the
      // tangential one where neither side yields (a yielding side has no elastic shear
      // stiffness to resist the sliding with).
      double viscosity = artificial_viscosity;
      VecD sliding_term = VecD::Zero();
      if (rule.dissipates && traction_current) {
        if (at_interface[i] || (j_local && at_interface[j])) {
          const dsph::InterfaceLimiters limiters =
              dsph::interface_limiters<D>(limiter_side_of(i), limiter_side_of(j), xij);
          viscosity = dsph::combined_normal_viscosity(
              artificial_viscosity,
              dsph::interface_normal_viscosity(
                  interface_dissipation,
                  dsph::series_impedance(rho_i * sound_speed_i, rho[j] * sound_speed[j]),
                  limiters.normal, vij.dot(xij), xij.norm(), rho_i, rho[j]));
          const auto shear_impedance_of = [&](int k) {
            if (fix->yielded(k) != 0.0) return 0.0;
            return std::sqrt(rho[k] * materials[material[k]].strength.shear_modulus);
          };
          sliding_term = dsph::interface_shear_term<D>(
              interface_dissipation,
              dsph::series_impedance(shear_impedance_of(i), shear_impedance_of(j)),
              limiters.tangential, vij, xij, rho_i, rho[j]);
        }
      }
      // auto between solids with dsph and adaptive: a side whose gradient is its own
      // material's with the interface velocity takes a foreign neighbour by the interface
      // velocity's share 2 Z_j / (Z_i + Z_j) (at the interface point half-way), and its stress
      // acts with that share (the force then is nearly that gradient's adjoint); a side whose
      // gradient takes every material (CSPM's) takes the product form, as do pairs in contact
      // (init_style; docs/choices.md, "A stable bonded interface").
      const auto share_weight = [&](int side, int other) {
        if (!own_material[side]) return inverse_density[other];
        return dsph::interface_share(rho[side] * sound_speed[side],
                                     rho[other] * sound_speed[other]) *
               inverse_density[other];
      };
      const double mean_weight = form == WEIGHTED_PAIR ? 2.0 / (rho_i + rho[j]) : 0.0;
      const double weight_i = form == SQUARED_PAIR        ? inverse_density_i
                              : form == PRODUCT_PAIR      ? inverse_density[j]
                              : form == WEIGHTED_OWN_PAIR ? share_weight(i, j)
                                                          : mean_weight;
      const double weight_j = form == SQUARED_PAIR        ? inverse_density[j]
                              : form == PRODUCT_PAIR      ? inverse_density_i
                              : form == WEIGHTED_OWN_PAIR ? share_weight(j, i)
                                                          : mean_weight;
      VecD force;
      double work_i, work_j;
      // each side's own stress term along x_ij: contact shares its work by them
      double push_i = 0.0, push_j = 0.0;
      const VecD grad_i = plain_sides ? grad_w : gradient_of(i, j, grad_w);
      const VecD grad_j = plain_sides ? grad_w : gradient_of(j, i, grad_w);
      if (pressure_only) {
        // sigma = -p I on both sides: the pair tensor is a multiple of I (the same numbers
        // as the tensor path below, without the d x d work).
        const double own_i = stress_over_rho[i][0] * weight_i;
        const double own_j = stress_over_rho[j][0] * weight_j;
        const VecD shared = dw_over_r * sliding_term - viscosity * grad_w;
        force = (mi * mj) * (own_i * grad_i + own_j * grad_j + shared);
        work_i = corrected_forces ? (mi * mj) * (own_i * grad_i + 0.5 * shared).dot(vij)
                                  : 0.5 * force.dot(vij);
        work_j = force.dot(vij) - work_i;
        if (contact) {
          push_i = own_i * grad_i.dot(xij);
          push_j = own_j * grad_j.dot(xij);
        }
      } else {
        // squared: sigma_i/rho_i^2 + sigma_j/rho_j^2; product: (sigma_i + sigma_j)/(rho_i rho_j).
        const VecD own_i = (block_of(stress_over_rho[i]) * weight_i) * grad_i;
        const VecD own_j = (block_of(stress_over_rho[j]) * weight_j) * grad_j;
        VecD shared = dw_over_r * sliding_term - viscosity * grad_w;
        if (artificial_stress) {
          // f = W(r) / W(mean spacing), the spacing from the particle volumes.
          const double ratio = pair_weight / kernel.value(0.5 * (spacing[i] + spacing[j]));
          shared += ((block_of(artificial[i]) + block_of(artificial[j])) *
                     (ratio * ratio * ratio * ratio)) *
                    grad_w;
        }
        force = (mi * mj) * (own_i + own_j + shared);
        work_i =
            corrected_forces ? (mi * mj) * (own_i + 0.5 * shared).dot(vij) : 0.5 * force.dot(vij);
        work_j = force.dot(vij) - work_i;
        if (contact) {
          push_i = own_i.dot(xij);
          push_j = own_j.dot(xij);
        }
      }
      // work_split auto: own away from interfaces (both atoms' gradients CSPM's) and at
      // interfaces with cspm; half for a pair with an interface atom of dsph or adaptive,
      // and for a pair whose energy acts on neither atom's state.
      const bool own_split =
          consistent_split &&
          (work_split == WorkSplit::OWN ||
           ((work_split != WorkSplit::AUTO || rule.energy_kept) &&
            (interface_method == dsph::Method::cspm || (!at_interface[i] && !at_interface[j]))));
      if (own_split && !contact) {
        // Each atom first takes its own stress's power on its own strain rate in this pair
        // (the adjoint of its gradient), the rest of the pair's work in proportion to it.
        const auto own_heat = [&](int k, int other) {
          const VecD g = gradient_of(k, other, grad_w);
          VecD term = pressure_only ? VecD(stress_over_rho[k][0] * g)
                                    : VecD(block_of(stress_over_rho[k]) * g);
          return -(mi * mj) * inverse_density[other] * term.dot(vij);
        };
        const double heat_i = own_heat(i, j), heat_j = own_heat(j, i);
        const double total = -force.dot(vij);
        const double rest = total - heat_i - heat_j;
        // auto draws a rest that cools from the two atoms as they hold internal energy, each
        // within its bound for the step (dsph::held_share), the remainder by the own terms'
        // sizes: an atom at zero (a free corner under an elastic release) is then not cooled
        // below it by work its own strain rate does not see (docs/choices.md, "Energy split").
        double rest_share = share_of(heat_i, heat_j);
        if (rest < 0.0 && draw_held) rest_share = held_share_of_i(rest_share, -rest);
        work_i = -(heat_i + rest_share * rest);
        work_j = force.dot(vij) - work_i;
      } else if (consistent_split && !contact) {
        // An interface pair of dsph or adaptive: its heating half and half.  auto draws its
        // cooling from the two atoms as they hold internal energy, each within its bound for
        // the step, the remainder half and half, so that the work DSPH's own-material strain
        // rates do not account for does not cool an atom below zero.
        // afford shares it half and half as far as each atom can afford its half within the
        // step, which needs every pair's cooling first (after this loop, with the ghosts').
        const double total = -force.dot(vij);
        if (total < 0.0 && limited_cooling) {
          cooling_pairs.push_back({i, j, total});
          cooling_scale[i] -= 0.5 * total;
          if (j_local) cooling_scale[j] -= 0.5 * total;
          work_i = work_j = 0.0;
        } else if (total < 0.0) {
          work_i = -(draw_held ? held_share_of_i(0.5, -total) : 0.5) * total;
          work_j = force.dot(vij) - work_i;
        }
      }
      if (contact) {
        // Bodies of different materials in contact push each other apart along the line
        // between the two atoms and never pull or shear: no sticking, no friction.  The work
        // is shared as the two sides' own stresses push (the compressed side pays for the
        // rebound), half and half where neither does.
        const double push = force.dot(xij);
        force = push > 0.0 ? VecD((push / xij.squaredNorm()) * xij) : VecD(VecD::Zero());
        const double work = force.dot(vij);
        work_i = share_of(push_i, push_j) * work;
        work_j = work - work_i;
      }
      // The pair terms are symmetric in i and j and grad W antisymmetric: j gets -force.
      force_current += force;
      desph_current -= work_i;
      if (j_local) {
        for (int a = 0; a < D; ++a) pair_force[j][a] -= force(a);
        desph[j] -= work_j;
      }
      if (xsph) {
        const double weight = pair_weight / (0.5 * (rho_i + rho[j]));
        double *xsph_i = fix->state[i] + FixDSPH::XSPH;
        for (int a = 0; a < D; ++a) xsph_i[a] -= (mj * weight) * vij(a);
        if (j_local) {
          double *xsph_j = fix->state[j] + FixDSPH::XSPH;
          for (int a = 0; a < D; ++a) xsph_j[a] += (mi * weight) * vij(a);
        }
      }
      if (evflag) {
        const double fz = D == 3 ? force(D - 1) : 0.0;
        ev_tally_xyz(i, j, nlocal, 0, 0.0, 0.0, force(0), force(1), fz, x[i][0] - x[j][0],
                     x[i][1] - x[j][1], x[i][2] - x[j][2]);
      }
    }
    for (int a = 0; a < D; ++a) pair_force[i][a] += force_current(a);
    desph[i] += desph_current;
  }
  // The pair's forces go to f once, after their sum (the same numbers where f is clear when
  // the pair runs, as it is unless a fix adds forces in pre_force).
  for (int i = 0; i < nlocal; ++i)
    for (int a = 0; a < D; ++a) f[i][a] += pair_force[i][a];
  pair_terms_current = false;    // positions move before the next use
  if (limited_cooling) share_interface_cooling(nlocal, esph, desph);
  if (work_split == WorkSplit::AUTO) cover_shortfalls(nlocal, esph, desph);

  double min_crossing_time = INFINITY;
  tagint min_crossing_atom = 0;
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    if (xsph)
      for (int a = 0; a < 3; ++a) fix->state[i][FixDSPH::XSPH + a] *= xsph_epsilon;
    const double speed =
        std::sqrt(vest[i][0] * vest[i][0] + vest[i][1] * vest[i][1] + vest[i][2] * vest[i][2]);
    const double signal = sound_speed[i] + speed;
    if (signal > 0.0 && h / signal < min_crossing_time) {
      min_crossing_time = h / signal;
      min_crossing_atom = atom->tag[i];
    }
  }
  fix->min_crossing_time = min_crossing_time;
  fix->min_crossing_atom = min_crossing_atom;
}

/* ----------------------------------------------------------------------
   work_split auto: an atom whose internal energy the step would take below zero takes what
   it lacks from its neighbours as they hold energy, each neighbour j at most held_j W_ij V_j
   (its weight in the short atom's kernel sum), all of them in the same proportion; what
   they cannot give comes from every atom in proportion to the energy it will hold.  The
   pairs' work is fixed by the forces, and where the forces are not the adjoint of the
   strain rates (squared and product forms with CSPM or DSPH gradients) no split of each
   pair's work can follow every atom's own compression: in an elastic contact the atoms on
   it, which hold nothing when it lands, were cooled below zero (docs/choices.md, "Energy
   split").  Moving energy only to where it is missing conserves the total exactly and leaves
   every step without a short atom as it was.  Only atoms of materials whose state depends on
   the energy (Material::energy_dependent) or that have strength are covered: a Tait fluid's
   energy is a record whose sum is kept.
------------------------------------------------------------------------- */

void PairDSPH::cover_shortfalls(int nlocal, const double *esph, double *desph)
{
  if (!any_keeps_atom_energy) return;
  const double dt = update->dt;
  cover_time_step = dt;
  const double *mass = atom->mass;
  const int *type = atom->type;
  // The energy fix dsph will give i at the end of the step and the start of the next: its
  // rate less the work corrections of the two half kicks, which together are one correction
  // over a kick of dtfm f (FixDSPH::work_correction with 2 dtfm), v the half-step velocity.
  // The set-up forces of a continued run see the whole-step velocity, which is that
  // half-step velocity plus dtfm f already (so that two runs give one run's energies).
  const double dtf = update->setupflag ? 0.0 : dt * force->ftm2v;
  const auto next_energy = [&](int i) {
    return esph[i] + dt * (desph[i] - fix->work_correction(i, dtf / mass[type[i]]));
  };
  // Only an atom whose material keeps each atom's energy (keeps_atom_energy) can be short.
  const auto short_of = [&](int i) {
    return keeps_atom_energy[material[i]] ? std::max(-next_energy(i), 0.0) : 0.0;
  };
  int any = 0;
  for (int ii = 0; ii < list->inum && !any; ++ii) any = short_of(list->ilist[ii]) > 0.0;
  int any_all = 0;
  MPI_Allreduce(&any, &any_all, 1, MPI_INT, MPI_MAX, world);
  if (!any_all) return;

  // Per atom: the energy it lacks, then the held energy of its neighbours weighted by W_ij V_j.
  shortfall.assign(2 * static_cast<std::size_t>(nlocal + atom->nghost), 0.0);
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    shortfall[2 * i] = short_of(i);
  }
  const auto held_weight = [&](int k, std::size_t p) {
    return std::max(esph[k], 0.0) * pair_w[p] * mass[type[k]] * inverse_density[k];
  };
  for_each_pair([&](std::size_t p, int i, int j) {
    if (shortfall[2 * i] > 0.0) shortfall[2 * i + 1] += held_weight(j, p);
    if (j < nlocal && shortfall[2 * j] > 0.0) shortfall[2 * j + 1] += held_weight(i, p);
  });
  comm_stage = CommStage::SHORTFALL;
  comm->forward_comm(this, 2);
  comm_stage = CommStage::STATE;
  const auto cover = [&](int k) {
    return dsph::shortfall_cover(shortfall[2 * k], shortfall[2 * k + 1]);
  };
  // A pair with a ghost is on both ranks: each gives or takes for its local atom only.
  for_each_pair([&](std::size_t p, int i, int j) {
    if (shortfall[2 * j] > 0.0) desph[i] -= cover(j) * held_weight(i, p) / dt;
    if (j < nlocal && shortfall[2 * i] > 0.0) desph[j] -= cover(i) * held_weight(j, p) / dt;
  });
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    if (shortfall[2 * i] > 0.0) desph[i] += cover(i) * shortfall[2 * i + 1] / dt;
  }

  // What the neighbours could not give (or a giver's own step took below zero) from every atom.
  top_up_from_all(next_energy, [&](int i, double energy) {
    desph[i] += energy / dt;
  });
}

/* ----------------------------------------------------------------------
   What short atoms (of materials that keep each atom's energy) still lack after
   `next_energy`, from every atom in proportion to the energy it will hold, handed out by
   add(i, energy): the same fraction of every need and of every holding, so that the total
   is unchanged.
------------------------------------------------------------------------- */

template <class NextEnergy, class Add>
void PairDSPH::top_up_from_all(const NextEnergy &next_energy, const Add &add)
{
  double local[2] = {0.0, 0.0}, global[2];    // short, held after the step
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    const double next = next_energy(i);
    if (next < 0.0 && keeps_atom_energy[material[i]]) local[0] -= next;
    local[1] += std::max(next, 0.0);
  }
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, world);
  if (!(global[0] > 0.0 && global[1] > 0.0)) return;
  const double taken = std::min(1.0, global[0] / global[1]);    // of each atom's held energy
  const double given = std::min(1.0, global[1] / global[0]);    // of each short atom's need
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    const double next = next_energy(i);
    if (next >= 0.0)
      add(i, -taken * next);
    else if (keeps_atom_energy[material[i]])
      add(i, -given * next);
  }
}

/* ----------------------------------------------------------------------
   fix dsph's first half kick, when the time step changed since the forces (adjust_dt):
   cover_shortfalls predicted the step's energy with the time step of the forces for both
   half kicks, and a longer step of the second takes more.  What an atom's kick would still
   take it below zero comes from every atom as the energy it will hold (one collective; it
   is a small part of one half step's work).
------------------------------------------------------------------------- */

void PairDSPH::cover_kick_shortfalls()
{
  if (work_split != WorkSplit::AUTO || !any_keeps_atom_energy || update->dt == cover_time_step)
    return;
  cover_time_step = update->dt;
  const double dtf = 0.5 * update->dt * force->ftm2v;
  double *esph = atom->esph;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const auto after_kick = [&](int i) {
    return fix->energy_after_first_kick(i, dtf / mass[type[i]]);
  };
  top_up_from_all(after_kick, [&](int i, double energy) {
    esph[i] += energy;
  });
}

/* ----------------------------------------------------------------------
   work_split afford: the cooling of the interface pairs of dsph and adaptive (-F.v_ij < 0),
   shared between the two atoms.  Half and half, as their heating, while both can afford
   their half within the step; an atom whose halves of all its interface pairs' cooling
   would take more than the internal energy it holds pays only the fraction it can afford,
   its partners the rest (shares in proportion to the two fractions).  auto's cooling drawn
   by the energy the atoms hold lets one atom's plastic heat pay for another's elastic
   release (the bimetal Taylor bar stops in its rebound); half and half alone cools atoms
   that hold nothing far below zero (the penetration).  On entry cooling_scale holds each
   local atom's half shares of its pairs' cooling (a power, > 0).
------------------------------------------------------------------------- */

void PairDSPH::share_interface_cooling(int nlocal, const double *esph, double *desph)
{
  const double dt = update->dt;
  for (int i = 0; i < nlocal; ++i) {
    const double demand = cooling_scale[i] * dt;    // energy its halves take in a step
    const double held = std::max(esph[i], 0.0);
    cooling_scale[i] = demand <= held ? 1.0 : held / demand;
  }
  comm_stage = CommStage::COOLING;
  comm->forward_comm(this, 1);
  comm_stage = CommStage::STATE;
  for (const auto &[i, j, total] : cooling_pairs) {
    const double share_i = share_of(cooling_scale[i], cooling_scale[j]);
    desph[i] += share_i * total;
    if (j < nlocal) desph[j] += (1.0 - share_i) * total;
  }
}

/* ----------------------------------------------------------------------
   The matrices B of each atom's velocity gradient, grad_i W_ij -> B grad_i W_ij: the
   inverse moment matrix over its own material where its gradient is DSPH's, over all its
   neighbours otherwise (CSPM), the identity for a degenerate neighbourhood (not for isph,
   whose gradient is its plain difference sum).  From
   the positions and volumes of the force evaluation (not of the gradient pass, whose
   volumes are the step's before the density update): a run's set-up then gives the same
   forces and energy rates as the step that ended the run before.  Ghosts get their owners'.
------------------------------------------------------------------------- */

template <int D> void PairDSPH::compute_corrections()
{
  using MatD = Eigen::Matrix<double, D, D>;
  using VecD = Eigen::Matrix<double, D, 1>;
  // own_correction and all_correction hold D x D, row major (grow_work_arrays).
  using Block = Eigen::Matrix<double, D, D, Eigen::RowMajor>;
  double **x = atom->x;
  const int nlocal = atom->nlocal;
  grow_exactly(moment_count, 2 * static_cast<std::size_t>(nlocal));
  grow_exactly(moments_gathered, nlocal);
  // With density summation the gradient pass (pre_force) had these pairs and volumes, and
  // an atom without neighbours of another material has its moment over all neighbours in
  // its sums: the same terms, added in the same order as below, so the same matrix to the
  // bit.  Next to another material the gradient pass adds the two materials apart, and the
  // moment over all neighbours is added up here, in the pairs' order as everywhere.
  using GradientSums = dsph::ParticleSums<D, D, dsph::kCorrectedGradientSums>;
  const GradientSums *gradient_sums =
      gradient_moments_fresh()
          ? std::launder(reinterpret_cast<const GradientSums *>(sums_buffer.data()))
          : nullptr;
  for (int i = 0; i < nlocal; ++i) {
    Eigen::Map<Block>(own_correction[i]).setZero();
    Eigen::Map<Block>(all_correction[i]).setZero();
    moments_gathered[i] = !gradient_sums || gradient_sums[i].foreign.count > 0;
    if (moments_gathered[i]) {
      moment_count[2 * i] = moment_count[2 * i + 1] = 1;    // the atom itself
      continue;
    }
    // Its own moment is unused: own_material needs a neighbour of another material.
    const typename GradientSums::Set &all = gradient_sums[i].same;
    // Named: `Eigen::Map<Block>(all_correction[i]) = ...` would parse as a declaration.
    Eigen::Map<Block> all_moment(all_correction[i]);
    all_moment = all.moment;
    moment_count[2 * i] = moment_count[2 * i + 1] = all.count;
  }
  // The moments sum_j grad_i W_ij V_j (x_j - x_i)^T, over the own material (in
  // own_correction) and over all neighbours (all_correction), then inverted in place.  The
  // own moment only of an atom whose gradient is its own material's: any other takes all
  // neighbours' matrix for both (below), so gathering its own would be wasted.
  const auto add_pair = [&](std::size_t p, int i, int j, bool to_i, bool to_j) {
    VecD xji;
    for (int a = 0; a < D; ++a) xji(a) = x[j][a] - x[i][a];
    const VecD grad_i = -pair_dw_over_r[p] * xji;
    const bool same = material[i] == material[j];
    // grad_j W_ji V_i (x_i - x_j)^T = grad_i W_ij V_i (x_j - x_i)^T: the same form.
    const auto add_to = [&](int k, double volume_other) {
      const MatD term = (grad_i * volume_other) * xji.transpose();
      Eigen::Map<Block>(all_correction[k]) += term;
      ++moment_count[2 * k + 1];
      if (!same || !own_material[k]) return;
      Eigen::Map<Block>(own_correction[k]) += term;
      ++moment_count[2 * k];
    };
    if (to_i) add_to(i, volume[j]);
    if (to_j) add_to(j, volume[i]);
  };
  if (!gradient_sums) {
    for_each_pair([&](std::size_t p, int i, int j) {
      add_pair(p, i, j, true, j < nlocal);
    });
  } else {
    for_each_pair([&](std::size_t p, int i, int j) {
      const bool to_i = moments_gathered[i], to_j = j < nlocal && moments_gathered[j];
      if (to_i || to_j) add_pair(p, i, j, to_i, to_j);
    });
  }
  for (int i = 0; i < nlocal; ++i) {
    Eigen::Map<Block> own_b(own_correction[i]), all_b(all_correction[i]);
    const MatD own_moment = own_b;
    const MatD all_moment = all_b;
    own_b.setIdentity();
    all_b.setIdentity();
    if (dsph::is_solvable<D>(all_moment, moment_count[2 * i + 1])) all_b = all_moment.inverse();
    own_b = all_b;
    if (own_material[i] && dsph::is_solvable<D>(own_moment, moment_count[2 * i]))
      own_b = own_moment.inverse();
  }
  comm_stage = CommStage::CORRECTION;
  comm->forward_comm(this, 2 * D * D + 1);    // the two matrices and the flags
  comm_stage = CommStage::STATE;
}

/* ----------------------------------------------------------------------
   The interface velocity of every pair of different materials added to the gradients that
   are DSPH's own-material ones (src/dsph_interface_velocity.h): each side's velocity is
   extrapolated to the interface with its own gradient (ghosts get theirs by a forward
   communication), and the gap between the two, shared by the impedances, enters i's
   gradient through M(N_i)^-1.  Zero where the two fields meet continuously.
------------------------------------------------------------------------- */

template <int D, class Sum>
void PairDSPH::add_interface_velocity(const Sum *sums, bool any_own_material)
{
  int any = any_own_material ? 1 : 0, any_all = 0;
  MPI_Allreduce(&any, &any_all, 1, MPI_INT, MPI_MAX, world);
  // The dissipating pairs need the interface point even where no gradient is the own
  // material's (adaptive without a jump).
  if (!any_all && !dissipation_pairs) return;
  using VecD = Eigen::Matrix<double, D, 1>;
  using MatD = Eigen::Matrix<double, D, D>;
  double **x = atom->x;
  double **v = atom->v;
  const double *rho = atom->rho;
  const int nlocal = atom->nlocal;
  const auto xji_of = [&](int i, int j) {
    VecD xji;
    for (int a = 0; a < D; ++a) xji(a) = x[j][a] - x[i][a];
    return xji;
  };

  // The pairs with a local interface atom at one end (a small part of all pairs; every
  // pair of different materials is one, i being local): every pass below needs only those.
  // Their store grows by an eighth when full (it keeps its size from step to step).
  const auto is_interface = [&](int i) {
    return i < nlocal && at_interface[i];
  };
  interface_pairs.clear();
  for (int ii = 0; ii < list->inum; ++ii) {
    const bool i_interface = is_interface(list->ilist[ii]);
    const std::size_t first = pair_first[ii];
    for (std::size_t p = first; p < pair_first[ii + 1]; ++p) {
      if (!i_interface && !is_interface(pair_j[p])) continue;
      if (interface_pairs.size() == interface_pairs.capacity())
        interface_pairs.reserve(interface_pairs.size() + interface_pairs.size() / 8 + 64);
      interface_pairs.push_back({ii, static_cast<int>(p - first)});
    }
  }
  // visit(p, i, j) for each of them, in pair order.
  const auto for_each_interface_pair = [&](auto &&visit) {
    for (const RunPair &pair : interface_pairs) {
      const std::size_t p = pair_first[pair.ii] + pair.offset;
      visit(p, list->ilist[pair.ii], pair_j[p]);
    }
  };

  // The interface atoms' slots (an own-material gradient is an interface atom's).
  grow_exactly(interface_slot, nlocal);
  int slots = 0;
  for (int i = 0; i < nlocal; ++i)
    interface_slot[i] = at_interface[i] || own_material[i] ? slots++ : -1;
  // i's slot, or -1 for a ghost or an atom away from the interface.
  const auto slot_of = [&](int i) {
    return i < nlocal ? interface_slot[i] : -1;
  };

  // The interface normal of every local interface atom, towards the other materials: the
  // kernel-weighted mean direction of its foreign neighbours, from the positions alone (a
  // restart's set-up pass, which sees the densities of the step's end, finds the same points
  // for the interface traction).  (Where the interface meets a free surface it leans along
  // the surface, and the interface point is approximate.)
  grow_exactly(interface_normal, 3 * static_cast<std::size_t>(slots));
  std::fill(interface_normal.begin(), interface_normal.begin() + 3 * slots, 0.0);
  for_each_interface_pair([&](std::size_t p, int i, int j) {
    if (material[i] == material[j]) return;
    const VecD xji = xji_of(i, j);
    if (slot_of(i) >= 0) Eigen::Map<VecD>(&interface_normal[3 * slot_of(i)]) += pair_w[p] * xji;
    if (slot_of(j) >= 0) Eigen::Map<VecD>(&interface_normal[3 * slot_of(j)]) -= pair_w[p] * xji;
  });
  // The fronts of the own and the other materials along that normal, and the distance from
  // the interface half-way between them.
  grow_exactly(interface_fronts, 2 * static_cast<std::size_t>(slots));
  for (int k = 0; k < slots; ++k) {
    Eigen::Map<VecD> n(&interface_normal[3 * k]);
    const double size = n.norm();
    if (size > 0.0) n /= size;
    interface_fronts[2 * k] = 0.0;
    interface_fronts[2 * k + 1] = INFINITY;
  }
  const auto add_front = [&](int i, int j, const VecD &xji) {
    const int k = slot_of(i);
    const double along = Eigen::Map<const VecD>(&interface_normal[3 * k]).dot(xji);
    if (material[i] == material[j])
      interface_fronts[2 * k] = MAX(interface_fronts[2 * k], along);
    else
      interface_fronts[2 * k + 1] = MIN(interface_fronts[2 * k + 1], along);
  };
  for_each_interface_pair([&](std::size_t, int i, int j) {
    const VecD xji = xji_of(i, j);
    if (is_interface(i)) add_front(i, j, xji);
    if (is_interface(j)) add_front(j, i, VecD(-xji));
  });
  for (int i = 0; i < nlocal + atom->nghost; ++i) interface_distance[i] = 0.0;
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    const int k = slot_of(i);
    if (k >= 0 && std::isfinite(interface_fronts[2 * k + 1]))
      interface_distance[i] =
          dsph::interface_distance(interface_fronts[2 * k], interface_fronts[2 * k + 1]);
  }
  // Ghosts need their owners' gradients and distances.
  comm_stage = CommStage::GRADIENT;
  comm->forward_comm(this, D * D + 1);
  comm_stage = CommStage::STATE;

  const auto side_of = [&](int i) {
    dsph::InterfaceSide<D> side;
    for (int a = 0; a < D; ++a) {
      side.velocity(a) = v[i][a];
      for (int b = 0; b < D; ++b) side.gradient(a, b) = velocity_gradient[i][D * a + b];
    }
    side.impedance = rho[i] * sound_speed[i];
    side.distance = interface_distance[i];
    return side;
  };
  // The force pass's interface traction needs the interface points of these pairs (and the
  // ghosts' distances, just sent) even where no gradient is the own material's.
  interface_points_current = true;
  if (!any_all) return;

  grow_exactly(gap_sums, D * D * static_cast<std::size_t>(slots));
  std::fill(gap_sums.begin(), gap_sums.begin() + D * D * slots, 0.0);
  for_each_interface_pair([&](std::size_t p, int i, int j) {
    if (material[i] == material[j] || pair_dw_over_r[p] == 0.0) return;
    const bool i_own = own_material[i] != 0, j_own = j < nlocal && own_material[j] != 0;
    if (!i_own && !j_own) return;
    const VecD xij = -xji_of(i, j);
    const VecD grad_w = pair_dw_over_r[p] * xij;    // grad_i W_ij = -grad_j W_ji
    const dsph::InterfaceSide<D> side_i = side_of(i), side_j = side_of(j);
    // In contact the materials only press on each other: while the pair is compressed the
    // normal part of the gap (closing in and opening up again, so that what the closing
    // compressed the opening releases), never the sliding, and nothing once they are apart.
    const bool touching = in_contact(i, j);
    const bool pressed = pressure[i] + pressure[j] > 0.0;
    const auto contact_part = [&](const VecD &gap, const VecD &towards_other) {
      if (!touching) return gap;
      if (!pressed) return VecD(VecD::Zero());
      const VecD n = towards_other.normalized();
      return VecD(gap.dot(n) * n);
    };
    if (i_own) {
      const VecD gap = contact_part(dsph::interface_gap<D>(side_i, side_j, VecD(-xij)), VecD(-xij));
      Eigen::Map<MatD> into(&gap_sums[D * D * slot_of(i)]);
      into.noalias() += (volume[j] * grad_w) * gap.transpose();
    }
    if (j_own) {
      const VecD gap = contact_part(dsph::interface_gap<D>(side_j, side_i, xij), xij);
      Eigen::Map<MatD> into(&gap_sums[D * D * slot_of(j)]);
      into.noalias() -= (volume[i] * grad_w) * gap.transpose();
    }
  });
  if constexpr (Sum::Set::kMoment) {    // isph has no own-material gradients
    for (int ii = 0; ii < list->inum; ++ii) {
      const int i = list->ilist[ii];
      if (!own_material[i]) continue;
      const MatD moment = sums[i].same.moment + sums[i].foreign.moment;
      if (!dsph::is_solvable<D>(moment, sums[i].same.count + sums[i].foreign.count)) continue;
      // The sums hold grad(a, c) = d v_c / d x_a; L is its transpose.
      const MatD correction =
          moment.inverse() * Eigen::Map<const MatD>(&gap_sums[D * D * slot_of(i)]);
      Eigen::Map<Eigen::Matrix<double, D, D, Eigen::RowMajor>> L(velocity_gradient[i]);
      L += correction.transpose();
    }
  }
}

/* ---------------------------------------------------------------------- */

int PairDSPH::pack_forward_comm(int n, int *list_, double *buf, int pbc_flag, int *pbc)
{
  int m = 0;
  // With fix deform remap v a periodic image moves with the box: its velocity is the owner's
  // plus the rate of the box edges (what AtomVec::pack_comm_vel gives atom->v).  Without it
  // the images across a deforming periodic boundary move against the flow.
  double image_rate[3] = {0.0, 0.0, 0.0};
  const bool moving_image = pbc_flag && domain->deform_vremap;
  if (moving_image) {
    const double *h_rate = domain->h_rate;
    image_rate[0] = pbc[0] * h_rate[0] + pbc[5] * h_rate[5] + pbc[4] * h_rate[4];
    image_rate[1] = pbc[1] * h_rate[1] + pbc[3] * h_rate[3];
    image_rate[2] = pbc[2] * h_rate[2];
  }
  const auto image_velocity = [&](int j, const double *velocity, int a) {
    return moving_image && (atom->mask[j] & domain->deform_groupbit) ? velocity[a] + image_rate[a]
                                                                     : velocity[a];
  };
  if (comm_stage == CommStage::VOLUME) {
    for (int k = 0; k < n; ++k) buf[m++] = volume[list_[k]];
    return m;
  }
  if (comm_stage == CommStage::COOLING) {
    for (int k = 0; k < n; ++k) buf[m++] = cooling_scale[list_[k]];
    return m;
  }
  if (comm_stage == CommStage::SHORTFALL) {
    for (int k = 0; k < n; ++k) {
      buf[m++] = shortfall[2 * list_[k]];
      buf[m++] = shortfall[2 * list_[k] + 1];
    }
    return m;
  }
  if (comm_stage == CommStage::VELOCITY) {
    for (int k = 0; k < n; ++k) {
      for (int a = 0; a < 3; ++a) buf[m++] = image_velocity(list_[k], atom->v[list_[k]], a);
      buf[m++] = atom->rho[list_[k]];
      buf[m++] = atom->esph[list_[k]];
    }
    return m;
  }
  if (comm_stage == CommStage::CORRECTION) {
    const int block = domain->dimension * domain->dimension;    // D x D each
    for (int k = 0; k < n; ++k) {
      const int j = list_[k];
      for (int c = 0; c < block; ++c) buf[m++] = own_correction[j][c];
      for (int c = 0; c < block; ++c) buf[m++] = all_correction[j][c];
      buf[m++] = own_material[j] + 2 * at_interface[j];
    }
    return m;
  }
  if (comm_stage == CommStage::GRADIENT) {
    const int block = domain->dimension * domain->dimension;    // L is D x D
    for (int k = 0; k < n; ++k) {
      for (int c = 0; c < block; ++c) buf[m++] = velocity_gradient[list_[k]][c];
      buf[m++] = interface_distance[list_[k]];
    }
    return m;
  }
  for (int k = 0; k < n; ++k) {
    const int j = list_[k];
    buf[m++] = atom->rho[j];
    for (int a = 0; a < 3; ++a) buf[m++] = image_velocity(j, atom->vest[j], a);
    for (int c = 0; c < 6; ++c) buf[m++] = fix->state[j][FixDSPH::STRESS + c];
    if (viscosity_switch != ViscositySwitch::NONE) buf[m++] = shock_factor[j];
    if (dissipation_pairs) {    // the interface traction's limiters read the gradient
      for (int c = 0; c < 6; ++c) buf[m++] = fix->state[j][FixDSPH::STRAIN_RATE + c];
      for (int c = 0; c < 3; ++c) buf[m++] = fix->state[j][FixDSPH::SPIN + c];
      buf[m++] = fix->yielded(j);
    }
  }
  return m;
}

/* ---------------------------------------------------------------------- */

void PairDSPH::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_stage == CommStage::VOLUME) {
    for (int i = first; i < first + n; ++i) volume[i] = buf[m++];
    return;
  }
  if (comm_stage == CommStage::COOLING) {
    for (int i = first; i < first + n; ++i) cooling_scale[i] = buf[m++];
    return;
  }
  if (comm_stage == CommStage::SHORTFALL) {
    for (int i = first; i < first + n; ++i) {
      shortfall[2 * i] = buf[m++];
      shortfall[2 * i + 1] = buf[m++];
    }
    return;
  }
  if (comm_stage == CommStage::VELOCITY) {
    for (int i = first; i < first + n; ++i) {
      for (int a = 0; a < 3; ++a) atom->v[i][a] = buf[m++];
      atom->rho[i] = buf[m++];
      atom->esph[i] = buf[m++];
    }
    return;
  }
  if (comm_stage == CommStage::CORRECTION) {
    const int block = domain->dimension * domain->dimension;    // D x D each
    for (int i = first; i < first + n; ++i) {
      for (int c = 0; c < block; ++c) own_correction[i][c] = buf[m++];
      for (int c = 0; c < block; ++c) all_correction[i][c] = buf[m++];
      const int flags = static_cast<int>(buf[m++]);
      own_material[i] = flags & 1;
      at_interface[i] = flags >> 1;
    }
    return;
  }
  if (comm_stage == CommStage::GRADIENT) {
    const int block = domain->dimension * domain->dimension;    // L is D x D
    for (int i = first; i < first + n; ++i) {
      for (int c = 0; c < block; ++c) velocity_gradient[i][c] = buf[m++];
      interface_distance[i] = buf[m++];
    }
    return;
  }
  for (int i = first; i < first + n; ++i) {
    atom->rho[i] = buf[m++];
    for (int a = 0; a < 3; ++a) atom->vest[i][a] = buf[m++];
    for (int c = 0; c < 6; ++c) fix->state[i][FixDSPH::STRESS + c] = buf[m++];
    if (viscosity_switch != ViscositySwitch::NONE) shock_factor[i] = buf[m++];
    if (dissipation_pairs) {
      for (int c = 0; c < 6; ++c) fix->state[i][FixDSPH::STRAIN_RATE + c] = buf[m++];
      for (int c = 0; c < 3; ++c) fix->state[i][FixDSPH::SPIN + c] = buf[m++];
      fix->yielded(i) = buf[m++];
    }
  }
}

/* ---------------------------------------------------------------------- */

double PairDSPH::memory_usage()
{
  double bytes = static_cast<double>(nmax) * work_bytes_per_atom;
  bytes += static_cast<double>(nmax_force) * 3 * sizeof(double);
  bytes +=
      static_cast<double>(gap_sums.capacity() + all_divergence.capacity() + shortfall.capacity() +
                          interface_normal.capacity() + interface_fronts.capacity()) *
      sizeof(double);
  bytes += static_cast<double>(candidates.capacity() + interface_atoms.capacity() +
                               interface_slot.capacity() + moment_count.capacity()) *
           sizeof(int);
  bytes += static_cast<double>(moments_gathered.capacity() + keeps_atom_energy.capacity()) *
           sizeof(char);
  bytes += static_cast<double>(interface_pairs.capacity()) * sizeof(RunPair);
  bytes += static_cast<double>(sums_buffer.capacity()) * sizeof(std::max_align_t);
  bytes += static_cast<double>(pair_j.capacity()) * sizeof(int) +
           static_cast<double>(pair_w.capacity() + pair_dw_over_r.capacity()) * sizeof(double) +
           static_cast<double>(pair_first.capacity()) * sizeof(std::size_t);
  bytes += static_cast<double>(cooling_pairs.capacity()) * sizeof(cooling_pairs[0]);
  bytes += static_cast<double>(pair_rules.capacity()) * sizeof(PairRule);
  return bytes;
}
