/* -*- c++ -*- ----------------------------------------------------------
   DSPH package for LAMMPS: discontinuous SPH operators at material interfaces.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(dsph,FixDSPH);
// clang-format on
#else

#ifndef LMP_FIX_DSPH_H
#define LMP_FIX_DSPH_H

#include "fix.h"

#include <string>

namespace LAMMPS_NS {

class PairDSPH;

// Time integration of pair dsph and the per-atom state atom_style sph cannot hold.
// Columns of the per-atom array (f_ID[k] is column k-1 here):
class FixDSPH : public Fix {
 public:
  enum Column {
    STRESS = 0,             // 1-6: deviatoric stress xx yy zz xy xz yz
    STRAIN_RATE = 6,        // 7-12: strain rate D xx yy zz xy xz yz
    PLASTIC_STRAIN = 12,    // 13: equivalent plastic strain
    INTERFACE = 13,         // 14: 1 on interface particles
    FALLBACK = 14,          // 15: 1 where the operator fell back (docs/method.md)
    SPIN = 15,              // 16-18: spin W xy xz yz (W = -W^T)
    XSPH = 18,              // 19-21: XSPH velocity correction
    NCOLUMNS = 21
  };
  // The private per-atom part: the velocity at the end of the last step (0-2) and whether it
  // is set (3), to tell a continued run (keep vest) from changed velocities (vest = v); the
  // energy final_integrate added after the last forces (half a step of their work); and
  // the density summation's calibration (0 until the atom's first summation); 1 where the
  // last stress update yielded (pair dsph's interface traction: no shear impedance there).
  enum { PENDING_ENERGY = 4, DENSITY_CALIBRATION = 5, YIELDED = 6, NPRIVATE = 7 };

  FixDSPH(class LAMMPS *, int, char **);
  ~FixDSPH() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void setup_pre_force(int) override;
  void initial_integrate(int) override;
  void pre_exchange() override;
  void pre_force(int) override;
  void final_integrate() override;
  void end_of_step() override;
  double compute_vector(int) override;

  double memory_usage() override;
  double &density_calibration(int i) { return private_state[i][DENSITY_CALIBRATION]; }
  double &yielded(int i) { return private_state[i][YIELDED]; }    // ghosts: pair dsph sends it
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

  double **state;    // NCOLUMNS per atom (local and ghost)
  // Filled by pair dsph on every force evaluation (local atoms).
  int interface_count, fallback_count;
  double max_strain_rate;
  double min_crossing_time;    // min over atoms of h / (c + |v|)
  tagint min_crossing_atom;    // the atom of that minimum (0 if none)
  // What to change when atom i's state went bad in a step (pair dsph's errors use it too).
  std::string bad_state_advice(int i) const;

  // What the pair force's work over a kick of dtfm f / 2 adds beyond its rate with vest.
  double work_correction(int i, double dtfm) const;
  // Atom i's internal energy after the first half kick of a step (dtfm = dt f / 2m per f).
  double energy_after_first_kick(int i, double dtfm) const;

 private:
  double cfl;
  bool adjust_dt;             // each step takes the stable time step of the last forces
  bool strain_rate_output;    // strain rate, spin and interface flags even where unused
  double **private_state;     // NPRIVATE per atom
  PairDSPH *pair;
  double global[4];
  bigint global_step;

  // An atom outside a fixed boundary of the box found in this step's pre_exchange, reported
  // in pre_force (thermo_modify lost error only).
  std::string left_box;
  std::string non_finite_rates;    // the first atom whose force or energy rate is not finite
  bigint time_step_too_long_at;    // the step check_time_step() warned at in this run, or -1

  void reduce_globals();
  std::string outside_fixed_boundary(int i) const;
  std::string non_finite_rates_of(int i) const;
  void check_time_step();
  void apply_stable_time_step();
};

}    // namespace LAMMPS_NS

#endif
#endif
