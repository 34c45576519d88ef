#include "dsph_operators.h"

#include "dsph_operator_sums.h"

#include <Eigen/Dense>
#include <cmath>
#include <utility>

namespace dsph {

bool parse_method(const std::string& word, Method& method)
{
  if (word == "isph")
    method = Method::isph;
  else if (word == "cspm")
    method = Method::cspm;
  else if (word == "dsph")
    method = Method::dsph;
  else if (word == "adaptive")
    method = Method::adaptive;
  else
    return false;
  return true;
}

bool parse_key_point(const std::string& word, KeyPoint& key_point)
{
  if (word == "self")
    key_point = KeyPoint::self;
  else if (word == "nearest")
    key_point = KeyPoint::nearest;
  else if (word == "second")
    key_point = KeyPoint::second;
  else
    return false;
  return true;
}

const char* method_name(Method method)
{
  switch (method) {
    case Method::isph: return "isph";
    case Method::cspm: return "cspm";
    case Method::dsph: return "dsph";
    case Method::adaptive: return "adaptive";
  }
  return "?";
}

const char* key_point_name(KeyPoint key_point)
{
  switch (key_point) {
    case KeyPoint::self: return "self";
    case KeyPoint::nearest: return "nearest";
    case KeyPoint::second: return "second";
  }
  return "?";
}

bool is_interface(const CubicSplineKernel& kernel, const ParticleView& particles, int i, const int* candidates,
                  int n_candidates)
{
  const double cutsq = kernel.support() * kernel.support();
  const double* xi = particles.x + 3 * i;
  for (int n = 0; n < n_candidates; ++n) {
    const int j = candidates[n];
    if (particles.material[j] != particles.material[i] &&
        distance_squared(xi, particles.x + 3 * j, kernel.dim()) < cutsq)
      return true;
  }
  return false;
}

void KeyPointSearch::offer(int index, double distance_squared, std::int64_t id)
{
  const Candidate offered{index, distance_squared, id};
  // Periodic images share an id: a particle keeps only its closest image.
  if (nearest_.index >= 0 && id == nearest_.id) {
    if (distance_squared < nearest_.rsq) nearest_ = offered;
    return;
  }
  if (second_.index >= 0 && id == second_.id) {
    if (distance_squared < second_.rsq) second_ = offered;
    if (second_.before(nearest_.rsq, nearest_.id)) std::swap(nearest_, second_);
    return;
  }
  if (nearest_.index < 0 || offered.before(nearest_.rsq, nearest_.id)) {
    second_ = nearest_;
    nearest_ = offered;
  } else if (second_.index < 0 || offered.before(second_.rsq, second_.id)) {
    second_ = offered;
  }
}

namespace {

template <int NF>
Eigen::Matrix<double, NF, 1> fields_at(const double* f, int stride, int j)
{
  return Eigen::Map<const Eigen::Matrix<double, NF, 1>>(f + static_cast<long>(stride) * j);
}

// The gradient of the second-order model of the particle's own material, against which the
// adaptive indicator measures CSPM and DSPH: the weighted least-squares fit of
//   f_j - f_i = G . dx + 1/2 dx^T H dx   over j in S_i (i excluded), weights W_ij V_j,
// in offsets scaled by 1/h so that the normal matrix is well scaled.  A jump does not enter
// (only S_i is used) and neither does curvature (H is fitted), so this gradient is what
// tells a jump from a curved continuous field.  False when the fit is degenerate: fewer
// neighbours than unknowns, or a reciprocal condition number of the normal matrix below
// kMinReciprocalCondition.
template <int D, int NF>
bool own_material_gradient(const CubicSplineKernel& kernel, const ParticleView& p, const double* f, int stride, int i,
                           const int* candidates, int n_candidates, Eigen::Matrix<double, D, NF>& gradient)
{
  constexpr int Q = D + D * (D + 1) / 2;  // unknowns: G, then the upper triangle of H
  using Basis = Eigen::Matrix<double, Q, 1>;
  using Fields = Eigen::Matrix<double, NF, 1>;
  const double* xi = p.x + 3 * i;
  const Fields fi = fields_at<NF>(f, stride, i);
  const int mi = p.material[i];
  const double cutsq = kernel.support() * kernel.support();
  const double inv_h = 1.0 / kernel.h();

  Eigen::Matrix<double, Q, Q> normal = Eigen::Matrix<double, Q, Q>::Zero();
  Eigen::Matrix<double, Q, NF> rhs = Eigen::Matrix<double, Q, NF>::Zero();
  int count = 0;
  for (int n = 0; n < n_candidates; ++n) {
    const int j = candidates[n];
    if (j == i || p.material[j] != mi) continue;
    const double* xj = p.x + 3 * j;
    const double rsq = distance_squared(xi, xj, D);
    if (rsq >= cutsq) continue;
    Basis basis;
    double s[D];
    for (int a = 0; a < D; ++a) s[a] = (xj[a] - xi[a]) * inv_h;
    int k = 0;
    for (int a = 0; a < D; ++a) basis(k++) = s[a];
    for (int a = 0; a < D; ++a)
      for (int b = a; b < D; ++b) basis(k++) = a == b ? 0.5 * s[a] * s[a] : s[a] * s[b];
    const double wv = kernel.value(std::sqrt(rsq)) * p.volume[j];
    normal.noalias() += (wv * basis) * basis.transpose();
    rhs.noalias() += (wv * basis) * (fields_at<NF>(f, stride, j) - fi).transpose();
    ++count;
  }
  if (count < Q) return false;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, Q, Q>> eigen(normal, Eigen::EigenvaluesOnly);
  const auto& lambda = eigen.eigenvalues();  // ascending
  if (!(lambda(Q - 1) > 0.0) || !std::isfinite(lambda(Q - 1)) ||
      !(lambda(0) / lambda(Q - 1) >= kMinReciprocalCondition))
    return false;
  const Eigen::Matrix<double, Q, NF> coefficients = normal.ldlt().solve(rhs);
  gradient = coefficients.template topRows<D>() * inv_h;
  return true;
}

// Method::adaptive at an interface particle where DSPH (`out`, x_k = x_j) and CSPM (`full`)
// are both well posed.  The jump indicator of each quantity is E_cspm / E_dsph, the ratio of
// the two operators' distances from the own-material model: its sample f_i for the value,
// own_material_gradient for the gradient (Frobenius norms over the NF fields, so one
// decision covers all of them).  DSPH stays where the indicator exceeds the threshold;
// CSPM's result replaces it elsewhere.  The value and the gradient are decided separately:
// a jump leaks into CSPM's value and gradient with different weights (docs/choices.md).
// Without a second-order fit the model's gradient is DSPH's own (the first-order fit of
// S_i), so the gradient stays DSPH's.
template <int D, int NF>
void choose_adaptive(const CubicSplineKernel& kernel, const ParticleView& p, const double* f, int stride, int i,
                     const int* candidates, int n_candidates, double threshold, const FieldsResult<D, NF>& full,
                     FieldsResult<D, NF>& out)
{
  const double threshold_squared = threshold * threshold;
  const Eigen::Matrix<double, NF, 1> fi = fields_at<NF>(f, stride, i);
  if (!((full.f - fi).squaredNorm() > threshold_squared * (out.f - fi).squaredNorm())) out.f = full.f;
  Eigen::Matrix<double, D, NF> model;
  if (!own_material_gradient<D, NF>(kernel, p, f, stride, i, candidates, n_candidates, model)) return;
  if (!((full.grad - model).squaredNorm() > threshold_squared * (out.grad - model).squaredNorm())) {
    out.grad = full.grad;
    out.own_material = false;
  }
}

// The one implementation of method.md's operators; `f` holds NF values per particle at
// f[stride * j + c].
template <int D, int NF>
FieldsResult<D, NF> approximate_in(const CubicSplineKernel& kernel, Method method, const ParticleView& p,
                                   const double* f, int stride, int i, const int* candidates, int n_candidates, int key,
                                   double jump_threshold)
{
  using Vec = Eigen::Matrix<double, D, 1>;
  using Fields = Eigen::Matrix<double, NF, 1>;
  const auto field_at = [&](int j) { return fields_at<NF>(f, stride, j); };
  if (method == Method::adaptive) key = -1;  // adaptive weighs CSPM against DSPH x_k = x_j
  const double* xi = p.x + 3 * i;
  const Fields fi = field_at(i);
  const int mi = p.material[i];
  const double cutsq = kernel.support() * kernel.support();

  SetSums<D, NF> same, foreign;
  same.add_self(kernel.value(0.0) * p.volume[i], fi);
  for (int n = 0; n < n_candidates; ++n) {
    const int j = candidates[n];
    if (j == i) continue;
    const double* xj = p.x + 3 * j;
    const double rsq = distance_squared(xi, xj, D);
    if (rsq >= cutsq) continue;
    const double r = std::sqrt(rsq);
    Vec xij;
    for (int a = 0; a < D; ++a) xij(a) = xi[a] - xj[a];
    const double vj = p.volume[j];
    const double wv = kernel.value(r) * vj;
    // grad_i W_ij = dW/dr x_ij / r; coincident particles contribute no gradient.
    const Vec gradv = r > 0.0 ? Vec((kernel.derivative(r) * vj / r) * xij) : Vec(Vec::Zero());
    (p.material[j] == mi ? same : foreign).add(wv, gradv, -xij, field_at(j), fi);
  }

  const bool interface = foreign.count > 0;
  if (method == Method::dsph && key >= 0 && interface && same.w > 0.0 && is_solvable<D>(same.moment, same.count)) {
    // One key point for the foreign domain: its value replaces every foreign sample.
    SetSums<D, NF> all = same;
    all += foreign;
    FieldsResult<D, NF> out;
    out.interface = true;
    const Fields fk = field_at(key);
    const Eigen::Matrix<double, D, D> inverse = same.moment.inverse();
    out.f = (all.fw - fk * foreign.w) / same.w;
    out.grad.noalias() = inverse * (all.dg - foreign.g * (fk - fi).transpose());
    return out;
  }
  FieldsResult<D, NF> out = finish_operator<D, NF>(method, same, foreign, fi);
  if (method == Method::adaptive && interface && !out.fallback) {
    SetSums<D, NF> all = same;
    all += foreign;
    FieldsResult<D, NF> full;
    cspm<D, NF>(all, fi, full);
    // A degenerate M(N_i) leaves no CSPM to choose: DSPH, which is well posed, stands.
    if (!full.fallback)
      choose_adaptive<D, NF>(kernel, p, f, stride, i, candidates, n_candidates, jump_threshold, full, out);
  }
  return out;
}

template <int D>
Approximation approximate_scalar(const CubicSplineKernel& kernel, Method method, const ParticleView& particles, int i,
                                 const int* candidates, int n_candidates, int key, double jump_threshold)
{
  const auto r =
      approximate_in<D, 1>(kernel, method, particles, particles.f, 1, i, candidates, n_candidates, key, jump_threshold);
  Approximation out;
  out.f = r.f(0);
  for (int a = 0; a < D; ++a) out.grad[a] = r.grad(a, 0);
  out.interface = r.interface;
  out.fallback = r.fallback;
  return out;
}

template <int D>
VelocityGradient approximate_velocity_gradient_in(const CubicSplineKernel& kernel, Method method,
                                                  const ParticleView& particles, const double* velocity, int i,
                                                  const int* candidates, int n_candidates, int key,
                                                  double jump_threshold)
{
  const auto r =
      approximate_in<D, D>(kernel, method, particles, velocity, 3, i, candidates, n_candidates, key, jump_threshold);
  VelocityGradient out;
  for (int c = 0; c < D; ++c)
    for (int a = 0; a < D; ++a) out.L[c][a] = r.grad(a, c);
  out.interface = r.interface;
  out.fallback = r.fallback;
  out.own_material = r.own_material;
  return out;
}

}  // namespace

double reciprocal_condition(const double* m, int dim)
{
  switch (dim) {
    case 1: return std::isfinite(m[0]) && m[0] != 0.0 ? 1.0 : 0.0;
    case 2:
      return reciprocal_condition<2>(
          Eigen::Matrix2d(Eigen::Map<const Eigen::Matrix<double, 2, 2, Eigen::RowMajor>>(m)));
    default:
      return reciprocal_condition<3>(
          Eigen::Matrix3d(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m)));
  }
}

Approximation approximate(const CubicSplineKernel& kernel, Method method, const ParticleView& particles, int i,
                          const int* candidates, int n_candidates, int key, double jump_threshold)
{
  switch (kernel.dim()) {
    case 1: return approximate_scalar<1>(kernel, method, particles, i, candidates, n_candidates, key, jump_threshold);
    case 2: return approximate_scalar<2>(kernel, method, particles, i, candidates, n_candidates, key, jump_threshold);
    default: return approximate_scalar<3>(kernel, method, particles, i, candidates, n_candidates, key, jump_threshold);
  }
}

VelocityGradient approximate_velocity_gradient(const CubicSplineKernel& kernel, Method method,
                                               const ParticleView& particles, const double* velocity, int i,
                                               const int* candidates, int n_candidates, int key, double jump_threshold)
{
  switch (kernel.dim()) {
    case 1:
      return approximate_velocity_gradient_in<1>(kernel, method, particles, velocity, i, candidates, n_candidates, key,
                                                 jump_threshold);
    case 2:
      return approximate_velocity_gradient_in<2>(kernel, method, particles, velocity, i, candidates, n_candidates, key,
                                                 jump_threshold);
    default:
      return approximate_velocity_gradient_in<3>(kernel, method, particles, velocity, i, candidates, n_candidates, key,
                                                 jump_threshold);
  }
}

}  // namespace dsph
