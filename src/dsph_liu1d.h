// A 1D DSPH variant, kept apart from the contract of docs/method.md: the explicit
// ("one pass") form of the Taylor-expansion DSPH of Liu, Liu & Lam (2003) that reproduces
// all 18 entries of Table 1 of the seed paper (examples/table1/README.md).
//
// Header-only on purpose: it adds no source file to dsph_core.  Used by the tool's
// `--method liu1d` (tools/dsph_approx.cpp, examples/table1) and tests/unit/test_table1.cpp.
//
// Derivation.  Split the support of particle i into Omega_1 (same material, S_i) and
// Omega_2 (other material, D_i) and expand f to first order about x_i in Omega_1 and about
// the key point x_k in Omega_2:
//
//   Omega_1:  f(x) ~ f_i + f'_i (x - x_i)          Omega_2:  f(x) ~ f_k + f'_k (x - x_k)
//
// Substituting into the kernel sums over the *whole* support N_i and moving the known
// terms to the right-hand side gives, with f_i, f'_i on the right the particle's own
// sampled value and derivative and f'_k the sampled derivative at the key point:
//
//   f_i  = [ sum_N f_j W V - (f_k - f_i) sum_D W V ] / sum_N W V
//   f'_i = [ sum_N (f_j - f_i) W' V - (f_k - f_i) sum_D W' V
//            - f'_k sum_D (x_j - x_k) W' V + f'_i sum_D (x_j - x_i) W' V ] / sum_N (x_j - x_i) W' V
//
// where W' = d/dx_i W_ij.  Equivalently: CSPM over all of N_i in which each foreign sample
// f_j is replaced by a ghost value continued from the evaluated side,
//   function:   g_j = f_i + (f_j - f_k)
//   derivative: g_j = f_i + f'_i (x_j - x_i) + (f_j - f_k - f'_k (x_j - x_k)).
// For x_k = x_j ("self") every foreign particle is its own key point, so the foreign
// residuals vanish and the ghosts are the zeroth/first-order continuation of f_i, f'_i.
//
// Relation to method.md: the contract is what one gets by treating the f_i and f'_i of the
// correction terms as the unknowns and solving (f_i w(N) = ... + f_i w(D) gives the
// one-sided fw/w(S) form; f'_i M(N) = ... + f'_i M(D) gives M(S)^-1), except that the
// contract also drops the f'_k term, which vanishes for x_k = x_j and for a single foreign
// particle that is the key point.  This variant instead evaluates the right-hand side once
// with the sampled f_i, f'_i and keeps the denominators over the whole support.  It needs
// the sampled derivative, so it is a test/diagnostic operator (reproducing Table 1), not a
// simulation one, and exists in 1D only.
#pragma once

#include <cmath>
#include <vector>

#include "dsph_cell_list.h"
#include "dsph_kernel.h"
#include "dsph_operators.h"
#include "dsph_particle_set.h"

namespace dsph {

// The explicit 1D form above at particle i (first coordinate only).  `dfdx` holds the
// sampled derivative of every particle (read at i and at the key point).  `candidates`
// as in approximate(); key < 0 means x_k = x_j.  Away from an interface the result is
// CSPM over N_i.  If sum_N W V <= 0 or the derivative moment vanishes (an isolated
// particle) the particle keeps f_i and a zero derivative and is flagged as a fallback.
inline Approximation approximate_liu1d_explicit(const CubicSplineKernel& kernel, const ParticleView& p,
                                                const double* dfdx, int i, const int* candidates, int n_candidates,
                                                int key = -1)
{
  const double xi = p.x[3 * i];
  const double fi = p.f[i];
  const double dfi = dfdx[i];
  const int mi = p.material[i];
  const double support = kernel.support();

  double w = kernel.value(0.0) * p.volume[i];  // sum_N W V (i itself included)
  double fw = fi * w;                          // sum_N g_j W V, function ghosts
  double dg = 0.0;                             // sum_N (g_j - f_i) W' V, derivative ghosts
  double moment = 0.0;                         // sum_N (x_j - x_i) W' V
  bool interface = false;
  for (int n = 0; n < n_candidates; ++n) {
    const int j = candidates[n];
    if (j == i) continue;
    const double xji = p.x[3 * j] - xi;
    const double r = std::fabs(xji);
    if (r >= support) continue;
    const double wv = kernel.value(r) * p.volume[j];
    // d/dx_i W(|x_i - x_j|) = dW/dr (x_i - x_j)/r; zero for coincident particles.
    const double gv = r > 0.0 ? kernel.derivative(r) * (-xji / r) * p.volume[j] : 0.0;
    double g_function = p.f[j];
    double g_derivative = p.f[j];
    if (p.material[j] != mi) {
      interface = true;
      const int k = key < 0 ? j : key;
      const double residual = p.f[j] - p.f[k];
      const double residual1 = residual - dfdx[k] * (p.x[3 * j] - p.x[3 * k]);
      g_function = fi + residual;
      g_derivative = fi + dfi * xji + residual1;
    }
    w += wv;
    fw += g_function * wv;
    dg += (g_derivative - fi) * gv;
    moment += xji * gv;
  }

  Approximation out;
  out.interface = interface;
  if (!(w > 0.0) || !(std::fabs(moment) > 0.0) || !std::isfinite(moment)) {
    out.fallback = true;
    out.f = fi;
    return out;
  }
  out.f = fw / w;
  out.grad[0] = dg / moment;
  return out;
}

// The explicit form at every particle of a 1D set (the tool's `--method liu1d`), key points
// as for approximate_all: the nearest or second-nearest foreign particle over the whole set,
// ties by smaller id, looked up for interface particles only (elsewhere the form is CSPM);
// self = each foreign particle its own key point.  Cell-list neighbours.  `dfdx` holds one
// sampled derivative per particle.
inline std::vector<Approximation> approximate_all_liu1d_explicit(const ParticleSet& particles,
                                                                 const std::vector<double>& dfdx,
                                                                 const CubicSplineKernel& kernel, KeyPoint key_point,
                                                                 Summary* summary = nullptr)
{
  const ParticleView view = particles.view();
  return apply_to_all(particles, kernel, key_point != KeyPoint::self, key_point, summary,
                      [&](int i, const int* neighbours, int n_neighbours, int key) {
                        return approximate_liu1d_explicit(kernel, view, dfdx.data(), i, neighbours, n_neighbours, key);
                      });
}

}  // namespace dsph
