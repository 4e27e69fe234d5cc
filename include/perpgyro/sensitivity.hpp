// Parameter sensitivities dω_k/dp of every branch (MODEL.md §5, §6). At a simple root ω of
// the Hermitian P(ω, Ω) = K − ω²M + iωΩG with null vector x, differentiating x*P x = 0 gives
//   dω/dp = −x*(∂P/∂p)x / x*(∂P/∂ω)x,   ∂P/∂ω = −2ωM + iΩG  (never singular at a simple
// root: MODEL.md §6 shows x*(∂P/∂ω)x = −√(b² + 4ac) < 0), ∂P/∂Ω = iωG,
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

#include "critical.hpp"
#include "dual.hpp"

namespace perpgyro {

/// The parameters a branch can be differentiated by.
enum class Sensitivity : int {
  gyricity, H, L, m, I0, I1, a_x, a_z, E_x, E_z, G_x, G_z, R, h, E_p, nu_p, count
};

inline constexpr int sensitivity_count = static_cast<int>(Sensitivity::count);

/// The name used in outputs: "Omega" for the gyricity, else the Parameters member's name.
constexpr const char* to_string(Sensitivity s) noexcept {
  constexpr const char* names[] = {"Omega", "H",   "L",   "m",   "I0",  "I1", "a_x", "a_z",
                                   "E_x",   "E_z", "G_x", "G_z", "R",   "h",  "E_p", "nu_p"};
  const int i = static_cast<int>(s);
  return i >= 0 && i < sensitivity_count ? names[i] : "";
}

inline std::optional<Sensitivity> parse_sensitivity(std::string_view name) noexcept {
  for (int i = 0; i < sensitivity_count; ++i)
    if (name == to_string(static_cast<Sensitivity>(i))) return static_cast<Sensitivity>(i);
  return std::nullopt;
}

/// dω/dp of one root for every parameter p [rad/s per unit of p].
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

  // Defined out of the class, for `extern template` (PERPGYRO_EXTERN_TEMPLATES, roots.hpp).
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
    throw std::invalid_argument(
        "sensitivities are not available on square-plate and rectangular-plate bases");
  // θz carries I1 as torsional inertia while I_z is unset (perpendicular and Ex-CTBC only)
  torsion_follows_I1_ = N == 6 && !p.I_z;
  const MatW Fs = (sys_.F + sys_.F.transpose()) / 2;
  R_ = Eigen::LLT<MatW>(Fs).matrixL();
  using D = detail::Dual<W>;
  using PD = Parameters<D>;
  D PD::*const fields[] = {&PD::H,   &PD::L,   &PD::m,   &PD::I0,  &PD::I1, &PD::a_x,
                           &PD::a_z, &PD::E_x, &PD::E_z, &PD::G_x, &PD::G_z, &PD::R,
                           &PD::h,   &PD::E_p, &PD::nu_p};
  for (int i = 0; i < sensitivity_count; ++i) dF_[i].setZero();
  for (int f = 0; f < 15; ++f) {
    const Sensitivity which = static_cast<Sensitivity>(f + 1);
    if (which == Sensitivity::m || which == Sensitivity::I0 || which == Sensitivity::I1)
      continue;  // inertia only: F does not depend on them
    PD q = detail::cast_parameters<D>(p);
    (q.*fields[f]).d = 1;
    const auto dsys = model_system<D>(solver, q);
    MatW dF;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) dF(i, j) = dsys.F(i, j).d;
    dF_[f + 1] = (dF + dF.transpose()) / 2;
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
  const Eigen::SelfAdjointEigenSolver<MatC> es(Rc.adjoint() * Dm * Rc);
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
    if (which == Sensitivity::m || which == Sensitivity::I0 || which == Sensitivity::I1)
      continue;
    set(which, -std::real(y.dot(dF_[s].template cast<C>() * y)));  // dot conjugates y
  }
  out.status = root.status == Status::ill_conditioned ? Status::ill_conditioned : Status::ok;
  return out;
}

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see roots.hpp
extern template class SensitivitySolver<Solver<double>>;
extern template class SensitivitySolver<ExCtbcSolver<double>>;
extern template class SensitivitySolver<ParallelSolver<double>>;
#endif

}  // namespace perpgyro
