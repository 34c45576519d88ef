// A particle set held by value, and the operators applied to all of it: the standalone
// path used by `dsph approx` and by the tests' references.
#pragma once

#include <cstdint>
#include <vector>

#include "dsph_cell_list.h"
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

// The key point of particle i for a single-key-point DSPH: the nearest or second-nearest
// particle of another material over the whole set, or -1 when there is none (or for self).
int find_key_point(const ParticleSet& particles, int dim, int i, KeyPoint key_point);

// The loop every whole-set operator shares: for each particle its cell-list neighbours and,
// when `use_key_point`, the key point of an interface particle (elsewhere none is needed);
// `op(i, neighbours, n_neighbours, key)` gives the result (key -1 for none), and the
// summary counts interface particles and fallbacks.  Results in the set's order.
template <class Operator>
std::vector<Approximation> apply_to_all(const ParticleSet& particles, const CubicSplineKernel& kernel,
                                        bool use_key_point, KeyPoint key_point, Summary* summary, Operator op)
{
  const int n = particles.size();
  const CellList cells(particles.x.data(), n, kernel.dim(), kernel.support());
  const ParticleView view = particles.view();
  std::vector<Approximation> results(n);
  std::vector<int> neighbours;
  Summary counts;
  counts.particles = n;
  for (int i = 0; i < n; ++i) {
    cells.neighbours(i, neighbours);
    const int n_neighbours = static_cast<int>(neighbours.size());
    int key = -1;
    if (use_key_point && is_interface(kernel, view, i, neighbours.data(), n_neighbours))
      key = find_key_point(particles, kernel.dim(), i, key_point);
    results[i] = op(i, neighbours.data(), n_neighbours, key);
    counts.interface += results[i].interface ? 1 : 0;
    counts.fallback += results[i].fallback ? 1 : 0;
  }
  if (summary) *summary = counts;
  return results;
}

// Applies the operator to every particle (cell-list neighbours; key points searched over
// the whole set); results in the set's order.  jump_threshold: see approximate().
std::vector<Approximation> approximate_all(const ParticleSet& particles, const CubicSplineKernel& kernel, Method method,
                                           KeyPoint key_point, Summary* summary = nullptr,
                                           double jump_threshold = kDefaultJumpThreshold);

}  // namespace dsph
