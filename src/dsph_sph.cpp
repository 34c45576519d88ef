#include "dsph_sph.h"

#include "dsph_operators.h"

#include <cmath>
#include <limits>

namespace dsph {

Eigen::Matrix3d artificial_stress(const Eigen::Matrix3d& sigma_over_rho2, double epsilon, int dim)
{
  Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
  if (epsilon == 0.0) return R;
  // Only the in-plane block in 2D: the out-of-plane stress has no pair force to act on.
  // Its zeroed row and column give a zero principal value, which adds nothing.
  Eigen::Matrix3d in_plane = sigma_over_rho2;
  for (int a = dim; a < 3; ++a) {
    in_plane.row(a).setZero();
    in_plane.col(a).setZero();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(in_plane);
  Eigen::Vector3d principal = Eigen::Vector3d::Zero();
  for (int a = 0; a < 3; ++a)
    if (eigen.eigenvalues()(a) > 0.0) principal(a) = -epsilon * eigen.eigenvalues()(a);
  R = eigen.eigenvectors() * principal.asDiagonal() * eigen.eigenvectors().transpose();
  return R;
}

double own_material_volume(const CubicSplineKernel& kernel, const ParticleView& particles, int i, const int* candidates,
                           int n_candidates)
{
  const double cutsq = kernel.support() * kernel.support();
  const double w0 = kernel.value(0.0);
  double own_count = w0, own_volume = w0 * particles.volume[i], all_volume = own_volume;
  for (int n = 0; n < n_candidates; ++n) {
    const int j = candidates[n];
    if (j == i) continue;
    const double rsq = distance_squared(particles.x + 3 * i, particles.x + 3 * j, kernel.dim());
    if (rsq >= cutsq) continue;
    const double w = kernel.value(std::sqrt(rsq));
    all_volume += w * particles.volume[j];
    if (particles.material[j] == particles.material[i]) {
      own_count += w;
      own_volume += w * particles.volume[j];
    }
  }
  return own_volume / all_volume / own_count;
}

double stable_time_step(double cfl, double smoothing_length, double signal_speed, double acceleration)
{
  double dt = std::numeric_limits<double>::infinity();
  if (signal_speed > 0.0) dt = cfl * smoothing_length / signal_speed;
  if (acceleration > 0.0) dt = std::fmin(dt, 0.25 * std::sqrt(smoothing_length / acceleration));
  return dt;
}

}  // namespace dsph
