// The tip's motion in a mode of the gyroscope on beams with mass (docs/equations.md §26.8,
// §26.11): the null vector of P(ω) = D_tip(ω) − ω²M + iωΩG at a root, with the orbit and whirl
// conventions of the massless modes (analysis/modes.hpp, tip_modes.hpp).
#pragma once

#include <string>

#include <perpgyro/analysis/tip_modes.hpp>
#include <perpgyro/solve/massive.hpp>

namespace perpgyro {

/// The mode of model M at the root ω of gyricity Ω (a root of `solver`, a solver of M, with
/// its status): the tip's amplitudes in the model's tip DOFs (the perpendicular gyroscope's
/// tip frame; the parallel one's top, twist left out), scaled so that the largest is real and
/// 1, its orbit, the spin axis' orbit and their whirl. A root not usable or multiple gives no
/// vector, as for the massless modes. ParameterError when the solver is another model's.
template <Model M, class T>
TipMode<T, ModelTraits<M>::dofs> massive_model_tip_mode(const MassiveSolver<T>& solver, T omega,
                                                        T gyricity, int branch = 0,
                                                        Status root_status = Status::ok) {
  using Tr = ModelTraits<M>;
  constexpr int N = Tr::dofs;
  const auto& frame = solver.frame();
  if (frame.model() != M)
    throw ParameterError("model", std::string("the tip modes with beams with mass: a solver of "
                                              "the ") + to_string(M) + " model");
  Eigen::Matrix<T, N, N> K = Eigen::Matrix<T, N, N>::Zero();
  if (usable(root_status) && std::isfinite(static_cast<double>(omega))) {
    const auto D = frame.state(typename MassiveSolver<T>::work_type(omega)).D_tip;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) K(i, j) = static_cast<T>(D(Tr::tip_index[i], Tr::tip_index[j]));
  }
  const Parameters<T> p = detail::cast_parameters<T>(frame.parameters());
  const TipModes<T, N> modes(K, Tr::mass(p), Tr::gyro_a, Tr::gyro_b, p.I1, Tr::orbit);
  return modes.mode(omega, gyricity, branch, root_status);
}

/// The perpendicular gyroscope's tip mode with beams with mass.
template <class T>
TipMode<T, 6> massive_tip_mode(const MassiveSolver<T>& solver, T omega, T gyricity,
                               int branch = 0, Status root_status = Status::ok) {
  return massive_model_tip_mode<Model::perpendicular>(solver, omega, gyricity, branch,
                                                      root_status);
}

/// The parallel gyroscope's (docs/equations.md §26.11): the X-beam's top, five DOFs, from the
/// same pencil with the beam's dynamic stiffness in place of its static one.
template <class T>
TipMode<T, 5> massive_parallel_tip_mode(const MassiveSolver<T>& solver, T omega, T gyricity,
                                        int branch = 0, Status root_status = Status::ok) {
  return massive_model_tip_mode<Model::parallel>(solver, omega, gyricity, branch, root_status);
}

}  // namespace perpgyro
