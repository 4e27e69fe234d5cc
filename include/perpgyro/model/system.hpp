// The one description of each model: its degrees of freedom, its stiffness at the tip (from
// the base, the beams and the junction), its mass and gyroscopic matrices (docs/equations.md
// §10, §13, §14). The solvers, the sweeps, modes, critical speeds, asymptotes and sensitivities
// all take the model through `ModelTraits` and `model_system`; a new model is one more
// specialisation here and one more entry in `Model`.
#pragma once

#include <array>
#include <optional>
#include <type_traits>
#include <string_view>

#include <Eigen/Core>

#include <perpgyro/model/angle.hpp>
#include <perpgyro/model/base.hpp>
#include <perpgyro/model/ex_ctbc.hpp>
#include <perpgyro/model/parallel.hpp>
#include <perpgyro/model/q_matrix.hpp>
#include <perpgyro/model/spinner.hpp>
#include <perpgyro/solve/linalg.hpp>

namespace perpgyro {

/// The models of this library.
enum class Model {
  perpendicular,  ///< two beams and the spinner at the Z-beam's tip (the paper's Q)
  ex_ctbc,        ///< the X-beam alone with the extended chiral-torsional tip conditions
  parallel        ///< the X-beam alone with the spinner on its top, spin axis along it
};

inline constexpr std::array<Model, 3> all_models = {Model::perpendicular, Model::ex_ctbc,
                                                    Model::parallel};

/// Where a model's spin axis and orbit plane sit among its tip DOFs: the orbit (a1, a2) turns
/// about the spin axis when Im(a1 ā2) > 0, and the axis' tilt is (t1, sign·t2).
struct OrbitPlane {
  int a1, a2;   ///< translations normal to the spin axis
  int t1, t2;   ///< rotations giving the spin axis' tilt
  int t2_sign;  ///< +1 or −1
};

/// A gyroscopic system K − ω²M + iωΩG through its flexibility F = K⁻¹ (symmetric positive
/// definite), the diagonal of M, and the pair (a, b) with G(a, b) = I1 = −G(b, a).
template <class W, int N>
struct GyroscopicSystem {
  Eigen::Matrix<W, N, N> F;
  Eigen::Matrix<W, N, 1> mass;
  int a = 0, b = 1;
  W I1 = 0;
};

template <Model M>
struct ModelTraits;

/// The paper's model. Its tip flexibility is the closed form of docs/equations.md §23.2 at every
/// junction angle: at the right angle it equals F = A B⁻¹ of Q (§10.2), at a fraction of the
/// LU's cost; its stiffness at the right angle is Q's B A⁻¹. Tip DOFs in the tip frame.
template <>
struct ModelTraits<Model::perpendicular> {
  static constexpr int dofs = 6;
  static constexpr const char* name = "perpendicular";
  static constexpr const char* title = "Perpendicular gyroscope";
  static constexpr std::array<const char*, 6> dof_names = {"u",       "v",       "w",
                                                           "theta_x", "theta_y", "theta_z"};
  static constexpr int gyro_a = dof::theta_x, gyro_b = dof::theta_y;
  static constexpr OrbitPlane orbit = {dof::u, dof::v, dof::theta_y, dof::theta_x, -1};
  static constexpr bool has_z_beam = true;
  /// Where each tip DOF sits among the six of the frame's last node (the beams with mass).
  static constexpr std::array<int, 6> tip_index = {0, 1, 2, 3, 4, 5};

  template <class W>
  static Eigen::Matrix<W, 6, 6> tip_flexibility(const Parameters<W>& p, const BaseSprings<W>& s) {
    return angled_tip_flexibility(p, s);
  }
  template <class W>
  static Eigen::Matrix<W, 6, 6> tip_stiffness(const Parameters<W>& p, const BaseSprings<W>& s) {
    if (right_angle(p)) return assemble_q(p, s).tip_stiffness();
    return linalg::inverse(tip_flexibility(p, s));
  }
  template <class W>
  static Eigen::Matrix<W, 6, 1> mass(const Parameters<W>& p) {
    return spinner_mass(p);
  }
};

/// The Ex-CTBC model: F = A B⁻¹ of its own Q_ex (docs/equations.md §13).
template <>
struct ModelTraits<Model::ex_ctbc> {
  static constexpr int dofs = 6;
  static constexpr const char* name = "ex-ctbc";
  static constexpr const char* title = "Ex-CTBC model";
  static constexpr std::array<const char*, 6> dof_names = ModelTraits<Model::perpendicular>::dof_names;
  static constexpr int gyro_a = dof::theta_x, gyro_b = dof::theta_y;
  static constexpr OrbitPlane orbit = ModelTraits<Model::perpendicular>::orbit;
  static constexpr bool has_z_beam = true;
  static constexpr std::array<int, 6> tip_index = ModelTraits<Model::perpendicular>::tip_index;

  template <class W>
  static Eigen::Matrix<W, 6, 6> tip_flexibility(const Parameters<W>& p, const BaseSprings<W>& s) {
    return assemble_ex_ctbc(p, s).tip_flexibility();
  }
  template <class W>
  static Eigen::Matrix<W, 6, 6> tip_stiffness(const Parameters<W>& p, const BaseSprings<W>& s) {
    return assemble_ex_ctbc(p, s).tip_stiffness();
  }
  template <class W>
  static Eigen::Matrix<W, 6, 1> mass(const Parameters<W>& p) {
    return spinner_mass(p);
  }
};

/// The parallel gyroscope: the X-beam's junction flexibility without the twist, rows P1–P5
/// (docs/equations.md §14). The spin axis is +x, so the orbit is (v, w) and the tilt (θz, −θy).
template <>
struct ModelTraits<Model::parallel> {
  static constexpr int dofs = 5;
  static constexpr const char* name = "parallel";
  static constexpr const char* title = "Parallel gyroscope";
  static constexpr std::array<const char*, 5> dof_names = {"u", "v", "w", "theta_y", "theta_z"};
  static constexpr int gyro_a = parallel_dof::theta_y, gyro_b = parallel_dof::theta_z;
  static constexpr OrbitPlane orbit = {parallel_dof::v, parallel_dof::w, parallel_dof::theta_z,
                                       parallel_dof::theta_y, -1};
  static constexpr bool has_z_beam = false;
  static constexpr std::array<int, 5> tip_index = parallel_dof::junction_index;

  template <class W>
  static Eigen::Matrix<W, 5, 5> tip_flexibility(const Parameters<W>& p, const BaseSprings<W>& s) {
    return parallel_flexibility(p, s);
  }
  template <class W>
  static Eigen::Matrix<W, 5, 5> tip_stiffness(const Parameters<W>& p, const BaseSprings<W>& s) {
    return linalg::inverse(parallel_flexibility(p, s));
  }
  template <class W>
  static Eigen::Matrix<W, 5, 1> mass(const Parameters<W>& p) {
    return parallel_mass(p);
  }
};

constexpr const char* to_string(Model m) noexcept {
  switch (m) {
    case Model::perpendicular: return ModelTraits<Model::perpendicular>::name;
    case Model::ex_ctbc: return ModelTraits<Model::ex_ctbc>::name;
    case Model::parallel: return ModelTraits<Model::parallel>::name;
  }
  return "";
}

/// Parses a model's name ("perpendicular", "ex-ctbc", "parallel"); empty on anything else.
inline std::optional<Model> parse_model(std::string_view s) noexcept {
  for (Model m : all_models)
    if (s == to_string(m)) return m;
  return std::nullopt;
}

/// Calls `f(std::integral_constant<Model, m>{})`: the one dispatch from a run-time Model to
/// the compile-time description.
template <class F>
decltype(auto) visit_model(Model m, F&& f) {
  switch (m) {
    case Model::ex_ctbc: return f(std::integral_constant<Model, Model::ex_ctbc>{});
    case Model::parallel: return f(std::integral_constant<Model, Model::parallel>{});
    case Model::perpendicular: break;
  }
  return f(std::integral_constant<Model, Model::perpendicular>{});
}

/// Model M's gyroscopic system for `p` with its base springs `s` already computed (a plate
/// solve is not repeated), in the scalar of `p`. ParameterError for beams with mass: these
/// models' beams are massless (MassiveSolver solves the others).
template <Model M, class W>
GyroscopicSystem<W, ModelTraits<M>::dofs> model_system(const Parameters<W>& p,
                                                       const BaseSprings<W>& s) {
  using Tr = ModelTraits<M>;
  detail::require_massless(p);
  return {Tr::tip_flexibility(p, s), Tr::mass(p), Tr::gyro_a, Tr::gyro_b, p.I1};
}

/// The same, computing the springs: for scalars in which the springs themselves are wanted
/// (the sensitivities' dual numbers).
template <Model M, class W>
GyroscopicSystem<W, ModelTraits<M>::dofs> model_system(const Parameters<W>& p) {
  return model_system<M>(p, base_springs(p));
}

}  // namespace perpgyro
