// Formulation B's tip stiffness (frame.hpp) against closed forms written out here from cantilever
// flexibilities, exact single-beam and rigid-plate limits, and the mirror symmetry of the model.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <perpgyro/model/base.hpp>
#include <perpgyro/reference/frame.hpp>
#include <perpgyro/model/parameters.hpp>
#include <perpgyro/model/q_matrix.hpp>

using namespace perpgyro;
using LD = long double;

namespace {

const BaseKind kBases[] = {BaseKind::clamped, BaseKind::log_plate, BaseKind::circular_plate};

template <class T>
T log_uniform(std::mt19937_64& rng, T lo, T hi) {
  std::uniform_real_distribution<double> d(std::log(double(lo)), std::log(double(hi)));
  return T(std::exp(d(rng)));
}

// Random beams with unequal X and Z constants, so that a swapped pair cannot hide.
Parameters<double> random_parameters(std::mt19937_64& rng, BaseKind base) {
  Parameters<double> p;
  p.H = log_uniform(rng, 0.05, 3.0);
  p.L = log_uniform(rng, 0.05, 3.0);
  p.a_x = log_uniform(rng, 0.005, 0.05);
  p.a_z = log_uniform(rng, 0.005, 0.05);
  p.E_x = log_uniform(rng, 50e9, 250e9);
  p.E_z = log_uniform(rng, 50e9, 250e9);
  p.G_x = log_uniform(rng, 20e9, 100e9);
  p.G_z = log_uniform(rng, 20e9, 100e9);
  p.R = log_uniform(rng, 0.3, 2.0);
  p.h = log_uniform(rng, 0.003, 0.03);
  p.E_p = log_uniform(rng, 50e9, 250e9);
  p.base = base;
  p.validate();
  return p;
}

// Milder ranges for the limit tests, so that a fixed stiffening factor means the same there:
// the flexibility ratio of the two beams stays within about 1e4.
Parameters<double> moderate_parameters(std::mt19937_64& rng, BaseKind base) {
  Parameters<double> p = random_parameters(rng, base);
  p.H = log_uniform(rng, 0.3, 1.5);
  p.L = log_uniform(rng, 0.3, 1.5);
  p.a_x = log_uniform(rng, 0.01, 0.03);
  p.a_z = log_uniform(rng, 0.01, 0.03);
  p.R = log_uniform(rng, 0.5, 2.0);
  p.h = log_uniform(rng, 0.005, 0.02);
  p.validate();
  return p;
}

// The closed form K = (T C_X Tᵀ + C_Z)⁻¹ of docs/equations.md §10.2, in long double, from the
// cantilever flexibilities of the two beams plus the base-spring flexibilities.
Matrix6<LD> closed_form_stiffness(const Parameters<double>& p) {
  const Section<LD> X = circular_section<LD>(p.a_x, p.E_x, p.G_x);
  const Section<LD> Z = circular_section<LD>(p.a_z, p.E_z, p.G_z);
  const BaseSprings<double> s = base_springs(p);
  const LD ka = s.clamped ? 0 : 1 / LD(s.k_axial);
  const LD kz = s.clamped ? 0 : 1 / LD(s.k_tilt_z);  // the base rotation about z
  const LD ky = s.clamped ? 0 : 1 / LD(s.k_tilt_y);  // the base rotation about y
  const LD H = p.H, L = p.L;
  enum { u, v, w, tx, ty, tz };
  Matrix6<LD> CX = Matrix6<LD>::Zero();
  CX(u, u) = H / X.EA + ka;
  CX(tx, tx) = H / X.GJ;
  // (v0, θz) with g = [H, 1]; (w0, θy) with g = [H, -1]
  CX(v, v) = H * H * H / (3 * X.EI) + kz * H * H;
  CX(v, tz) = CX(tz, v) = H * H / (2 * X.EI) + kz * H;
  CX(tz, tz) = H / X.EI + kz;
  CX(w, w) = H * H * H / (3 * X.EI) + ky * H * H;
  CX(w, ty) = CX(ty, w) = -H * H / (2 * X.EI) - ky * H;
  CX(ty, ty) = H / X.EI + ky;

  Matrix6<LD> CZ = Matrix6<LD>::Zero();
  CZ(u, u) = L * L * L / (3 * Z.EI);
  CZ(u, ty) = CZ(ty, u) = L * L / (2 * Z.EI);
  CZ(ty, ty) = L / Z.EI;
  CZ(v, v) = L * L * L / (3 * Z.EI);
  CZ(v, tx) = CZ(tx, v) = -L * L / (2 * Z.EI);
  CZ(tx, tx) = L / Z.EI;
  CZ(w, w) = L / Z.EA;
  CZ(tz, tz) = L / Z.GJ;

  Matrix6<LD> T = Matrix6<LD>::Identity();
  T(u, ty) = L;
  T(v, tx) = -L;
  const Matrix6<LD> C = T * CX * T.transpose() + CZ;
  return C.llt().solve(Matrix6<LD>::Identity());
}

// Largest |A_ij - B_ij| / sqrt(B_ii B_jj): the error measured on each entry's own scale.
template <class TA, class TB>
LD max_scaled_difference(const Matrix6<TA>& A, const Matrix6<TB>& B) {
  LD worst = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const LD scale = std::sqrt(LD(B(i, i)) * LD(B(j, j)));
      worst = std::max(worst, std::abs(LD(A(i, j)) - LD(B(i, j))) / scale);
    }
  return worst;
}

}  // namespace

TEST_CASE("frame tip stiffness is symmetric positive definite, its flexibility its inverse",
          "[frame]") {
  std::mt19937_64 rng(20240101);
  for (BaseKind base : kBases) {
    for (int n = 0; n < 20; ++n) {
      const Parameters<double> p = random_parameters(rng, base);
      const Matrix6<double> K = frame_tip_stiffness(p);
      const Matrix6<double> F = frame_tip_flexibility(p);
      INFO("base " << to_string(base) << " set " << n);
      REQUIRE(K.allFinite());
      REQUIRE((K - K.transpose()).cwiseAbs().maxCoeff() == 0.0);
      const auto es = linalg::self_adjoint(Eigen::MatrixXd(K), Eigen::EigenvaluesOnly);
      INFO("smallest eigenvalue " << es.eigenvalues()(0));
      REQUIRE(es.eigenvalues()(0) > 0);
      // F K = I, measured on each row/column's scale: F_ij K_jk is bounded by sqrt(F_ii K_kk).
      const Matrix6<double> FK = F * K;
      double worst = 0;
      for (int i = 0; i < 6; ++i)
        for (int k = 0; k < 6; ++k)
          worst = std::max(
              worst, std::abs(FK(i, k) - (i == k ? 1.0 : 0.0)) / std::sqrt(F(i, i) * K(k, k)));
      INFO("max scaled |F K - I| = " << worst);
      REQUIRE(worst < 1e-12);
    }
  }
}

TEST_CASE("frame tip stiffness equals the closed form (T C_X Tᵀ + C_Z)⁻¹", "[frame]") {
  std::mt19937_64 rng(7);
  LD worst_all = 0;
  for (BaseKind base : kBases) {
    {
      Parameters<double> p;  // the paper's parameters
      p.base = base;
      const LD d = max_scaled_difference(frame_tip_stiffness(p), closed_form_stiffness(p));
      INFO("paper parameters, base " << to_string(base) << ": " << double(d));
      REQUIRE(d <= 1e-12L);
      worst_all = std::max(worst_all, d);
    }
    for (int n = 0; n < 50; ++n) {
      const Parameters<double> p = random_parameters(rng, base);
      const LD d = max_scaled_difference(frame_tip_stiffness(p), closed_form_stiffness(p));
      INFO("base " << to_string(base) << " set " << n << " H " << p.H << " L " << p.L << " a_x "
                   << p.a_x << " a_z " << p.a_z << ": max scaled difference " << double(d));
      REQUIRE(d <= 1e-12L);
      worst_all = std::max(worst_all, d);
    }
  }
  WARN("frame vs closed form, worst scaled entry difference: " << double(worst_all));
}

TEST_CASE("rectangular plate: frame, closed form and the paper's Q agree on the tilt pairing",
          "[frame]") {
  // On a rectangle the two tilt springs differ. The frame model puts k_tilt_y on the base's
  // rotation about y (its own DOF); junction.hpp, which Q uses, pairs it with the (w, θy)
  // block through φ_y = w′. A swapped pairing would show here and nowhere on a square.
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> aspect(1.5, 3.5);
  for (int n = 0; n < 3; ++n) {
    Parameters<double> p = random_parameters(rng, BaseKind::rectangular_plate);
    p.side_y = 2 * p.R;
    p.side_z = *p.side_y / aspect(rng);
    if (n == 1) std::swap(p.side_y, p.side_z);
    p.validate();
    const BaseSprings<double> s = base_springs(p);
    REQUIRE(std::abs(s.k_tilt_y / s.k_tilt_z - 1) > 0.05);
    const Matrix6<double> K = frame_tip_stiffness(p);
    const LD d_closed = max_scaled_difference(K, closed_form_stiffness(p));
    const LD d_q = max_scaled_difference(assemble_q(detail::cast_parameters<LD>(p)).tip_stiffness(),
                                         K);
    INFO("set " << n << ": sides " << *p.side_y << " x " << *p.side_z << ", frame vs closed form "
                << double(d_closed) << ", Q vs frame " << double(d_q));
    CHECK(d_closed <= 1e-12L);
    CHECK(d_q <= 1e-11L);
  }
}

TEST_CASE("frame tip stiffness in long double matches the closed form to long double accuracy",
          "[frame]") {
  std::mt19937_64 rng(11);
  for (BaseKind base : kBases) {
    for (int n = 0; n < 5; ++n) {
      const Parameters<double> pd = random_parameters(rng, base);
      const Parameters<LD> pl = detail::cast_parameters<LD>(pd);
      const Matrix6<LD> K = frame_tip_stiffness(pl);
      const LD d = max_scaled_difference(K, closed_form_stiffness(pd));
      INFO("base " << to_string(base) << " set " << n << ": " << double(d));
      REQUIRE(d <= 1e-14L);
    }
  }
}

TEST_CASE("frame: in-plane and out-of-plane groups decouple (mirror symmetry in x-z)", "[frame]") {
  std::mt19937_64 rng(3);
  const int in_plane[] = {dof::u, dof::w, dof::theta_y};
  const int out_plane[] = {dof::v, dof::theta_x, dof::theta_z};
  for (BaseKind base : kBases) {
    for (int n = 0; n < 10; ++n) {
      const Parameters<double> p = random_parameters(rng, base);
      const Matrix6<double> K = frame_tip_stiffness(p);
      for (int i : in_plane)
        for (int j : out_plane) {
          INFO("base " << to_string(base) << " set " << n << " K(" << i << "," << j
                       << ") = " << K(i, j));
          REQUIRE(std::abs(K(i, j)) <= 1e-15 * std::sqrt(K(i, i) * K(j, j)));
        }
      // The same groups are coupled inside themselves (a wrongly oriented element would not
      // couple u with θy or v with θx).
      INFO("K(u,θy) " << K(dof::u, dof::theta_y) << " K(v,θx) " << K(dof::v, dof::theta_x));
      REQUIRE(std::abs(K(dof::u, dof::theta_y)) >
              1e-3 * std::sqrt(K(dof::u, dof::u) * K(dof::theta_y, dof::theta_y)));
      REQUIRE(std::abs(K(dof::v, dof::theta_x)) >
              1e-3 * std::sqrt(K(dof::v, dof::v) * K(dof::theta_x, dof::theta_x)));
    }
  }
}

TEST_CASE("frame single-beam limits: a rigid beam leaves the other's cantilever", "[frame]") {
  std::mt19937_64 rng(5);
  enum { u, v, w, tx, ty, tz };
  for (int n = 0; n < 10; ++n) {
    const Parameters<double> p0 = moderate_parameters(rng, BaseKind::clamped);
    double previous_x = 0, previous_z = 0;
    for (double factor : {1e8, 1e12}) {
      INFO("set " << n << " stiffening factor " << factor);
      // Rigid Z-beam: the X-beam's clamped cantilever stiffness K_X carried to the tip by the
      // rigid transport T, K = T⁻ᵀ K_X T⁻¹.
      Parameters<double> p = p0;
      p.E_z *= factor;
      p.G_z *= factor;
      const Section<LD> X = circular_section<LD>(p.a_x, p.E_x, p.G_x);
      const LD H = p.H, L = p.L;
      Matrix6<LD> KX = Matrix6<LD>::Zero();
      KX(u, u) = X.EA / H;
      KX(tx, tx) = X.GJ / H;
      KX(v, v) = KX(w, w) = 12 * X.EI / (H * H * H);
      KX(v, tz) = KX(tz, v) = -6 * X.EI / (H * H);
      KX(w, ty) = KX(ty, w) = 6 * X.EI / (H * H);
      KX(ty, ty) = KX(tz, tz) = 4 * X.EI / H;
      Matrix6<LD> Tinv = Matrix6<LD>::Identity();  // inverse of the rigid transport
      Tinv(u, ty) = -L;
      Tinv(v, tx) = L;
      const Matrix6<LD> K_rigid_z = Tinv.transpose() * KX * Tinv;
      const LD dz = max_scaled_difference(frame_tip_stiffness(p), K_rigid_z);
      INFO("rigid Z-beam: scaled difference " << double(dz));
      REQUIRE(dz < 1e6 / factor);
      // First order in the remaining flexibility: 1e4 times stiffer, 1e4 times closer.
      if (factor > 1e8) REQUIRE(std::abs(dz / previous_z * 1e4 - 1) < 1e-2);
      previous_z = double(dz);

      // Rigid X-beam: the Z-beam's own cantilever stiffness at the tip.
      p = p0;
      p.E_x *= factor;
      p.G_x *= factor;
      const Section<LD> Z = circular_section<LD>(p.a_z, p.E_z, p.G_z);
      Matrix6<LD> KZ = Matrix6<LD>::Zero();
      KZ(w, w) = Z.EA / L;
      KZ(tz, tz) = Z.GJ / L;
      KZ(u, u) = KZ(v, v) = 12 * Z.EI / (L * L * L);
      KZ(u, ty) = KZ(ty, u) = -6 * Z.EI / (L * L);  // θy = +u'
      KZ(v, tx) = KZ(tx, v) = 6 * Z.EI / (L * L);   // θx = -v'
      KZ(tx, tx) = KZ(ty, ty) = 4 * Z.EI / L;
      const LD dx = max_scaled_difference(frame_tip_stiffness(p), KZ);
      INFO("rigid X-beam: scaled difference " << double(dx));
      REQUIRE(dx < 1e6 / factor);
      if (factor > 1e8) REQUIRE(std::abs(dx / previous_x * 1e4 - 1) < 1e-2);
      previous_x = double(dx);
    }
  }
}

TEST_CASE("frame: a very stiff plate approaches the clamped base", "[frame]") {
  std::mt19937_64 rng(9);
  for (BaseKind base : {BaseKind::log_plate, BaseKind::circular_plate}) {
    for (int n = 0; n < 5; ++n) {
      Parameters<double> p = moderate_parameters(rng, base);
      Parameters<double> pc = p;
      pc.base = BaseKind::clamped;
      const Matrix6<double> Kc = frame_tip_stiffness(pc);
      const double E0 = p.E_p;
      double previous = 0;
      for (double factor : {1e4, 1e8}) {
        p.E_p = E0 * factor;
        const LD d = max_scaled_difference(frame_tip_stiffness(p), Kc);
        INFO("base " << to_string(base) << " set " << n << " E_p x " << factor << ": "
                     << double(d));
        REQUIRE(d < 1e2 / factor);
        // the springs' flexibility scales like 1/E_p: first order in it
        if (factor > 1e4) REQUIRE(std::abs(d / previous * 1e4 - 1) < 1e-2);
        previous = double(d);
      }
    }
  }
}

TEST_CASE("frame element: matrix and deformation-based forces agree", "[frame]") {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int n = 0; n < 20; ++n) {
    const Parameters<double> p = random_parameters(rng, BaseKind::clamped);
    const Section<LD> s = circular_section<LD>(p.a_z, p.E_z, p.G_z);
    const LD l = p.L;
    detail::Vector3<LD> axis(unit(rng), unit(rng), unit(rng)), ref(unit(rng), unit(rng), 0);
    const detail::Matrix3<LD> R = detail::frame_rotation(axis, ref);
    INFO("set " << n);
    REQUIRE((R * R.transpose() - detail::Matrix3<LD>::Identity()).cwiseAbs().maxCoeff() < 1e-18L);
    REQUIRE(std::abs(R.determinant() - 1) < 1e-18L);
    const detail::Matrix12<LD> k = detail::frame_element_global(s, l, R);
    Eigen::Matrix<LD, 12, 1> x;
    for (int i = 0; i < 12; ++i) x(i) = unit(rng) * (i % 6 < 3 ? l : LD(1));
    const detail::Split6<LD> x1{x.head<6>(), Vector6<LD>::Zero()};
    const detail::Split6<LD> x2{x.tail<6>(), Vector6<LD>::Zero()};
    const Eigen::Matrix<LD, 12, 1> f = detail::frame_element_forces(s, l, R, x1, x2);
    const Eigen::Matrix<LD, 12, 1> g = k * x;
    const LD scale = (k.cwiseAbs() * x.cwiseAbs()).maxCoeff();
    INFO("max |k x - f| / scale = " << double((f - g).cwiseAbs().maxCoeff() / scale));
    REQUIRE((f - g).cwiseAbs().maxCoeff() <= 1e-16L * scale);
    // The six rigid-body motions are in the kernel: a translation t and a rotation about the
    // first node, which moves the second node by ω × (l e1).
    for (int m = 0; m < 6; ++m) {
      detail::Vector3<LD> t = detail::Vector3<LD>::Zero(), w = detail::Vector3<LD>::Zero();
      (m < 3 ? t : w)(m % 3) = 1;
      Eigen::Matrix<LD, 12, 1> rigid;
      rigid << t, w, t + w.cross(l * R.row(0).transpose()), w;
      const LD kr = (k * rigid).cwiseAbs().maxCoeff() / k.cwiseAbs().maxCoeff();
      INFO("rigid mode " << m << ": |k r| / |k| = " << double(kr));
      REQUIRE(kr < 1e-15L);
    }
  }
}
