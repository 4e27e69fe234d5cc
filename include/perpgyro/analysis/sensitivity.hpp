// Parameter sensitivities dω_k/dp of every branch (docs/equations.md §20). At a simple root ω of
// the Hermitian P(ω, Ω) = K − ω²M + iωΩG with null vector x, differentiating x*P x = 0 gives
//   dω/dp = −x*(∂P/∂p)x / x*(∂P/∂ω)x,   ∂P/∂ω = −2ωM + iΩG  (never singular at a simple
// root: docs/equations.md §12.3 shows x*(∂P/∂ω)x = −√(b² + 4ac) < 0), ∂P/∂Ω = iωG,
// ∂P/∂m, ∂P/∂I0 from M, ∂P/∂I1 from G (and from M's torsional entry while I_z follows I1).
// The beams and the plate enter through K only; with K = F⁻¹, x*(∂K/∂p)x = −y*(∂F/∂p)y where
// y = Kx = (ω²M − iωΩG)x, so neither K nor its rounding is needed. ∂F/∂p is exact: the
// templated assembly of F is run on dual numbers (dual.hpp), once per parameter set.
// The null vector is taken from the Hermitian R*DR (F = RR*, D = ω²M − iωΩG), whose eigenvalue
// 1 belongs to x = Rz.
#pragma once

#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string_view>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <perpgyro/analysis/critical.hpp>
#include <perpgyro/analysis/dual.hpp>
#include <perpgyro/solve/linalg.hpp>

namespace perpgyro {

/// What a branch can be differentiated by: the gyricity (0), then each row i of
/// parameter_table as i + 1. The named values are conveniences, placed by the table; a
/// parameter added to the table is differentiated without a change here.
enum class Sensitivity : int {
  gyricity = 0,
  H = 1 + parameter_index("H"),
  L = 1 + parameter_index("L"),
  junction_angle = 1 + parameter_index("junction_angle"),  ///< per degree
  m = 1 + parameter_index("m"),
  I0 = 1 + parameter_index("I0"),
  I1 = 1 + parameter_index("I1"),
  a_x = 1 + parameter_index("a_x"),
  a_z = 1 + parameter_index("a_z"),
  E_x = 1 + parameter_index("E_x"),
  E_z = 1 + parameter_index("E_z"),
  G_x = 1 + parameter_index("G_x"),
  G_z = 1 + parameter_index("G_z"),
  R = 1 + parameter_index("R"),
  h = 1 + parameter_index("h"),
  E_p = 1 + parameter_index("E_p"),
  nu_p = 1 + parameter_index("nu_p"),
};
inline constexpr int sensitivity_count = 1 + parameter_count;

/// The table's row of a sensitivity, nullptr for the gyricity.
inline const ParameterSpec<double>* sensitivity_parameter(Sensitivity s) noexcept {
  const int i = static_cast<int>(s);
  return i >= 1 && i < sensitivity_count ? &parameter_row<double>(i - 1) : nullptr;
}

/// Whether dω/dp is available: the gyricity and every parameter with a value of its own
/// (an optional one such as I_z follows another and is not differentiated), except the beam
/// densities, which the massless models have no term for.
inline bool has_sensitivity(Sensitivity s) noexcept {
  const ParameterSpec<double>* p = sensitivity_parameter(s);
  return s == Sensitivity::gyricity || (p && p->field && !p->beam_mass);
}

/// Whether s is a constant of model m. The parallel gyroscope has no Z-beam and no junction
/// (docs/equations.md §14, §26.11): L, the junction angle and the Z-beam's constants, its
/// density among them, do not enter it (their derivatives are 0), so a user interface refuses
/// them there rather than report zeros for parameters the model does not have.
inline bool in_model(Sensitivity s, Model m) noexcept {
  const ParameterSpec<double>* p = sensitivity_parameter(s);
  if (m != Model::parallel || !p) return true;
  using Pd = Parameters<double>;
  for (double Pd::*z : {&Pd::L, &Pd::junction_angle, &Pd::a_z, &Pd::E_z, &Pd::G_z, &Pd::rho_z})
    if (p->field == z) return false;
  return true;
}

/// The library's name: "Omega" for the gyricity, else the Parameters member's name ("h"). A
/// user interface names it by the table's option instead (sensitivity_parameter(s)->option).
inline const char* to_string(Sensitivity s) noexcept {
  const ParameterSpec<double>* p = sensitivity_parameter(s);
  return s == Sensitivity::gyricity ? "Omega" : p ? p->member : "";
}

/// The sensitivity named by to_string, if any.
inline std::optional<Sensitivity> parse_sensitivity(std::string_view name) noexcept {
  for (int i = 0; i < sensitivity_count; ++i) {
    const auto s = static_cast<Sensitivity>(i);
    if (has_sensitivity(s) && name == to_string(s)) return s;
  }
  return std::nullopt;
}

/// dω/dp of one root for every parameter p [rad/s per unit of p, as parameter_table states it:
/// per degree for the junction angle].
template <class T>
struct RootSensitivity {
  std::array<T, sensitivity_count> d;  ///< indexed by Sensitivity; NaN unless status usable
  Status status = Status::failed;  ///< multiple: the root is not simple, no derivative exists

  T operator[](Sensitivity s) const { return d[static_cast<int>(s)]; }
};

/// The sensitivities of one model's branches. Construction does the Ω-independent work (∂F/∂p
/// for every stiffness parameter); `at` is const and allocation-free.
template <class SolverT>
class SensitivitySolver {
 public:
  using T = typename SolverT::real_type;
  static constexpr int N = SolverT::branches;
  using W = typename detail::work_precision<T>::type;
  using MatW = Eigen::Matrix<W, N, N>;

  // Defined out of the class, for `extern template` (PERPGYRO_EXTERN_TEMPLATES, solve/model_solver.hpp).
  explicit SensitivitySolver(const SolverT& solver);

  /// dω/dp of root k (0-based) of `spectrum` (the model's solver's result at its Ω).
  RootSensitivity<T> at(const Spectrum<T, N>& spectrum, int k) const noexcept;

  /// All branches of `spectrum`.
  std::array<RootSensitivity<T>, N> at(const Spectrum<T, N>& spectrum) const noexcept {
    std::array<RootSensitivity<T>, N> out;
    for (int k = 0; k < N; ++k) out[k] = at(spectrum, k);
    return out;
  }

 private:
  GyroscopicSystem<W, N> sys_;
  bool torsion_follows_I1_;
  MatW R_;
  std::array<MatW, sensitivity_count> dF_;
};

template <class SolverT>
SensitivitySolver<SolverT>::SensitivitySolver(const SolverT& solver)
    : sys_(model_system(solver)), torsion_follows_I1_(false) {
  const Parameters<T>& p = solver.parameters();
  if (is_polygon_plate(p.base))
    throw ParameterError("base", 
        "sensitivities are not available on square-plate and rectangular-plate bases");
  // θz carries I1 as torsional inertia while I_z is unset (perpendicular and Ex-CTBC only)
  torsion_follows_I1_ = N == 6 && !p.I_z;
  const MatW Fs = (sys_.F + sys_.F.transpose()) / 2;
  R_ = linalg::cholesky(Fs).matrixL();
  using D = detail::Dual<W>;
  for (int i = 0; i < sensitivity_count; ++i) dF_[i].setZero();
  for (int i = 1; i < sensitivity_count; ++i) {
    const Sensitivity which = static_cast<Sensitivity>(i);
    if (!has_sensitivity(which) || which == Sensitivity::m || which == Sensitivity::I0 ||
        which == Sensitivity::I1)
      continue;  // inertia only: F does not depend on them
    Parameters<D> q = detail::cast_parameters<D>(p);
    (q.*parameter_row<D>(i - 1).field).d = 1;
    const auto dsys = model_system<D>(solver, q);
    MatW dF;
    for (int r = 0; r < N; ++r)
      for (int c = 0; c < N; ++c) dF(r, c) = dsys.F(r, c).d;
    dF_[i] = (dF + dF.transpose()) / 2;
  }
}

template <class SolverT>
RootSensitivity<typename SolverT::real_type> SensitivitySolver<SolverT>::at(
    const Spectrum<T, N>& spectrum, int k) const noexcept {
  using C = std::complex<W>;
  using MatC = Eigen::Matrix<C, N, N>;
  using VecC = Eigen::Matrix<C, N, 1>;
  RootSensitivity<T> out;
  out.d.fill(std::numeric_limits<T>::quiet_NaN());
  const Root<T>& root = spectrum.roots[k];
  if (!usable(root.status)) return out;
  if (root.multiplicity > 1 || root.status == Status::multiple) {
    out.status = Status::multiple;
    return out;
  }
  const W w = root.omega, g = spectrum.gyricity;
  // D = ω²M − iωΩG; Hermitian
  MatC Dm = MatC::Zero();
  for (int i = 0; i < N; ++i) Dm(i, i) = w * w * sys_.mass(i);
  Dm(sys_.a, sys_.b) = C(0, -w * g * sys_.I1);
  Dm(sys_.b, sys_.a) = C(0, w * g * sys_.I1);
  const MatC Rc = R_.template cast<C>();
  const auto es = linalg::self_adjoint<MatC>(Rc.adjoint() * Dm * Rc);
  int near = 0;
  for (int i = 1; i < N; ++i)
    if (std::abs(es.eigenvalues()(i) - 1) < std::abs(es.eigenvalues()(near) - 1)) near = i;
  // a second eigenvalue at 1 (to the accuracy of the root) means a double root
  for (int i = 0; i < N; ++i)
    if (i != near && std::abs(es.eigenvalues()(i) - 1) < W(1e-9)) {
      out.status = Status::multiple;
      return out;
    }
  const VecC x = Rc * es.eigenvectors().col(near);
  const VecC y = Dm * x;
  auto quad = [&](int i) { return std::norm(x(i)); };
  // x*(iG)x with G(a, b) = I1 = −G(b, a): i I1 (x̄_a x_b − x̄_b x_a) = −2 I1 Im(x̄_a x_b)
  const W xGx = -2 * sys_.I1 * std::imag(std::conj(x(sys_.a)) * x(sys_.b));
  W den = g * xGx;  // x*(−2ωM + iΩG)x
  for (int i = 0; i < N; ++i) den -= 2 * w * sys_.mass(i) * quad(i);
  if (!(den < 0)) return out;  // failed: not a simple root of a Hermitian P
  auto set = [&](Sensitivity s, W numerator) {
    out.d[static_cast<int>(s)] = static_cast<T>(-numerator / den);
  };
  set(Sensitivity::gyricity, w * xGx);
  set(Sensitivity::m, -w * w * (quad(0) + quad(1) + quad(2)));
  set(Sensitivity::I0, -w * w * (quad(sys_.a) + quad(sys_.b)));
  W dI1 = w * g * xGx / sys_.I1;
  if constexpr (N == 6)
    if (torsion_follows_I1_) dI1 -= w * w * quad(dof::theta_z);
  set(Sensitivity::I1, dI1);
  for (int s = 1; s < sensitivity_count; ++s) {
    const Sensitivity which = static_cast<Sensitivity>(s);
    if (!has_sensitivity(which) || which == Sensitivity::m || which == Sensitivity::I0 ||
        which == Sensitivity::I1)
      continue;
    set(which, -std::real(y.dot(dF_[s].template cast<C>() * y)));  // dot conjugates y
  }
  out.status = root.status == Status::ill_conditioned ? Status::ill_conditioned : Status::ok;
  return out;
}

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
extern template class SensitivitySolver<Solver<double>>;
extern template class SensitivitySolver<ExCtbcSolver<double>>;
extern template class SensitivitySolver<ParallelSolver<double>>;
#endif

}  // namespace perpgyro
