// Random parameter sets far from Table 1, from fixed seeds, shared by the tests.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <perpgyro/model/parameters.hpp>

namespace perpgyro_test {

/// Log-uniform in [lo, hi].
inline double log_uniform(std::mt19937_64& g, double lo, double hi) {
  std::uniform_real_distribution<double> d(std::log(lo), std::log(hi));
  return std::exp(d(g));
}

/// A parameter set with every constant of the two beams independent (a_x != a_z, E_x != E_z,
/// ...), moderate ranges so that both routes stay well conditioned in double.
inline perpgyro::Parameters<double> random_parameters(std::mt19937_64& g,
                                                      perpgyro::BaseKind base) {
  perpgyro::Parameters<double> p;
  p.H = log_uniform(g, 0.2, 3);
  p.L = log_uniform(g, 0.05, 2);
  p.a_x = log_uniform(g, 0.005, 0.05);
  p.a_z = log_uniform(g, 0.005, 0.05);
  p.E_x = log_uniform(g, 10e9, 300e9);
  p.E_z = log_uniform(g, 10e9, 300e9);
  p.G_x = p.E_x / log_uniform(g, 2.2, 3);
  p.G_z = p.E_z / log_uniform(g, 2.2, 3);
  p.m = log_uniform(g, 0.1, 10);
  p.I0 = log_uniform(g, 0.1, 10);
  p.I1 = p.I0 * log_uniform(g, 0.1, 1.9);  // I1 < 2 I0 for a rigid body; disc-like when > I0
  if (std::uniform_int_distribution<int>(0, 1)(g)) p.I_z = p.I1 * log_uniform(g, 0.2, 5);
  p.R = log_uniform(g, 0.5, 3);
  p.h = log_uniform(g, 0.003, 0.05);
  p.E_p = log_uniform(g, 10e9, 300e9);
  p.nu_p = std::uniform_real_distribution<double>(0.1, 0.45)(g);
  p.base = base;
  return p;
}

// The bases whose springs are in closed form (no plate solve): cheap enough for every set.
inline constexpr perpgyro::BaseKind closed_form_bases[] = {
    perpgyro::BaseKind::clamped, perpgyro::BaseKind::log_plate, perpgyro::BaseKind::circular_plate};

// Parameter sets: Table 1 on each closed-form base, then `random_per_base` random ones on each.
inline std::vector<perpgyro::Parameters<double>> parameter_sets(std::uint64_t seed,
                                                                int random_per_base) {
  std::mt19937_64 g(seed);
  std::vector<perpgyro::Parameters<double>> out;
  for (perpgyro::BaseKind base : closed_form_bases) {
    perpgyro::Parameters<double> p;
    p.base = base;
    out.push_back(p);
    for (int i = 0; i < random_per_base; ++i) out.push_back(random_parameters(g, base));
  }
  return out;
}

}  // namespace perpgyro_test
