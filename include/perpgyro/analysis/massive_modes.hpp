// The tip's motion in a mode of the perpendicular gyroscope on beams with mass
// (docs/equations.md §26.8): the null vector of P(ω) = D_tip(ω) − ω²M + iωΩG at a root, with
// the orbit and whirl conventions of the massless modes (analysis/modes.hpp, tip_modes.hpp).
#pragma once

#include <perpgyro/analysis/tip_modes.hpp>
#include <perpgyro/solve/massive.hpp>

namespace perpgyro {

/// The mode at the root ω of gyricity Ω (a root of `solver`, with its status): the tip's
/// amplitudes in the tip frame, scaled so that the largest is real and 1, its orbit, the spin
/// axis' orbit and their whirl. A root not usable or multiple gives no vector, as for the
/// massless modes.
template <class T>
TipMode<T, 6> massive_tip_mode(const MassiveSolver<T>& solver, T omega, T gyricity,
                               int branch = 0, Status root_status = Status::ok) {
  using Tr = ModelTraits<Model::perpendicular>;
  const auto& frame = solver.frame();
  if (frame.model() != Model::perpendicular)
    throw ParameterError("model", "the tip modes with beams with mass are the perpendicular "
                                  "model's only so far");
  Eigen::Matrix<T, 6, 6> K = Eigen::Matrix<T, 6, 6>::Zero();
  if (usable(root_status) && std::isfinite(static_cast<double>(omega)))
    K = frame.state(typename MassiveSolver<T>::work_type(omega)).D_tip.template cast<T>();
  const Parameters<T> p = detail::cast_parameters<T>(frame.parameters());
  const TipModes<T, 6> modes(K, Tr::mass(p), Tr::gyro_a, Tr::gyro_b, p.I1, Tr::orbit);
  return modes.mode(omega, gyricity, branch, root_status);
}

}  // namespace perpgyro
