#include "mp_massive.hpp"

#include <limits>

#include "mp50.hpp"

#include <perpgyro/solve/massive.hpp>

namespace perpgyro_test {

std::vector<double> massive_roots50(const perpgyro::Parameters<double>& p, perpgyro::Model model,
                                    double gyricity, int branches) {
  perpgyro::SolverOptions o;
  o.rel_tol = 1e-16;
  const perpgyro::MassiveSolver<double, mp50> solver(p, o, model);
  const perpgyro::MassiveSpectrum<double> s = solver.solve(gyricity, branches);
  std::vector<double> out;
  for (const perpgyro::Root<double>& r : s.roots)
    out.push_back(r.status == perpgyro::Status::ok ? r.omega
                                                   : std::numeric_limits<double>::quiet_NaN());
  return out;
}

}  // namespace perpgyro_test
