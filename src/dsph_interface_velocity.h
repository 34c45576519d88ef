// The interface velocity between two materials, for the velocity gradient of DSPH in a
// simulation.  Independent of LAMMPS; pair dsph calls it for every pair of different
// materials.
//
// Why: DSPH's velocity gradient at an interface particle i (x_k = x_j) is CSPM over i's own
// material S_i.  It keeps the jump of the strain rate across a bonded interface sharp, but
// it does not see the relative motion of the two materials at all: when they move into
// each other, the density of i (continuity) does not rise and nothing but the pair force
// resists the interpenetration.  In an impact this is unstable (docs/choices.md, "Interface
// dynamics").
//
// What: for a pair (i, j) of different materials, each side's velocity is extrapolated to
// the interface point between them with its own velocity gradient,
//   v_i^L = v_i + theta_i L_i (x_j - x_i),   v_j^R = v_j + theta_j L_j (x_i - x_j),
// with theta_i = d_i / (d_i + d_j) placing the interface point on the segment, d the
// particles' distances from the interface (interface_distance() below; 1/2 and 1/2 for
// the two rows next to a planar interface on a regular lattice, 3/2 and 1/2 one row on).
// Their impedance-weighted mean, the velocity of the acoustic Riemann problem between the
// two states without the traction term,
//   v*_ij = (Z_i v_i^L + Z_j v_j^R) / (Z_i + Z_j),   Z = rho c,
// is the velocity of the interface point.  The gradient of i then takes the foreign pairs
// as interface points of known velocity:
//   grad v_i = M(N_i)^-1 [ dg(S_i) + sum_{j in D_i} grad_i W_ij V_j ((v*_ij - v_i) / theta_i)^T ]
//            = G_i + M(N_i)^-1 sum_{j in D_i} grad_i W_ij V_j (gap_ij)^T,
//   gap_ij = (v*_ij - v_i^L) / theta_i = Z_j (v_j^R - v_i^L) / ((Z_i + Z_j) theta_i),
// with G_i DSPH's own-material gradient (the second line follows from M(N) = M(S) + M(D)).
// Where both materials' fields are linear up to a bonded interface, v_i^L = v_j^R and the
// gap is zero: the gradient is DSPH's, exact on each side.  Where the materials move into or
// away from each other, the gap is their relative velocity at the interface, shared by the
// impedances as in a Riemann problem (the softer side takes more of the compression).
#pragma once

#include <Eigen/Dense>
#include <cmath>

namespace dsph {

// The state of one side of an interface pair: its velocity, velocity gradient
// (L(a, b) = d v_a / d x_b), impedance rho c and distance from the interface.
template <int D>
struct InterfaceSide {
  Eigen::Matrix<double, D, 1> velocity;
  Eigen::Matrix<double, D, D> gradient;
  double impedance;
  double distance;
};

// The distance of an interface particle from the interface: half-way between the front of
// its own material and the front of the others along its interface normal n (unit,
// towards the other materials), own_front = max over own neighbours (i included) of
// n . (x_k - x_i) and other_front = min over foreign neighbours of n . (x_j - x_i).  Exact
// for a planar interface between regular lattices of either spacing.
inline double interface_distance(double own_front, double other_front)
{
  return 0.5 * (own_front + other_front);
}

// theta_i, the fraction of the segment from i to j on i's side of the interface point.
// Far-fetched distances (a particle passed into the other material) fall back to the
// midpoint; the point stays at least a tenth of the way from either particle.
inline double interface_fraction(double distance_i, double distance_j)
{
  const double distances = distance_i + distance_j;
  return distances > 0.0 && distance_i > 0.0 && distance_j > 0.0
             ? std::fmin(0.9, std::fmax(0.1, distance_i / distances))
             : 0.5;
}

// i's share of a velocity difference v_j - v_i at the interface point half-way between the
// two (theta_i = 1/2), 2 Z_j / (Z_i + Z_j): the velocity of the acoustic Riemann problem
// is v_i + share / 2 (v_j - v_i).  The shares of the two sides add up to 2; an even share,
// 1, when both impedances are zero.  pair dsph weighs i's stress by it in the pair force
// (stress_form auto with dsph and adaptive: the acoustic interface stress).
inline double interface_share(double impedance_i, double impedance_j)
{
  const double impedances = impedance_i + impedance_j;
  return impedances > 0.0 ? 2.0 * impedance_j / impedances : 1.0;
}

// The weight of v_j^R - v_i^L in gap_ij, Z_j / ((Z_i + Z_j) theta_i); zero when both
// impedances are zero (no sound speed on either side: nothing to share).
inline double interface_gap_weight(double impedance_i, double impedance_j, double distance_i, double distance_j)
{
  if (!(impedance_i + impedance_j > 0.0)) return 0.0;
  return 0.5 * interface_share(impedance_i, impedance_j) / interface_fraction(distance_i, distance_j);
}

// v_j^R - v_i^L: the two sides' velocities extrapolated with their gradients to the
// interface point between them (above), xji = x_j - x_i.
template <int D>
Eigen::Matrix<double, D, 1> extrapolated_difference(const InterfaceSide<D>& i, const InterfaceSide<D>& j,
                                                    const Eigen::Matrix<double, D, 1>& xji)
{
  using Vec = Eigen::Matrix<double, D, 1>;
  const double theta_i = interface_fraction(i.distance, j.distance);
  const double theta_j = 1.0 - theta_i;
  const Vec vi = i.velocity + theta_i * (i.gradient * xji);
  const Vec vj = j.velocity - theta_j * (j.gradient * xji);
  return vj - vi;
}

// gap_ij of side i against side j (above), xji = x_j - x_i.  Zero when both impedances are
// zero (no sound speed on either side: nothing to share).
template <int D>
Eigen::Matrix<double, D, 1> interface_gap(const InterfaceSide<D>& i, const InterfaceSide<D>& j,
                                          const Eigen::Matrix<double, D, 1>& xji)
{
  return interface_gap_weight(i.impedance, j.impedance, i.distance, j.distance) * extrapolated_difference<D>(i, j, xji);
}

// The acoustic Riemann problem between two elastic solids has, besides the impedance-
// weighted mean of their stresses (interface_share), a traction from the jump of their
// velocities at the interface: Z_n Z_n' / (Z_n + Z_n') times the normal jump (Z_n = rho c,
// the longitudinal impedance) and Z_s Z_s' / (Z_s + Z_s') times the tangential one
// (Z_s = sqrt(rho G), the shear impedance).  It resists the two materials closing in,
// opening up or sliding at the interface point and turns the work into heat.  pair dsph adds
// it between bonded solids (interface_dissipation): without it DSPH's bonded interface pumps
// internal energy into noise (docs/choices.md, "Interface dissipation").
//
// Which jump: the two sides' velocities extrapolated to the interface point (interface_gap's
// v_i^L and v_j^R), which agree on fields linear up to the interface, so that a smooth wave
// crosses it undamped.  The force pass applies it as factors on the plain velocity difference
// v_i - v_j of the pair, one for its normal and one for its tangential part, each the
// extrapolated jump's projection on the plain one, clipped to [0, 1] (a minmod): the traction
// then never does work with the two atoms' relative motion, it only heats.
struct InterfaceLimiters {
  double normal = 0.0;
  double tangential = 0.0;
};

inline double clipped_ratio(double numerator, double denominator)
{
  if (!(denominator > 0.0)) return 0.0;
  return std::fmin(1.0, std::fmax(0.0, numerator / denominator));
}

// xij = x_i - x_j.
template <int D>
InterfaceLimiters interface_limiters(const InterfaceSide<D>& i, const InterfaceSide<D>& j,
                                     const Eigen::Matrix<double, D, 1>& xij)
{
  using Vec = Eigen::Matrix<double, D, 1>;
  const double rsq = xij.squaredNorm();
  if (!(rsq > 0.0)) return {};
  const Vec extrapolated = -extrapolated_difference<D>(i, j, Vec(-xij));
  const Vec plain = i.velocity - j.velocity;
  const double plain_normal = plain.dot(xij), extrapolated_normal = extrapolated.dot(xij);
  const Vec plain_tangential = plain - (plain_normal / rsq) * xij;
  const Vec extrapolated_tangential = extrapolated - (extrapolated_normal / rsq) * xij;
  InterfaceLimiters limiters;
  limiters.normal = clipped_ratio(extrapolated_normal * plain_normal, plain_normal * plain_normal);
  limiters.tangential = clipped_ratio(extrapolated_tangential.dot(plain_tangential), plain_tangential.squaredNorm());
  return limiters;
}

// The impedance of a series pair, Z Z' / (Z + Z'); zero when both are.
inline double series_impedance(double z_i, double z_j)
{
  const double sum = z_i + z_j;
  return sum > 0.0 ? z_i * z_j / sum : 0.0;
}

// The normal velocity term of the interface traction as a viscosity of the pair (Pi, whose
// force on i is -m_i m_j (dW/dr / r) Pi x_ij, as Monaghan's):
//   Pi_n = -2 beta Z_n phi_n (v_ij . x_ij) / (|x_ij| rho_i rho_j),
// Z_n the series impedance of the longitudinal ones, phi_n the normal limiter, beta the
// keyword's factor (1: the Riemann problem's own); > 0 while the pair closes in.
inline double interface_normal_viscosity(double beta, double normal_impedance, double limiter, double vij_dot_xij,
                                         double r, double rho_i, double rho_j)
{
  if (!(r > 0.0)) return 0.0;
  return -2.0 * beta * normal_impedance * limiter * vij_dot_xij / (r * rho_i * rho_j);
}

// The pair's viscosity with both: an artificial viscosity (Monaghan's, >= 0, closing in only)
// and the traction's normal term model the same dissipation of a compression, so a closing
// pair takes the larger of the two, not their sum; an opening one the traction's (< 0).
inline double combined_normal_viscosity(double artificial, double interface)
{
  return interface > 0.0 ? std::fmax(artificial, interface) : artificial + interface;
}

// The tangential velocity term of the interface traction as a pair term T, the force on i
// being m_i m_j (dW/dr / r) T (as the stress terms sigma / (rho_i rho_j) x_ij):
//   T = 2 beta Z_s phi_t |x_ij| (v_ij - (v_ij . e) e) / (rho_i rho_j),   e = x_ij / |x_ij|,
// Z_s the series impedance of the shear ones, phi_t the tangential limiter.  Since
// dW/dr < 0 the force opposes the sliding, and its work on the pair is never positive.
template <int D>
Eigen::Matrix<double, D, 1> interface_shear_term(double beta, double shear_impedance, double limiter,
                                                 const Eigen::Matrix<double, D, 1>& vij,
                                                 const Eigen::Matrix<double, D, 1>& xij, double rho_i, double rho_j)
{
  const double rsq = xij.squaredNorm();
  if (!(rsq > 0.0)) return Eigen::Matrix<double, D, 1>::Zero();
  const Eigen::Matrix<double, D, 1> sliding = vij - (vij.dot(xij) / rsq) * xij;
  return (2.0 * beta * shear_impedance * limiter * std::sqrt(rsq) / (rho_i * rho_j)) * sliding;
}

}  // namespace dsph
