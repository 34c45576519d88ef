/* -*- c++ -*- ----------------------------------------------------------
   DSPH package for LAMMPS: discontinuous SPH operators at material interfaces.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(dsph,PairDSPH);
// clang-format on
#else

#ifndef LMP_PAIR_DSPH_H
#define LMP_PAIR_DSPH_H

#include "pair.h"
#include "update.h"

#include "dsph_interface_velocity.h"
#include "dsph_kernel.h"
#include "dsph_materials.h"
#include "dsph_operator_sums.h"
#include "dsph_operators.h"

#include <string>
#include <cstddef>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

class FixDSPH;

// Multi-material SPH with interface-aware density and velocity gradient: the operator of
// `interface` samples fields at material interfaces (docs/method.md), forces couple every
// material.  The per-atom state (deviatoric stress, strain rate, ...) lives in fix dsph,
// which integrates the equations and calls sum_density() before each force evaluation.
class PairDSPH : public Pair {
 public:
  PairDSPH(class LAMMPS *);
  ~PairDSPH() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;

  // The velocity gradient from the current velocities (fix dsph's pre_force and set-up).
  // Without `outputs`, only where the motion needs it (motion_needs_velocity_gradient):
  // otherwise the strain rate, spin and interface outputs are left at zero.
  void compute_velocity_gradient(bool outputs = true);
  // Whether the forces, the density or the stress read the velocity gradient: not for an
  // isph fluid without viscosity under density summation with the half or corrected work
  // split, whose rates the gradient only reports.
  bool motion_needs_velocity_gradient() const;
  // Density by summation, for fix dsph's pre_force and set-up (no-op with continuity).
  void sum_density();
  const dsph::Material &material_of_type(int itype) const
  {
    return materials[type_material[itype]];
  }
  double smoothing_length() const { return 0.5 * cutoff; }
  bool density_by_summation() const { return summation; }
  bool has_artificial_viscosity() const { return viscosity_alpha > 0.0 || viscosity_beta > 0.0; }
  // This pair's force on local atom i in the last evaluation (the force whose work the
  // energy rates desph account for; atom->f also holds other styles' forces).
  const double *pair_force_on(int i) const { return pair_force[i]; }
  // work_split auto, for fix dsph's first half kick of a step (cover_kick_shortfalls).
  void cover_kick_shortfalls();

 private:
  double cutoff;
  dsph::Method interface_method;
  double jump_threshold;    // interface adaptive only
  bool summation;
  // isph and cspm summation: rho_i = m_i times the mode's sum of the number density (true),
  // or the stock sum_j m_j W_ij (false), which mixes the masses of the materials.
  bool number_density_summation;
  // squared: sigma_i / rho_i^2 + sigma_j / rho_j^2; product: (sigma_i + sigma_j) /
  // (rho_i rho_j); corrected (isph and cspm): (sigma_i B_i + sigma_j B_j) grad W / (rho_i
  // rho_j), B each side's gradient matrix (isph: I, cspm: M^-1), each side's own term its
  // work (the forces are the adjoint of the velocity gradient); weighted: between different
  // materials 2 sigma* / (rho_i rho_j) with the density-weighted interface stress sigma* =
  // (rho_j sigma_i + rho_i sigma_j) / (rho_i + rho_j), squared within one; auto: corrected
  // for isph, otherwise squared within one material and, between different ones, weighted
  // for two fluids (no strength) with dsph and adaptive, product otherwise.
  enum class StressForm { SQUARED, PRODUCT, AUTO, CORRECTED, WEIGHTED };    // keyword order
  StressForm stress_form;
  bool corrected_forces;    // the corrected form, as chosen or by auto
  // The form of one pair's stress term.
  // WEIGHTED_OWN_PAIR (auto with dsph and adaptive between solids): a side whose gradient is its own
  // material's weighs its stress by the interface velocity's share 2 Z_j / (Z_i + Z_j), a
  // side whose gradient takes every material as product (pairs in contact are PRODUCT_PAIR).
  enum PairForm : char { SQUARED_PAIR, PRODUCT_PAIR, WEIGHTED_PAIR, WEIGHTED_OWN_PAIR };
  // What the force pass needs of a pair by its two materials, read once per pair: its form,
  // whether the two touch rather than bond, whether either keeps each atom's energy.
  struct PairRule {
    char form;
    bool contact;
    bool energy_kept;
    bool dissipates;    // takes the acoustic interface stress's velocity term (init_style)
  };
  std::vector<PairRule> pair_rules;    // per material pair (a * n + b), set in init_style
  bool pressure_only;         // no deviatoric or artificial stress anywhere (set in init_style)
  bool interface_velocity;    // DSPH gradients see the interface velocity of foreign pairs
  // Continuity: an interface atom whose gradient is DSPH's own-material one takes its density
  // rate from that gradient (false) or from CSPM's divergence over all materials (true).
  bool density_rate_all;
  // Pairs of different materials touch (push only) instead of bonding: all of them
  // (contact yes), or the named material pairs (contact NAME NAME, repeatable).
  bool contact_all;
  std::vector<std::pair<std::string, std::string>> contact_names;
  bool in_contact(int i, int j) const    // atoms i and j touch rather than bond
  {
    return pair_rules[material[i] * materials.size() + material[j]].contact;
  }
  enum class CalibrationChoice { NO, YES, AUTO };
  CalibrationChoice calibration_choice;
  bool summation_calibration;    // summation keeps each atom's input density as reference
  double viscosity_alpha, viscosity_beta;
  // The factor on the acoustic Riemann problem's velocity terms of the interface traction between
  // bonded solids with dsph and adaptive (interface_dissipation; 0: none).
  double interface_dissipation;
  bool dissipation_pairs = false;    // a pair rule dissipates (init_style)
  bool dissipation_given = false;    // the keyword was given
  double artificial_stress_epsilon;
  double xsph_epsilon;

  std::vector<dsph::Material> materials;    // distinct materials named in pair_coeff
  std::vector<int> type_material;           // atom type -> index into materials

  FixDSPH *fix;
  // The pairs j > i of the full list inside the cutoff with their kernel terms W(r) and
  // (dW/dr) / r, evaluated once per step for every pass over the pairs.  Grouped by i in the
  // list's order: list entry ii's pairs are [pair_first[ii], pair_first[ii + 1]).  Three
  // arrays and no i: 20 bytes a pair instead of a struct's 24.
  std::vector<int> pair_j;
  std::vector<double> pair_w, pair_dw_over_r;
  std::vector<std::size_t> pair_first;    // list->inum + 1 entries
  std::size_t pair_count;
  // visit(p, i, j) for each of the step's pairs, in their order.
  template <class Visit> void for_each_pair(Visit &&visit) const;
  // A pair by its atom's list entry ii and its place in ii's run: pair pair_first[ii] +
  // offset, atom list->ilist[ii] (8 bytes; an index and an atom would take 16).
  struct RunPair {
    int ii, offset;
  };
  bool pair_terms_current;    // built from this step's positions and not yet used by compute
  bigint pair_terms_step;     // the step they were built in
  bool pair_terms_fresh() const
  {
    return pair_terms_current && pair_terms_step == update->ntimestep;
  }
  // The step whose gradient pass gathered its moments over these pairs with the volumes of
  // the force evaluation (density summation: the density does not move in between); -1 when
  // new pairs or a density update have made them another state's.
  bigint gradient_moments_step;
  bool gradient_moments_fresh() const
  {
    return pair_terms_fresh() && gradient_moments_step == update->ntimestep;
  }
  // What a forward communication carries: the state ghosts need for the forces (rho, vest,
  // deviatoric stress); inside sum_density() the volumes; for the velocity gradient the
  // velocities, densities and energies, then the own gradients and interface distances;
  // for stress_form corrected with cspm the correction matrices; after the forces the
  // interface atoms' affordable cooling fractions (afford) and the atoms' shortfalls (auto).
  enum class CommStage { STATE, VOLUME, VELOCITY, GRADIENT, CORRECTION, COOLING, SHORTFALL };
  CommStage comm_stage = CommStage::STATE;
  int nmax;
  // Which of the optional work arrays are allocated (grow_work_arrays).
  struct WorkLayout {
    int stress_columns = 0;    // 1 (sigma = -p I everywhere) or 6
    bool corrections = false, artificial_stress = false, cooling = false, shock_factor = false;
    bool summation = false;              // summed_density
    bool interface_distances = false;    // interface_distance
    bool operator==(const WorkLayout &o) const
    {
      return stress_columns == o.stress_columns && corrections == o.corrections &&
             artificial_stress == o.artificial_stress && cooling == o.cooling &&
             shock_factor == o.shock_factor && summation == o.summation &&
             interface_distances == o.interface_distances;
    }
  };
  WorkLayout layout;
  // Bytes of the work arrays held, per local and ghost atom (grow_work_arrays).
  double work_bytes_per_atom = 0.0;
  int nmax_force = 0;    // local atoms pair_force has room for

  int *material;                 // per atom (local + ghost): material index
  double *volume;                // m / rho
  double *pressure;              // from the EOS
  double *sound_speed;           // from the EOS
  double *inverse_density;       // 1 / rho: the pair terms multiply instead of dividing
  double **stress_over_rho;      // sigma / rho, 6 symmetric components
  double **artificial;           // artificial stress R, 6 symmetric components
  double *spacing;               // V^(1/d), the spacing the volume stands for (artificial stress)
  double *summed_density;        // sum_density() result before it replaces rho (summation)
  double **velocity_gradient;    // L(a, b) = d v_a / d x_b, row-major D x D
  char *own_material;            // 1 where L is DSPH's own-material gradient
  char *at_interface;            // 1 where a neighbour is of another material
  // Of interface atoms from the interface (0 elsewhere); only where a gradient can be the own
  // material's with the interface velocity (dsph and adaptive).
  double *interface_distance;
  double **pair_force;    // per local atom (nmax_force of them): this pair's force
  // Per atom, D x D row major (4 values in 2D, 9 in 3D): the matrices B of its velocity
  // gradient (grad_i W -> B grad_i W) over its own material (DSPH's at an interface) and over
  // all neighbours (CSPM's).
  double **own_correction;
  double **all_correction;
  // Interface pairs' cooling (work_split afford, dsph and adaptive): per atom (local + ghost)
  // the fraction of its half shares it can afford; the pairs (index, -F.v_ij) to share.
  double *cooling_scale;
  enum class ViscositySwitch { NONE, BALSARA, SHEAR };    // in the keyword's order
  ViscositySwitch viscosity_switch;    // the factor on the viscosity's linear term
  double *shock_factor;    // per atom (local + ghost): that factor (dsph::balsara_factor, ...)
  struct CoolingPair {
    int i, j;
    double total;    // -F.v_ij < 0
  };
  std::vector<CoolingPair> cooling_pairs;
  void share_interface_cooling(int nlocal, const double *esph, double *desph);
  // work_split auto: per atom (local + ghost), while some atom is short of internal energy,
  // what it lacks to end the step at zero and the neighbours' held energy it may draw on
  // (cover_shortfalls).
  std::vector<double> shortfall;
  // Per material: whether auto follows each atom's internal energy (its state depends on it,
  // Material::energy_dependent, or it has strength), not only the sum (Tait fluids).
  std::vector<char> keeps_atom_energy;
  bool any_keeps_atom_energy = true;
  void cover_shortfalls(int nlocal, const double *esph, double *desph);
  double cover_time_step = 0.0;    // the time step cover_shortfalls predicted with
  template <class NextEnergy, class Add>
  void top_up_from_all(const NextEnergy &next_energy, const Add &add);
  std::vector<double> all_divergence;    // per local atom: CSPM's div v (density_rate all)
  // The velocity gradient pass's interface points, only for the local interface atoms (a
  // small part of the atoms): each one's slot, -1 for the others (per local atom); per slot
  // the normal (3) towards other materials, the own and the other front (2) and the
  // interface-velocity sums (D x D).
  std::vector<int> interface_slot;
  std::vector<double> interface_normal, interface_fronts, gap_sums;
  std::vector<RunPair> interface_pairs;     // the pairs with a local interface atom, in order
  bool interface_points_current = false;    // the interface distances are these pairs'
  // Per local atom: the operator sums of the pass that gathered last, of the kind
  // (dimension, fields, sums) it needs (gather_pair_sums).  One buffer for every kind: each
  // pass has read its sums before the next one gathers (the gradient pass's last until the
  // forces' correction matrices, gradient_moments_fresh).  Between the summation volumes'
  // first sums and the density's it holds the interface atoms' kernel weights instead
  // (compute_summation_volumes).
  std::vector<std::max_align_t> sums_buffer;
  template <class Sum> Sum *sums_room(int n);
  void *buffer_room(std::size_t bytes, bool keep);
  std::vector<int> candidates;
  std::vector<int> interface_atoms;    // local, for the summation volumes

  void grow_work_arrays();
  void destroy_work_arrays();
  void forward_volumes();
  int gather_candidates(int i);
  void build_pair_terms();
  template <class Visit> void build_pair_terms(Visit &&visit);
  template <int D> void compute_in();
  template <int D> void compute_corrections();
  std::vector<int> moment_count;         // per local atom: particles in its own, all moments
  std::vector<char> moments_gathered;    // per local atom: its moments are summed over the pairs
  // work_split: half (each atom half of a pair's work) or own (each atom first its own
  // stress's power on its own strain rate, the rest of the pair's work by the two sizes);
  // auto: own away from interfaces and with cspm; for a pair with an interface atom of dsph
  // or adaptive the heating half and half, the cooling by the internal energy held; afford:
  // as auto, but that cooling half and half as far as each atom can afford it in the step.
  // Corrected forces split by their own terms.
  enum class WorkSplit { HALF, OWN, AUTO, AFFORD };    // in the keyword's order
  WorkSplit work_split;
  bool consistent_split;    // the own split with forces that are not the gradient's adjoint
  // The correction matrices of the gradients for the forces (corrected) or the own split,
  // and with them the ghosts' own-material flags, which auto's acoustic interface stress
  // between solids reads with dsph and adaptive; isph's gradient has none (its matrix is I).
  bool uses_corrections() const
  {
    return (corrected_forces || consistent_split || impedance_share_pairs) &&
           interface_method != dsph::Method::isph;
  }
  bool impedance_share_pairs = false;    // a pair rule is WEIGHTED_OWN_PAIR (init_style)
  // work_split afford at dsph's and adaptive's interfaces: cooling limited to what atoms hold.
  bool limits_cooling() const
  {
    return consistent_split && work_split == WorkSplit::AFFORD &&
           interface_method != dsph::Method::cspm;
  }
  template <int D, unsigned Sums> void velocity_gradient_in();
  template <int D, class Sum> void add_interface_velocity(const Sum *sums, bool any_own_material);
  template <int D> void sum_density_in();
  template <int D> void compute_summation_volumes(const dsph::CubicSplineKernel &kernel);
  template <int D, int NF, unsigned Sums>
  const dsph::ParticleSums<D, NF, Sums> *gather_pair_sums(const dsph::CubicSplineKernel &kernel,
                                                          const double *field, int stride,
                                                          bool build);
  void point_volume(int i);
  void point_eos(int i);
  std::string bad_state_advice(int i) const;
  std::string point_failure;    // the first bad atom state of this rank's loop, if any
  void stop_on_bad_points();
  bool sums_stock_masses() const;
  void set_summed_density(int i, double summed);
  void point_state(int i);
  void read_materials(const std::string &file, const std::vector<std::string> &names);
};

}    // namespace LAMMPS_NS

#endif
#endif
