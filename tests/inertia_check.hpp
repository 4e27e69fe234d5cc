// The inertia count as a root-free certificate of a solved spectrum (docs/equations.md §12.3):
// no root below a tiny ω, all six below 1.01 ω₆, and at 20 random ω in between exactly the
// roots below ω. Shared by the tests of every route to the roots.
#pragma once

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <perpgyro/reference/hermitian.hpp>

#include "random_parameters.hpp"

namespace perpgyro_test {

/// `also(om, below)` runs after each interior check (further counts to compare).
template <class Also>
void check_inertia_brackets(const perpgyro::Matrix6<double>& K,
                            const perpgyro::Parameters<double>& p,
                            const perpgyro::Spectrum<double>& s, double Om, std::mt19937_64& g,
                            Also also) {
  using perpgyro::dynamic_stiffness;
  using perpgyro::inertia_count;
  REQUIRE(inertia_count(dynamic_stiffness(K, p, s.roots[0].omega * 1e-3, Om)) == 0);
  REQUIRE(inertia_count(dynamic_stiffness(K, p, s.roots[5].omega * 1.01, Om)) == 6);
  for (int t = 0; t < 20; ++t) {
    const double om = s.roots[5].omega * log_uniform(g, 1e-3, 1.5);
    int below = 0;
    bool near = false;
    for (const auto& r : s.roots) {
      below += r.omega < om;
      near |= std::abs(r.omega / om - 1) < 1e-6;
    }
    if (near) continue;
    INFO("omega " << om);
    REQUIRE(inertia_count(dynamic_stiffness(K, p, om, Om)) == below);
    also(om, below);
  }
}

inline void check_inertia_brackets(const perpgyro::Matrix6<double>& K,
                                   const perpgyro::Parameters<double>& p,
                                   const perpgyro::Spectrum<double>& s, double Om,
                                   std::mt19937_64& g) {
  check_inertia_brackets(K, p, s, Om, g, [](double, int) {});
}

}  // namespace perpgyro_test
