// The beams-with-mass solve in 50-digit arithmetic, compiled once (mp_massive.cpp): the same
// count and determinant as the library's (docs/equations.md §26.5), certified by the count in
// cpp_bin_float<50>, so that its roots carry no long double rounding. What the tests of the
// long double certificate's accuracy compare with.
#pragma once

#include <vector>

#include <perpgyro/model/parameters.hpp>
#include <perpgyro/model/system.hpp>

namespace perpgyro_test {

/// The `branches` lowest roots at gyricity Ω, each certified to 1e-16 of itself (NaN where the
/// 50-digit solve is not `ok`).
std::vector<double> massive_roots50(const perpgyro::Parameters<double>& p, perpgyro::Model model,
                                    double gyricity, int branches);

}  // namespace perpgyro_test
