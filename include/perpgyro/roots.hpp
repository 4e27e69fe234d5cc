// The perpendicular gyroscope's eigenfrequencies (MODEL.md §4-§6): the tip stiffness implied by
// the paper's Q (det Q = det A · det P with P = K − ω²M + iωΩG, EQUATIONS.md §7.2) handed to the
// gyroscopic determinant solver, whose roots are therefore the roots of det Q.
#pragma once

#include "gyroscopic.hpp"
#include "q_matrix.hpp"

namespace perpgyro {

/// The solver of one model of this library: construction validates the parameters and the
/// options (ParameterError naming the culprit), then computes the model's spectral data once
/// with `Data`; `solve` is the gyroscopic solver's.
template <class T, int N, SpectralData<T, N> (*Data)(const Parameters<T>&)>
class ModelSolver : public GyroscopicSolver<T, N> {
 public:
  explicit ModelSolver(const Parameters<T>& p, SolverOptions options = {})
      : GyroscopicSolver<T, N>(checked(p, options), options), p_(p) {}

  const Parameters<T>& parameters() const noexcept { return p_; }

 private:
  static SpectralData<T, N> checked(const Parameters<T>& p, const SolverOptions& o) {
    p.validate();
    if (!(o.rel_tol > 0) || !std::isfinite(o.rel_tol))
      throw ParameterError("rel_tol", "rel_tol must be finite and > 0");
    if (o.max_iterations < 1) throw ParameterError("max_iterations", "max_iterations must be >= 1");
    return Data(p);
  }

  Parameters<T> p_;
};

/// Spectral data of the perpendicular gyroscope, from the flexibility A B⁻¹ of the paper's Q,
/// computed in extended precision.
template <class T>
SpectralData<T, 6> spectral_data(const Parameters<T>& p) {
  using W = typename detail::work_precision<T>::type;
  const Parameters<W> pw = detail::cast_parameters<W>(p);
  // once: on a square or rectangular plate this is the plate solve
  const BaseSprings<W> springs = base_springs(pw);
  // the same flexibility formed in double measures the rounding of its formation
  const Matrix6<double> F_double =
      assemble_q(detail::cast_parameters<double>(p), detail::cast_springs<double>(springs))
          .tip_flexibility();
  return gyroscopic_spectral_data<T, 6, W>(assemble_q(pw, springs).tip_flexibility(),
                                           spinner_mass(pw), dof::theta_x, dof::theta_y, pw.I1,
                                           &F_double);
}

/// Eigenfrequencies of the perpendicular gyroscope for one parameter set, at any gyricity.
/// Construction validates the parameters and does the Ω-independent work once.
template <class T = double>
class Solver : public ModelSolver<T, 6, spectral_data<T>> {
 public:
  using ModelSolver<T, 6, spectral_data<T>>::ModelSolver;
};

/// Convenience: the six eigenfrequencies of `p` at gyricity Ω [rad/s].
template <class T>
Spectrum<T, 6> eigenfrequencies(const Parameters<T>& p, T gyricity, SolverOptions options = {}) {
  return Solver<T>(p, options).solve(gyricity);
}

// The project's own targets define PERPGYRO_EXTERN_TEMPLATES and link these instantiations,
// compiled once (src/instances): each one costs tens of seconds of compile time at -O3.
#if defined(PERPGYRO_EXTERN_TEMPLATES)
extern template SpectralData<double, 6> spectral_data<double>(const Parameters<double>&);
extern template class GyroscopicSolver<double, 6>;
#endif

}  // namespace perpgyro
