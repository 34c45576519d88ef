// Smoothing kernels of the DSPH core.  Independent of LAMMPS.
#pragma once

namespace dsph {

// The cubic B-spline of Monaghan & Lattanzio with smoothing length h and support 2h,
// normalised in 1, 2 or 3 dimensions (docs/method.md, "Notation").
class CubicSplineKernel {
 public:
  // Throws std::invalid_argument unless 1 <= dim <= 3 and h > 0.
  CubicSplineKernel(int dim, double h);

  int dim() const { return dim_; }
  double h() const { return h_; }
  double support() const { return 2.0 * h_; }

  // W(r); zero for r >= 2h.  Inline: it is called for every particle pair.
  double value(double r) const
  {
    const double q = r * inv_h_;
    if (q < 1.0) return norm_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return norm_ * 0.25 * t * t * t;
    }
    return 0.0;
  }
  // W(r) and dW/dr together (one branch on q for both).
  void value_and_derivative(double r, double& w, double& dw_dr) const
  {
    const double q = r * inv_h_;
    if (q < 1.0) {
      w = norm_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
      dw_dr = norm_ * inv_h_ * (-3.0 * q + 2.25 * q * q);
    } else if (q < 2.0) {
      const double t = 2.0 - q;
      w = norm_ * 0.25 * t * t * t;
      dw_dr = -norm_ * inv_h_ * 0.75 * t * t;
    } else {
      w = dw_dr = 0.0;
    }
  }
  // dW/dr; zero for r >= 2h and at r = 0.
  double derivative(double r) const
  {
    const double q = r * inv_h_;
    if (q < 1.0) return norm_ * inv_h_ * (-3.0 * q + 2.25 * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -norm_ * inv_h_ * 0.75 * t * t;
    }
    return 0.0;
  }

 private:
  int dim_;
  double h_;
  double inv_h_;
  double norm_;  // s_d of method.md
};

}  // namespace dsph
