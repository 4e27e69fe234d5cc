// Parameter sensitivities dω_k/dp of the branches of the perpendicular and the parallel
// gyroscope on beams with mass (docs/equations.md §26.12). At a simple root ω of the condensed
// tip pencil P(ω) = D_tip(ω) − ω²M + iωΩG with null vector d, differentiating dᴴP d = 0 gives
//   dω/dp = −dᴴ(∂P/∂p)d / dᴴ(∂P/∂ω)d,   ∂P/∂ω = D_tip′(ω) − 2ωM + iΩG,
// as for the massless models (§20), with the beams' dynamic stiffness in place of K. A beam
// constant p enters through D_tip = Tᵀ K T: at a fixed tip motion the interior is at
// equilibrium, so ∂D_tip/∂p = Tᵀ (∂K/∂p) T, the terms in ∂T cancelling (§26.10); ∂K/∂p and
// K′(ω) are exact, by dual numbers through the members' dynamic stiffness. The junction angle
// turns the Z-beam and the tip frame, whose derivative is a commutator with the generator.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <vector>

#include <perpgyro/analysis/massive_asymptotes.hpp>
#include <perpgyro/analysis/massive_modes.hpp>
#include <perpgyro/analysis/sensitivity.hpp>

namespace perpgyro {

/// Whether dω/dp is available with beams with mass: the gyricity, the junction angle, the
/// spinner's m, I0, I1, every constant of the two beams, densities included, and the plate's
/// (not I_z, which follows I1 when unset).
inline bool has_massive_sensitivity(Sensitivity s) noexcept {
  const ParameterSpec<double>* p = sensitivity_parameter(s);
  return s == Sensitivity::gyricity || (p && p->field);
}

namespace detail {

// ∂D/∂p of a member (local axes) whose constants carry the derivative of p (dual numbers):
// exact; a massless member's is its static element's plus, for its density, −ω² times the
// consistent mass (D = K − ω²M_c + O(ρ²) in the density, §26.2).
template <class W>
Matrix12<W> member_parameter_derivative(const Member<Dual<W>>& m, const Member<W>& unit_density,
                                        W rho_dot, W omega) {
  using D = Dual<W>;
  Matrix12<W> out;
  const Matrix12<D> k = m.rhoA.v > 0 ? member_dynamic_stiffness(m, D(omega))
                                     : frame_element_stiffness(m.section, m.length);
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) out(i, j) = k(i, j).d;
  if (!(m.rhoA.v > 0) && rho_dot != 0)
    out -= rho_dot * omega * omega * member_consistent_mass(unit_density);
  return out;
}

// ∂D_tip/∂α per degree (docs/equations.md §26.12): turning the junction by dα turns the Z-beam
// and the tip frame about y by c dα, c = π/180. So the Z-beam's global dynamic stiffness k
// changes by c(Ĵk − kĴ), and at a fixed tip motion in the tip frame D_tip by that, condensed,
// plus c(D_tip Ĵ − Ĵ D_tip) from the turning frame; Ĵ is ŷ× on every 3-vector block.
template <class W>
Matrix6<W> junction_angle_derivative(const MassiveFrame<W>& f, W omega,
                                     const TipCondensation<W, Model::perpendicular>& tc) {
  const W c = W(3.14159265358979323846264338327950288L) / 180;
  Eigen::Matrix<W, 3, 3> J;
  J << 0, 0, 1, 0, 0, 0, -1, 0, 0;  // J v = ŷ × v
  const Matrix12<W> k =
      element_to_global(member_dynamic_stiffness(f.z_member(), omega), f.layout().R_z);
  Matrix18<W> dK = Matrix18<W>::Zero();
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      const Eigen::Matrix<W, 3, 3> kb = k.template block<3, 3>(3 * a, 3 * b);
      dK.template block<3, 3>(6 + 3 * a, 6 + 3 * b) = c * (J * kb - kb * J);
    }
  Matrix6<W> out = tc.reduce(dK);
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      const Eigen::Matrix<W, 3, 3> Db = tc.D.template block<3, 3>(3 * a, 3 * b);
      out.template block<3, 3>(3 * a, 3 * b) += c * (Db * J - J * Db);
    }
  return (out + out.transpose()) / 2;
}

}  // namespace detail

namespace detail {

// dω/dp of a simple root of model M's frame (the public massive_sensitivity below). The mode d
// lives on the model's DOFs; on the frame's six tip DOFs it is d6, 0 on the parallel model's
// twist (§26.11), so the condensed 6×6 derivatives serve both models.
template <Model M, class T>
RootSensitivity<T> model_sensitivity(const MassiveSolver<T>& solver, T omega, T gyricity,
                                     Status root_status, RootSensitivity<T> out) {
  using W = typename MassiveSolver<T>::work_type;
  using C = std::complex<W>;
  using Tr = ModelTraits<M>;
  constexpr int N = Tr::dofs;
  const MassiveFrame<W>& f = solver.frame();
  const Parameters<W>& p = f.parameters();
  const TipMode<T, N> mode = massive_model_tip_mode<M>(solver, omega, gyricity, 1, root_status);
  if (!usable(mode.status)) {
    out.status = mode.status;
    return out;
  }
  Eigen::Matrix<C, 6, 1> d = Eigen::Matrix<C, 6, 1>::Zero();
  for (int i = 0; i < N; ++i) d(Tr::tip_index[i]) = static_cast<C>(mode.tip(i));
  const W w = W(omega), g = W(gyricity);
  const TipCondensation<W, M> tc = condense_tip<M>(f, model_assembled<M>(f, w));
  const auto quad = [&](const Matrix6<W>& X) { return std::real(d.dot(X.template cast<C>() * d)); };
  const auto norm2 = [&](int i) { return std::norm(d(Tr::tip_index[i])); };  // model DOF i
  const Eigen::Matrix<W, N, 1> mass = Tr::mass(p);
  // dᴴ(iG)d with G(a, b) = I1 = −G(b, a)
  const W dGd = -2 * p.I1 *
                std::imag(std::conj(d(Tr::tip_index[Tr::gyro_a])) * d(Tr::tip_index[Tr::gyro_b]));
  W den = quad(tc.reduce(assemble_members<M>(f, member_stiffness_derivative(f.x_member(), w),
                                             member_stiffness_derivative(f.z_member(), w)))) +
          g * dGd;
  for (int i = 0; i < N; ++i) den -= 2 * w * mass(i) * norm2(i);
  if (!(den != 0) || !std::isfinite(static_cast<double>(den))) return out;
  auto set = [&](Sensitivity s, W numerator) {
    out.d[static_cast<int>(s)] = static_cast<T>(-numerator / den);
  };
  set(Sensitivity::gyricity, w * dGd);
  set(Sensitivity::m, -w * w * (norm2(0) + norm2(1) + norm2(2)));  // u, v, w in both models
  set(Sensitivity::I0, -w * w * (norm2(Tr::gyro_a) + norm2(Tr::gyro_b)));
  // the perpendicular tip's twist carries I1 while I_z is unset; the parallel one has none
  W dI1 = w * g * dGd / p.I1;
  if constexpr (Tr::has_z_beam)
    if (!p.I_z) dI1 -= w * w * norm2(dof::theta_z);
  set(Sensitivity::I1, dI1);
  // the beams' and the base's constants: ∂K/∂p on the frame's DOFs (the members and the base
  // springs, run on dual numbers), condensed; the parallel model has no Z-beam and no
  // junction, so theirs are 0, as for the massless parallel model (§26.12)
  using D = Dual<W>;
  const bool springs = !std::all_of(f.layout().held, f.layout().held + 6, [](bool h) { return h; });
  for (int i = 1; i < sensitivity_count; ++i) {
    const Sensitivity which = static_cast<Sensitivity>(i);
    if (!has_massive_sensitivity(which) || which == Sensitivity::m || which == Sensitivity::I0 ||
        which == Sensitivity::I1)
      continue;
    if (which == Sensitivity::junction_angle) {
      if constexpr (Tr::has_z_beam)
        set(which, quad(junction_angle_derivative(f, w, tc)));
      else
        set(which, W(0));
      continue;
    }
    Parameters<D> q = cast_parameters<D>(p);
    (q.*parameter_row<D>(i - 1).field).d = 1;
    const Matrix12<W> dx = member_parameter_derivative(
        circular_member(q.a_x, q.E_x, q.G_x, q.rho_x, q.H),
        circular_member(p.a_x, p.E_x, p.G_x, W(1), p.H), q.rho_x.d, w);
    Matrix12<W> dz = Matrix12<W>::Zero();
    if constexpr (Tr::has_z_beam)
      dz = member_parameter_derivative(circular_member(q.a_z, q.E_z, q.G_z, q.rho_z, q.L),
                                       circular_member(p.a_z, p.E_z, p.G_z, W(1), p.L),
                                       q.rho_z.d, w);
    FrameMatrix<W, M> dK = assemble_members<M>(f, dx, dz);
    if (springs) {
      const BaseSprings<D> sd = base_springs(q);
      dK(dof::u, dof::u) += sd.k_axial.d;
      dK(dof::theta_y, dof::theta_y) += sd.k_tilt_y.d;
      dK(dof::theta_z, dof::theta_z) += sd.k_tilt_z.d;
    }
    set(which, quad(tc.reduce(dK)));
  }
  out.status = root_status == Status::ill_conditioned ? Status::ill_conditioned : Status::ok;
  return out;
}

}  // namespace detail

/// dω/dp of root k of `spectrum` (from `solver`, the perpendicular or the parallel model), per
/// SI unit of p, for every p with has_massive_sensitivity (0 for the parallel model's absent
/// Z-beam and junction); NaN elsewhere and where the root is not usable. Status `multiple` for
/// a root that is not simple (no derivative exists).
template <class T>
RootSensitivity<T> massive_sensitivity(const MassiveSolver<T>& solver, T omega, T gyricity,
                                       Status root_status = Status::ok, int multiplicity = 1) {
  RootSensitivity<T> out;
  out.d.fill(std::numeric_limits<T>::quiet_NaN());
  if (!usable(root_status) || !(omega > 0)) return out;
  if (multiplicity > 1 || root_status == Status::multiple) {
    out.status = Status::multiple;
    return out;
  }
  if (solver.frame().model() == Model::parallel)
    return detail::model_sensitivity<Model::parallel>(solver, omega, gyricity, root_status, out);
  return detail::model_sensitivity<Model::perpendicular>(solver, omega, gyricity, root_status,
                                                         out);
}

/// dω_k/dΩ of every root of `s` (NaN where a root is not usable or not simple): what the gap
/// minima of analysis/crossings.hpp take from a sweep with mass (docs/equations.md §26.12).
template <class T>
std::vector<T> branch_slopes(const MassiveBranches<T>& solver, const MassiveSpectrum<T>& s) {
  std::vector<T> out(s.roots.size(), std::numeric_limits<T>::quiet_NaN());
  for (std::size_t k = 0; k < s.roots.size(); ++k) {
    const Root<T>& r = s.roots[k];
    const RootSensitivity<T> d =
        massive_sensitivity(solver.solver(), r.omega, s.gyricity, r.status, r.multiplicity);
    if (usable(d.status)) out[k] = d[Sensitivity::gyricity];
  }
  return out;
}

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
extern template RootSensitivity<double> massive_sensitivity(const MassiveSolver<double>&, double,
                                                            double, Status, int);
extern template std::vector<double> branch_slopes(const MassiveBranches<double>&,
                                                  const MassiveSpectrum<double>&);
#endif

}  // namespace perpgyro
