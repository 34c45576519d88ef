#include "dsph_kernel.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dsph {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

CubicSplineKernel::CubicSplineKernel(int dim, double h) : dim_(dim), h_(h), inv_h_(0.0), norm_(0.0)
{
  if (dim < 1 || dim > 3) throw std::invalid_argument("dimension must be 1, 2 or 3, got " + std::to_string(dim));
  if (!(h > 0.0) || !std::isfinite(h)) throw std::invalid_argument("smoothing length must be positive and finite");
  inv_h_ = 1.0 / h;
  if (dim == 1)
    norm_ = 2.0 / (3.0 * h);
  else if (dim == 2)
    norm_ = 10.0 / (7.0 * kPi * h * h);
  else
    norm_ = 1.0 / (kPi * h * h * h);
}

}  // namespace dsph
