#include "mp_reference.hpp"

#include <algorithm>

#include "mp50_linalg.hpp"

using mp = mp50;

#include <Eigen/Eigenvalues>
#include <perpgyro/reference/frame.hpp>
#include <perpgyro/model/spinner.hpp>

namespace perpgyro_test {

namespace {

bool from_springs(const perpgyro::Parameters<double>& p, const perpgyro::BaseSprings<mp>& springs,
                  double Omega, std::array<double, 6>& omega) {
  using namespace perpgyro;
  using M6 = Eigen::Matrix<mp, 6, 6>;
  using M24 = Eigen::Matrix<mp, 24, 24>;
  const Parameters<mp> q = detail::cast_parameters<mp>(p);
  const M6 F = detail::frame_tip_flexibility_work(q, springs);
  if (!F.allFinite()) return false;
  // dynamic sizes: one Cholesky and one eigensolver for the frame route and this (compile time)
  using MX = MatrixX50;
  MX L;
  if (!cholesky50(MX(F), L)) return false;
  const MX Li = inverse50(L);
  const M6 K = multiply50(Li.transpose(), Li);
  const Vector6<mp> mass = spinner_mass(q);
  Vector6<mp> scale;
  for (int i = 0; i < 6; ++i) scale(i) = 1 / boost::multiprecision::sqrt(mass(i));
  const M6 Kt = scale.asDiagonal() * ((K + K.transpose()) / 2) * scale.asDiagonal();
  const M6 S = symmetric_sqrt50(MX(Kt));
  const M6 Gt = scale.asDiagonal() * gyroscopic_matrix(q) * scale.asDiagonal();
  // H = A + iB with A = [[0, S], [S, 0]], B = [[0, 0], [0, Ω G̃]] (skew); the real symmetric
  // [[A, −B], [B, A]] has the eigenvalues of H, each twice.
  M24 R = M24::Zero();
  for (int half = 0; half < 2; ++half) {
    const int o = 12 * half;
    R.block<6, 6>(o, o + 6) = S;
    R.block<6, 6>(o + 6, o) = S;
  }
  const M6 B = mp(Omega) * Gt;
  R.block<6, 6>(6, 12 + 6) = -B;
  R.block<6, 6>(12 + 6, 6) = B;
  const VectorX50 ev = symmetric_eigenvalues50(MX(R));
  if (!ev.allFinite()) return false;
  for (int i = 0; i < 6; ++i) omega[i] = static_cast<double>(ev(12 + 2 * i));
  return true;
}

}  // namespace

bool reference_eigenfrequencies(const perpgyro::Parameters<double>& p, double Omega,
                                std::array<double, 6>& omega) {
  using namespace perpgyro;
  return from_springs(p, base_springs(detail::cast_parameters<mp>(p)), Omega, omega);
}

bool reference_eigenfrequencies(const perpgyro::Parameters<double>& p,
                                const perpgyro::BaseSprings<long double>& springs, double Omega,
                                std::array<double, 6>& omega) {
  return from_springs(p, perpgyro::detail::cast_springs<mp>(springs), Omega, omega);
}

}  // namespace perpgyro_test
