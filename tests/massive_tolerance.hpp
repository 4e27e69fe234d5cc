// What the tests of the beams with mass accept of a root: status ok, or ill_conditioned because
// the long double count's own rounding exceeds the request (docs/equations.md §26.6), with that
// rounding below `limit`. At rel_tol 1e-15 the flag is raised even near Table 1 (2e-15 to
// 2e-14 on the lowest branch).
#pragma once

#include <perpgyro/solve/massive.hpp>

namespace perpgyro_test {

inline bool resolved(const perpgyro::Root<double>& r, double limit) {
  return r.status == perpgyro::Status::ok ||
         (r.status == perpgyro::Status::ill_conditioned && r.residual <= limit);
}

inline bool resolved(const perpgyro::MassiveSpectrum<double>& s, double limit) {
  for (const perpgyro::Root<double>& r : s.roots)
    if (!resolved(r, limit)) return false;
  return !s.roots.empty();
}

}  // namespace perpgyro_test
