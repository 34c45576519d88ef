// How a pair's work is shared by its two atoms' internal energies (pair dsph's work_split).
// The pair's total is fixed by the force (minus F_ij . v_ij, so that energy is conserved);
// only its split is a choice.  Independent of LAMMPS.
#pragma once

#include <algorithm>
#include <cmath>

namespace dsph {

// The share of the first of two atoms whose parts are weighted a and b: |a| / (|a| + |b|),
// half and half where both are zero.
inline double share_of(double a, double b)
{
  a = std::fabs(a);
  b = std::fabs(b);
  return a + b > 0.0 ? a / (a + b) : 0.5;
}

// The first atom's share of an energy (demand >= 0) that the two atoms of a pair give up
// within a step.  It is drawn from them as they hold internal energy (held >= 0), each
// atom's part bounded by what it holds times the pair's weight in its kernel sum
// (W_ij V_j for i: the weights of all its pairs add up to less than one, so the pairs of
// one step together cannot take more than the atom holds); what the bounds leave is split
// as `fallback` says.  An atom that holds nothing gives nothing while its partner's bound
// has room.
inline double held_share(double fallback, double demand, double held_first, double held_second, double weight_first,
                         double weight_second)
{
  const double by_held = share_of(held_first, held_second);
  if (!(demand > 0.0)) return by_held;  // a step of zero length: no bound binds
  const double first = std::min(by_held * demand, held_first * weight_first);
  const double second = std::min((1.0 - by_held) * demand, held_second * weight_second);
  return (first + fallback * (demand - first - second)) / demand;
}

// The fraction of what its neighbours may give that an atom short of internal energy takes:
// `need` (>= 0) is what it lacks to end the step at zero, `available` the sum over its
// neighbours j of held_j W_ij V_j (each gives at most that share of what it holds, and the
// shares of all the short atoms around j add up to less than one).  All of the need where
// they hold enough, else all they may give.
inline double shortfall_cover(double need, double available)
{
  return available > 0.0 ? std::min(1.0, need / available) : 0.0;
}

}  // namespace dsph
