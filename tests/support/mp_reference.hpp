// Reference eigenfrequencies in 50-digit arithmetic (Boost.Multiprecision): the frame model's tip
// stiffness and the 12x12 Hermitian linearisation, both carried out far beyond double precision,
// so that the result is exact to double precision for any conditioning the property tests reach.
// Slow (milliseconds): the property tests call it only to arbitrate a disagreement.
#pragma once

#include <array>

#include <perpgyro/model/base.hpp>
#include <perpgyro/model/parameters.hpp>

namespace perpgyro_test {

/// The six eigenfrequencies of `p` at gyricity Ω, ascending; false if the frame assembly failed.
bool reference_eigenfrequencies(const perpgyro::Parameters<double>& p, double Omega,
                                std::array<double, 6>& omega);

/// The same on given base springs (a square or rectangular plate solved once).
bool reference_eigenfrequencies(const perpgyro::Parameters<double>& p,
                                const perpgyro::BaseSprings<long double>& springs, double Omega,
                                std::array<double, 6>& omega);

}  // namespace perpgyro_test
