// Shared helpers of the unit tests: particle-set builders, an independent reference
// implementation of the operators of docs/method.md, and comparison helpers.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "dsph_operator_sums.h"
#include "dsph_operators.h"
#include "dsph_particle_set.h"

namespace dsph_test {

using Position = std::array<double, 3>;
// A sampled field and its exact gradient, as functions of position and material.
using Field = std::function<double(const Position&, int material)>;
using FieldGradient = std::function<Position(const Position&, int material)>;

inline Position position_of(const dsph::ParticleSet& set, int i)
{
  return {set.x[3 * i], set.x[3 * i + 1], set.x[3 * i + 2]};
}

// A lattice of n^dim points of spacing dx starting at `origin`, each point moved by a
// uniform random offset of up to +-jitter*dx per axis (seeded, so reproducible).
inline std::vector<Position> jittered_lattice(int dim, int n, double dx, double jitter, unsigned seed,
                                              const Position& origin = {0.0, 0.0, 0.0})
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> offset(-jitter * dx, jitter * dx);
  std::vector<Position> points;
  const int ny = dim > 1 ? n : 1;
  const int nz = dim > 2 ? n : 1;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < ny; ++b)
      for (int c = 0; c < nz; ++c) {
        Position p = {origin[0] + a * dx, dim > 1 ? origin[1] + b * dx : 0.0, dim > 2 ? origin[2] + c * dx : 0.0};
        for (int k = 0; k < dim; ++k) p[k] += offset(rng);
        points.push_back(p);
      }
  return points;
}

// Particles at the given points with volume dx^dim, a material chosen by `material_of`, and
// the field sampled there.  Ids are 1-based positions in the set.
inline dsph::ParticleSet make_set(const std::vector<Position>& points, double volume,
                                  const std::function<int(const Position&)>& material_of, const Field& field)
{
  dsph::ParticleSet set;
  for (const Position& p : points) {
    const int m = material_of(p);
    set.add(set.size() + 1, p[0], p[1], p[2], volume, m, field(p, m));
  }
  return set;
}

inline std::vector<int> all_indices(const dsph::ParticleSet& set)
{
  std::vector<int> indices(set.size());
  for (int i = 0; i < set.size(); ++i) indices[i] = i;
  return indices;
}

// The operator at i with every particle of the set offered as a candidate (brute force).
inline dsph::Approximation approximate_brute(const dsph::CubicSplineKernel& kernel, dsph::Method method,
                                             const dsph::ParticleSet& set, int i, int key = -1)
{
  const std::vector<int> candidates = all_indices(set);
  return dsph::approximate(kernel, method, set.view(), i, candidates.data(), static_cast<int>(candidates.size()), key);
}

// The operator sums of every particle gathered pair by pair: add_pair over each pair once,
// as pair dsph does over its half list.  With `unit_volumes` every V is 1, so the weight
// sum is the number density sum_j W_ij (i's own W(0) included).
template <int D, int NF, unsigned Sums>
std::vector<dsph::ParticleSums<D, NF, Sums>> pair_sums(const dsph::CubicSplineKernel& kernel,
                                                       const dsph::ParticleSet& set, bool unit_volumes = false)
{
  using Vec = Eigen::Matrix<double, D, 1>;
  using Fields = Eigen::Matrix<double, NF, 1>;
  const int n = set.size();
  std::vector<dsph::ParticleSums<D, NF, Sums>> sums(n);
  const auto volume = [&](int k) { return unit_volumes ? 1.0 : set.volume[k]; };
  for (int i = 0; i < n; ++i) sums[i].reset(kernel.value(0.0) * volume(i), Fields::Constant(set.f[i]));
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      Vec xij;
      for (int a = 0; a < D; ++a) xij(a) = set.x[3 * i + a] - set.x[3 * j + a];
      const double r = xij.norm();
      if (r >= kernel.support()) continue;
      double w = 0.0, dw = 0.0;
      kernel.value_and_derivative(r, w, dw);
      const Vec grad_i = r > 0.0 ? Vec((dw / r) * xij) : Vec(Vec::Zero());
      dsph::add_pair<D, NF, Sums>(sums[i], &sums[j], set.material[i] == set.material[j], w, grad_i, xij, volume(i),
                                  volume(j), Fields::Constant(set.f[i]), Fields::Constant(set.f[j]));
    }
  return sums;
}

// True when a particle of another material lies strictly inside the support of i.
inline bool has_foreign_neighbour(const dsph::ParticleSet& set, int dim, double support, int i)
{
  for (int j = 0; j < set.size(); ++j) {
    if (j == i || set.material[j] == set.material[i]) continue;
    if (dsph::distance_squared(&set.x[3 * i], &set.x[3 * j], dim) < support * support) return true;
  }
  return false;
}

// ---------------------------------------------------------------------------------------
// Reference implementation, written from docs/method.md without looking at the core's
// arithmetic: long double sums, its own kernel, Gaussian elimination.  Its only shared
// ingredient is the degeneracy rule, which the tests keep well away from its threshold.

inline long double reference_kernel(int dim, long double h, long double r)
{
  const long double pi = 3.141592653589793238462643383279502884L;
  const long double norm = dim == 1   ? 2.0L / (3.0L * h)
                           : dim == 2 ? 10.0L / (7.0L * pi * h * h)
                                      : 1.0L / (pi * h * h * h);
  const long double q = r / h;
  if (q < 1.0L) return norm * (1.0L - 1.5L * q * q + 0.75L * q * q * q);
  if (q < 2.0L) return norm * 0.25L * (2.0L - q) * (2.0L - q) * (2.0L - q);
  return 0.0L;
}

inline long double reference_kernel_derivative(int dim, long double h, long double r)
{
  const long double pi = 3.141592653589793238462643383279502884L;
  const long double norm = dim == 1   ? 2.0L / (3.0L * h)
                           : dim == 2 ? 10.0L / (7.0L * pi * h * h)
                                      : 1.0L / (pi * h * h * h);
  const long double q = r / h;
  if (q < 1.0L) return norm / h * (-3.0L * q + 2.25L * q * q);
  if (q < 2.0L) return -norm / h * 0.75L * (2.0L - q) * (2.0L - q);
  return 0.0L;
}

struct ReferenceSums {
  int count = 0;
  long double w = 0.0L, fw = 0.0L;
  std::array<long double, 3> g = {0.0L, 0.0L, 0.0L}, dg = {0.0L, 0.0L, 0.0L}, fg = {0.0L, 0.0L, 0.0L};
  std::array<std::array<long double, 3>, 3> moment = {};
};

struct ReferenceResult {
  double f = 0.0;
  Position grad = {0.0, 0.0, 0.0};
  bool interface = false;
  bool fallback = false;
};

// Solves moment * x = rhs (dim x dim) by Gaussian elimination with partial pivoting; false
// when the matrix is degenerate in the sense of method.md (too few particles, or
// reciprocal condition number below 1e-8).
inline bool reference_solve(int dim, const ReferenceSums& sums, std::array<long double, 3> rhs,
                            std::array<long double, 3>& solution)
{
  if (sums.count < dim + 1) return false;
  Eigen::MatrixXd as_double(dim, dim);
  for (int a = 0; a < dim; ++a)
    for (int b = 0; b < dim; ++b) as_double(a, b) = static_cast<double>(sums.moment[a][b]);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(as_double);
  const auto& sigma = svd.singularValues();
  if (!(sigma(0) > 0.0) || sigma(dim - 1) / sigma(0) < 1e-8) return false;
  auto m = sums.moment;
  for (int col = 0; col < dim; ++col) {
    int pivot = col;
    for (int row = col + 1; row < dim; ++row)
      if (std::fabs(m[row][col]) > std::fabs(m[pivot][col])) pivot = row;
    std::swap(m[col], m[pivot]);
    std::swap(rhs[col], rhs[pivot]);
    for (int row = col + 1; row < dim; ++row) {
      const long double factor = m[row][col] / m[col][col];
      for (int k = col; k < dim; ++k) m[row][k] -= factor * m[col][k];
      rhs[row] -= factor * rhs[col];
    }
  }
  for (int row = dim - 1; row >= 0; --row) {
    long double value = rhs[row];
    for (int k = row + 1; k < dim; ++k) value -= m[row][k] * solution[k];
    solution[row] = value / m[row][row];
  }
  return true;
}

// The operator of method.md at particle i, key < 0 meaning x_k = x_j.
inline ReferenceResult reference_approximation(const dsph::ParticleSet& set, int dim, double h, dsph::Method method,
                                               int i, int key = -1)
{
  ReferenceSums same, foreign, all;
  const long double fi = set.f[i];
  auto add = [&](ReferenceSums& s, int j) {
    long double r2 = 0.0L;
    std::array<long double, 3> xij = {0.0L, 0.0L, 0.0L};
    for (int a = 0; a < dim; ++a) {
      xij[a] = static_cast<long double>(set.x[3 * i + a]) - set.x[3 * j + a];
      r2 += xij[a] * xij[a];
    }
    const long double r = std::sqrt(r2);
    const long double v = set.volume[j];
    const long double fj = set.f[j];
    s.count += 1;
    s.w += reference_kernel(dim, h, r) * v;
    s.fw += fj * reference_kernel(dim, h, r) * v;
    if (r == 0.0L) return;
    for (int a = 0; a < dim; ++a) {
      const long double gradv = reference_kernel_derivative(dim, h, r) * xij[a] / r * v;
      s.g[a] += gradv;
      s.fg[a] += fj * gradv;
      s.dg[a] += (fj - fi) * gradv;
      for (int b = 0; b < dim; ++b) s.moment[a][b] += gradv * (-xij[b]);
    }
  };
  for (int j = 0; j < set.size(); ++j) {
    if (dsph::distance_squared(&set.x[3 * i], &set.x[3 * j], dim) >= 4.0 * h * h) continue;
    add(all, j);
    add(set.material[j] == set.material[i] ? same : foreign, j);
  }

  ReferenceResult out;
  out.interface = foreign.count > 0;
  auto cspm_over_all = [&] {
    std::array<long double, 3> grad = {0.0L, 0.0L, 0.0L};
    if (all.w > 0.0L && reference_solve(dim, all, all.dg, grad)) {
      out.f = static_cast<double>(all.fw / all.w);
      for (int a = 0; a < dim; ++a) out.grad[a] = static_cast<double>(grad[a]);
    } else {
      out.fallback = true;
      out.f = set.f[i];
    }
  };
  if (method == dsph::Method::isph) {
    out.f = static_cast<double>(all.fw);
    for (int a = 0; a < dim; ++a) out.grad[a] = static_cast<double>(all.fg[a]);
    return out;
  }
  if (method == dsph::Method::cspm || !out.interface) {
    cspm_over_all();
    return out;
  }
  std::array<long double, 3> rhs = same.dg;
  long double numerator = same.fw;
  if (key >= 0) {
    const long double fk = set.f[key];
    numerator = all.fw - fk * foreign.w;
    for (int a = 0; a < dim; ++a) rhs[a] = all.dg[a] - (fk - fi) * foreign.g[a];
  }
  std::array<long double, 3> grad = {0.0L, 0.0L, 0.0L};
  if (!(same.w > 0.0L) || !reference_solve(dim, same, rhs, grad)) {
    cspm_over_all();
    out.fallback = true;
    return out;
  }
  out.f = static_cast<double>(numerator / same.w);
  for (int a = 0; a < dim; ++a) out.grad[a] = static_cast<double>(grad[a]);
  return out;
}

// |a - b| <= tolerance * max(1, |b|): relative for large values, absolute near zero.
inline ::testing::AssertionResult near_scaled(double a, double b, double tolerance)
{
  if (std::isfinite(a) && std::fabs(a - b) <= tolerance * std::max(1.0, std::fabs(b)))
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " vs " << b << " (difference " << a - b << ", tolerance " << tolerance
                                       << " scaled)";
}

inline ::testing::AssertionResult same_approximation(const dsph::Approximation& a, const dsph::Approximation& b,
                                                     int dim, double tolerance)
{
  if (a.interface != b.interface || a.fallback != b.fallback)
    return ::testing::AssertionFailure() << "flags differ: interface " << a.interface << "/"
                                         << b.interface << ", fallback " << a.fallback << "/" << b.fallback;
  if (!near_scaled(a.f, b.f, tolerance)) return ::testing::AssertionFailure() << "f " << a.f << " vs " << b.f;
  for (int k = 0; k < dim; ++k)
    if (!near_scaled(a.grad[k], b.grad[k], tolerance))
      return ::testing::AssertionFailure() << "grad[" << k << "] " << a.grad[k] << " vs " << b.grad[k];
  return ::testing::AssertionSuccess();
}

}  // namespace dsph_test
