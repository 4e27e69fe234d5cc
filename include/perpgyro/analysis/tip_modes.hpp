// Mode shapes of the models solved on a tip-level pencil alone, the Ex-CTBC model
// (docs/equations.md §13) and the parallel gyroscope (docs/equations.md §14): the null vector of
// P(ω) = K − ω²M + iωΩG (docs/equations.md §12.1) at an eigenfrequency, with the orbit and whirl
// conventions of modes.hpp. Neither model has a junction Q of its own here, so there are no beam
// fields, only the tip's motion.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <perpgyro/analysis/modes.hpp>
#include <perpgyro/model/system.hpp>
#include <perpgyro/solve/linalg.hpp>
#include <perpgyro/solve/model_solver.hpp>

namespace perpgyro {

/// One mode of a tip-level pencil: amplitudes of the tip DOFs, scaled so that the largest is
/// real and 1, with the same orbit and whirl conventions as Mode.
template <class T, int N>
struct TipMode {
  int branch = 0;
  T omega = std::numeric_limits<T>::quiet_NaN();  ///< [rad/s]
  T gyricity = 0;                                 ///< Ω [rad/s]
  Status status = Status::failed;
  /// ‖P x‖ / (‖P‖₂ ‖x‖)
  T residual = std::numeric_limits<T>::quiet_NaN();
  /// as Mode::separation, on the mass-scaled P
  T separation = std::numeric_limits<T>::quiet_NaN();
  Eigen::Matrix<std::complex<T>, N, 1> tip;
  Orbit<T> tip_orbit, axis_orbit;
  Whirl whirl = Whirl::undetermined;  ///< of the tip orbit
  Whirl axis_whirl = Whirl::undetermined;
};

/// Modes as null vectors of P(ω) = K − ω²M + iωΩG, G(a, b) = I1 = −G(b, a), for any N-DOF
/// tip: the mass-scaled P is Hermitian for real ω, and its eigenvector of smallest |λ| is the
/// mode. `mode` is const and may be called from many threads.
template <class T, int N>
class TipModes {
 public:
  using Matrix = Eigen::Matrix<T, N, N>;
  using CMatrix = Eigen::Matrix<std::complex<T>, N, N>;
  using Vector = Eigen::Matrix<T, N, 1>;
  static constexpr int branches = N;
  static constexpr T close_threshold = ModeShapes<T>::close_threshold;

  /// K: tip stiffness; mass: diagonal of M (each > 0); a, b: the gyroscopic pair; plane: the
  /// orbit's DOFs. Throws ParameterError on an index outside 0..N−1 or a bad mass.
  TipModes(const Matrix& K, const Vector& mass, int a, int b, T I1, OrbitPlane plane);

  const Matrix& stiffness() const noexcept { return K_; }

  /// P(ω, Ω), Hermitian for real ω.
  CMatrix pencil(T omega, T gyricity) const;

  /// The mode at eigenfrequency ω [rad/s] of gyricity Ω; as ModeShapes::mode, a root that is
  /// not usable or multiple gives no vector.
  TipMode<T, N> mode(T omega, T gyricity, int branch = 0, Status root_status = Status::ok) const;

  /// An orbit smaller than this, relative to the whole mode (mass-weighted), is rounding noise.
  static constexpr T noise_floor() { return T(1e-10); }

  std::array<TipMode<T, N>, N> modes(const Spectrum<T, N>& s) const;

 private:
  Matrix K_;
  Vector mass_;
  int a_, b_;
  T I1_;
  OrbitPlane plane_;
  Vector scale_;  // M^-½
};

// Out of the class, so that `extern template` (PERPGYRO_EXTERN_TEMPLATES) keeps them out of
// every caller's translation unit.
template <class T, int N>
TipModes<T, N>::TipModes(const Matrix& K, const Vector& mass, int a, int b, T I1,
                       OrbitPlane plane)
    : K_(K), mass_(mass), a_(a), b_(b), I1_(I1), plane_(plane),
      scale_(mass.cwiseSqrt().cwiseInverse()) {
  for (int i : {a, b, plane.a1, plane.a2, plane.t1, plane.t2})
    if (i < 0 || i >= N) throw ParameterError("plane", "TipModes: DOF index must be in [0, N)");
  if (a == b) throw ParameterError("b", "TipModes: the gyroscopic pair needs two DOFs");
  if (!(mass.minCoeff() > 0) || !std::isfinite(static_cast<double>(mass.maxCoeff())))
    throw ParameterError("mass", "TipModes: every mass must be finite and > 0");
}

template <class T, int N>
typename TipModes<T, N>::CMatrix TipModes<T, N>::pencil(T omega, T gyricity) const {
  CMatrix P = K_.template cast<std::complex<T>>();
  for (int i = 0; i < N; ++i) P(i, i) -= omega * omega * mass_(i);
  const std::complex<T> g(0, omega * gyricity * I1_);
  P(a_, b_) += g;
  P(b_, a_) -= g;
  return P;
}

template <class T, int N>
TipMode<T, N> TipModes<T, N>::mode(T omega, T gyricity, int branch, Status root_status) const {
  using Cx = std::complex<T>;
  TipMode<T, N> m;
  m.branch = branch;
  m.omega = omega;
  m.gyricity = gyricity;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  m.tip.setConstant(Cx(nan, nan));
  m.status = root_status;  // the root's, as a sweep writes it (see ModeShapes::mode)
  if (!usable(root_status) || root_status == Status::multiple) return m;
  if (!std::isfinite(static_cast<double>(omega)) ||
      !std::isfinite(static_cast<double>(gyricity))) {
    m.status = Status::failed;
    return m;
  }
  const CMatrix P = pencil(omega, gyricity);
  const detail::PencilNullVector<T, N> null = detail::pencil_null_vector(P, scale_);
  m.separation = null.separation;
  Eigen::Matrix<Cx, N, 1> x = null.x;
  int k = 0;
  x.cwiseAbs().maxCoeff(&k);
  x /= x(k);
  x(k) = Cx(1);
  m.tip = x;
  m.residual = (P * x).norm() / (null.norm * x.norm());
  // An orbit of rounding noise (the parallel gyroscope's axial mode has v = w = 0 exactly)
  // is no orbit: flat, rather than a sense picked by the noise.
  const T energy = (mass_.cwiseSqrt().template cast<Cx>().asDiagonal() * x).norm();
  auto planar = [&](int i, int j, T sign) {
    Orbit<T> o = orbit(x(i), sign * x(j));
    if (!(o.major * std::sqrt(std::max(mass_(i), mass_(j))) > noise_floor() * energy))
      o = Orbit<T>{o.major, T(0), T(0), 0};
    return o;
  };
  m.tip_orbit = planar(plane_.a1, plane_.a2, T(1));
  m.axis_orbit = planar(plane_.t1, plane_.t2, T(plane_.t2_sign));
  m.whirl = whirl_of(m.tip_orbit, gyricity);
  m.axis_whirl = whirl_of(m.axis_orbit, gyricity);
  return m;
}

template <class T, int N>
std::array<TipMode<T, N>, N> TipModes<T, N>::modes(const Spectrum<T, N>& s) const {
  std::array<TipMode<T, N>, N> out;
  for (int k = 0; k < N; ++k)
    out[k] = mode(s.roots[k].omega, s.gyricity, k + 1, s.roots[k].status);
  return out;
}

/// The tip modes of model M for `p`, whose base springs `s` (in the work precision) are
/// already computed: K is the model's tip stiffness (model/system.hpp), formed in extended
/// precision. Expects validated parameters.
template <Model M, class T>
TipModes<T, ModelTraits<M>::dofs> model_tip_modes(
    const Parameters<T>& p, const BaseSprings<typename detail::work_precision<T>::type>& s) {
  using W = typename detail::work_precision<T>::type;
  using Tr = ModelTraits<M>;
  const auto K = Tr::tip_stiffness(detail::cast_parameters<W>(p), s);
  return TipModes<T, Tr::dofs>(K.template cast<T>(), Tr::mass(p), Tr::gyro_a, Tr::gyro_b, p.I1,
                               Tr::orbit);
}

/// The tip modes of a solver's model, from the solver's springs.
template <class T, Model M>
TipModes<T, ModelTraits<M>::dofs> tip_modes(const ModelSolver<T, M>& solver) {
  return model_tip_modes<M>(solver.parameters(), solver.springs());
}

/// The Ex-CTBC model's modes. Tip DOFs [u, v, w, θx, θy, θz] at the spinner; spin axis +z.
template <class T>
TipModes<T, 6> ex_ctbc_tip_modes(const Parameters<T>& p) {
  using W = typename detail::work_precision<T>::type;
  p.validate();
  return model_tip_modes<Model::ex_ctbc>(p, base_springs(detail::cast_parameters<W>(p)));
}

/// The parallel gyroscope's modes. Tip DOFs [u, v, w, θy, θz]; the spin axis is +x (the
/// beam), so the orbit is (v, w) and the axis' tilt (v′, w′) = (θz, −θy).
template <class T>
TipModes<T, 5> parallel_tip_modes(const Parameters<T>& p) {
  using W = typename detail::work_precision<T>::type;
  p.validate();
  return model_tip_modes<Model::parallel>(p, base_springs(detail::cast_parameters<W>(p)));
}

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
extern template class TipModes<double, 6>;
extern template class TipModes<double, 5>;
extern template TipModes<double, 6> model_tip_modes<Model::perpendicular, double>(
    const Parameters<double>&, const BaseSprings<long double>&);
extern template TipModes<double, 6> model_tip_modes<Model::ex_ctbc, double>(
    const Parameters<double>&, const BaseSprings<long double>&);
extern template TipModes<double, 5> model_tip_modes<Model::parallel, double>(
    const Parameters<double>&, const BaseSprings<long double>&);
#endif

}  // namespace perpgyro
