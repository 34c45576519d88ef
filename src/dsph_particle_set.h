// A particle set held by value, and the operators applied to all of it: the standalone
// path used by `dsph approx` and by the tests' references.
#pragma once

#include <cstdint>
#include <vector>

#include "dsph_operators.h"

namespace dsph {

struct ParticleSet {
  std::vector<std::int64_t> id;
  std::vector<double> x;  // stride 3
  std::vector<double> volume;
  std::vector<int> material;
  std::vector<double> f;
  // The sampled derivative df/dx, one per particle, or empty: only the explicit 1D form of
  // Liu et al. (dsph_liu1d.h) needs it.  add() leaves it alone.
  std::vector<double> dfdx;

  int size() const { return static_cast<int>(id.size()); }
  ParticleView view() const { return {x.data(), volume.data(), material.data(), f.data()}; }
  void add(std::int64_t id_, double x_, double y_, double z_, double volume_, int material_, double f_);
};

struct Summary {
  int particles = 0;
  int interface = 0;
  int fallback = 0;
};

// Applies the operator to every particle (cell-list neighbours; key points searched over
// the whole set); results in the set's order.  jump_threshold: see approximate().
std::vector<Approximation> approximate_all(const ParticleSet& particles, const CubicSplineKernel& kernel, Method method,
                                           KeyPoint key_point, Summary* summary = nullptr,
                                           double jump_threshold = kDefaultJumpThreshold);

// The key point of particle i for a single-key-point DSPH: the nearest or second-nearest
// particle of another material over the whole set, or -1 when there is none (or for self).
int find_key_point(const ParticleSet& particles, int dim, int i, KeyPoint key_point);

}  // namespace dsph
