// The solver of each model (docs/equations.md §10.2, §12): the model's description
// (model/system.hpp) in extended precision handed to the gyroscopic determinant solver, whose
// roots are the roots of det Q (det Q = det A · det P, P = K − ω²M + iωΩG).
#pragma once

#include <cmath>

#include <perpgyro/model/system.hpp>
#include <perpgyro/solve/gyroscopic.hpp>

namespace perpgyro {

/// The solver of model M for one parameter set. Construction validates the parameters and the
/// options (ParameterError naming the culprit), computes the base springs once (on a square or
/// rectangular plate, the plate solve) and the spectral data from them; `solve` is the
/// gyroscopic solver's. Everything else that needs the springs (modes, whirl, fields) takes
/// them from `springs()`.
template <class T, Model M>
class ModelSolver : public GyroscopicSolver<T, ModelTraits<M>::dofs> {
 public:
  static constexpr Model model = M;
  using traits = ModelTraits<M>;
  using work_type = typename detail::work_precision<T>::type;

  explicit ModelSolver(const Parameters<T>& p, SolverOptions options = {})
      : ModelSolver(p, springs_of(p, options), options) {}

  /// With the springs of `p` already computed (in the work precision), e.g. shared by the
  /// models solved on one base.
  ModelSolver(const Parameters<T>& p, const BaseSprings<work_type>& springs,
              SolverOptions options = {})
      : GyroscopicSolver<T, traits::dofs>(data(p, springs, options), options),
        p_(p),
        springs_(springs) {}

  const Parameters<T>& parameters() const noexcept { return p_; }
  /// The base springs of parameters(), in the work precision.
  const BaseSprings<work_type>& springs() const noexcept { return springs_; }
  /// The model's gyroscopic system in the work precision, from springs().
  GyroscopicSystem<work_type, traits::dofs> system() const {
    return model_system<M>(detail::cast_parameters<work_type>(p_), springs_);
  }

 private:
  static BaseSprings<work_type> springs_of(const Parameters<T>& p, const SolverOptions& o) {
    check(p, o);
    return base_springs(detail::cast_parameters<work_type>(p));
  }
  static void check(const Parameters<T>& p, const SolverOptions& o) {
    p.validate();
    o.validate();
  }
  // Out of the class, so that `extern template` keeps it out of every caller's translation unit.
  static SpectralData<T, traits::dofs> data(const Parameters<T>& p,
                                            const BaseSprings<work_type>& springs,
                                            const SolverOptions& o);

  Parameters<T> p_;
  BaseSprings<work_type> springs_;
};

template <class T, Model M>
SpectralData<T, ModelTraits<M>::dofs> ModelSolver<T, M>::data(
    const Parameters<T>& p, const BaseSprings<work_type>& springs, const SolverOptions& o) {
  check(p, o);
  using W = work_type;
  const Parameters<W> pw = detail::cast_parameters<W>(p);
  const GyroscopicSystem<W, traits::dofs> sys = model_system<M>(pw, springs);
  SpectralData<T, traits::dofs> d;
  if constexpr (M == Model::perpendicular) {
    // the same flexibility formed in double measures the rounding of its formation
    const Matrix6<double> F_double =
        traits::tip_flexibility(detail::cast_parameters<double>(p),
                                detail::cast_springs<double>(springs));
    d = gyroscopic_spectral_data<T, 6, W>(sys.F, sys.mass, sys.a, sys.b, sys.I1, &F_double);
  } else {
    d = gyroscopic_spectral_data<T, traits::dofs, W>(sys.F, sys.mass, sys.a, sys.b, sys.I1);
  }
  d.floor = root_status_floor(springs);
  return d;
}

/// Eigenfrequencies of the perpendicular gyroscope for one parameter set, at any gyricity.
template <class T = double>
using Solver = ModelSolver<T, Model::perpendicular>;
/// Eigenfrequencies of the Ex-CTBC model (six branches, as the two-beam model it replaces).
template <class T = double>
using ExCtbcSolver = ModelSolver<T, Model::ex_ctbc>;
/// Eigenfrequencies of the parallel gyroscope: five branches. At Ω = 0 the two bending planes
/// are identical, so the four bending frequencies come as two double roots (status `multiple`,
/// multiplicity 2); the axial one, √(k_u/m), does not depend on Ω.
template <class T = double>
using ParallelSolver = ModelSolver<T, Model::parallel>;

/// The model's system for another parameter set `q` in the scalar W (computing its springs):
/// what the sensitivities differentiate.
template <class W, class T, Model M, class X>
GyroscopicSystem<W, ModelTraits<M>::dofs> model_system(const ModelSolver<T, M>&,
                                                       const Parameters<X>& q) {
  return model_system<M>(detail::cast_parameters<W>(q));
}

/// Convenience: the six eigenfrequencies of `p` at gyricity Ω [rad/s].
template <class T>
Spectrum<T, 6> eigenfrequencies(const Parameters<T>& p, T gyricity, SolverOptions options = {}) {
  return Solver<T>(p, options).solve(gyricity);
}

// The project's own targets define PERPGYRO_EXTERN_TEMPLATES and link these instantiations,
// compiled once (src/instances): each one costs tens of seconds of compile time at -O3.
#if defined(PERPGYRO_EXTERN_TEMPLATES)
extern template class GyroscopicSolver<double, 6>;
extern template class GyroscopicSolver<double, 5>;
extern template class ModelSolver<double, Model::perpendicular>;
extern template class ModelSolver<double, Model::ex_ctbc>;
extern template class ModelSolver<double, Model::parallel>;
#endif

}  // namespace perpgyro
