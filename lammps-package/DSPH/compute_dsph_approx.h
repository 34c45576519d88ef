/* -*- c++ -*- ----------------------------------------------------------
   DSPH package for LAMMPS: discontinuous SPH operators at material interfaces.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(dsph/approx,ComputeDSPHApprox);
// clang-format on
#else

#ifndef LMP_COMPUTE_DSPH_APPROX_H
#define LMP_COMPUTE_DSPH_APPROX_H

#include <vector>

#include "compute.h"
#include "dsph_operators.h"

namespace LAMMPS_NS {

// Applies the ISPH, CSPM, DSPH or adaptive operator of the DSPH core to an atom-style variable:
// per-atom array [interface, f, gx, gy, gz, fallback], global vector [interface, fallback].
class ComputeDSPHApprox : public Compute {
 public:
  ComputeDSPHApprox(class LAMMPS *, int, char **);
  ~ComputeDSPHApprox() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void compute_peratom() override;
  void compute_vector() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;

 private:
  char *variable_name;
  int ivariable;
  double cutoff;         // support radius 2h (LAMMPS SPH convention)
  double ghost_range;    // distance within which every atom is present as local or ghost
  dsph::Method method;
  dsph::KeyPoint key_point;
  double jump_threshold;    // method adaptive: DSPH where its jump indicator exceeds this
  class NeighList *list;

  int nmax;
  double **output;
  double *sample;    // f at local and ghost atoms
  double *volume;    // m/rho at local and ghost atoms
  std::vector<int> candidates;
  std::vector<bigint> type_count;    // atoms of each type in the whole system
  double counts[2];

  void grow(int nall);
  int find_key_point(int i, const int *neighbours, int n_neighbours);
};

}    // namespace LAMMPS_NS

#endif
#endif
