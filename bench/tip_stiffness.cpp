// Prints what the NumPy peer needs to build the same Hermitian linearisations: the frame model's
// tip stiffness K (6 rows), the spinner's mass diagonal and I1, for the default parameters or the
// base named in PERPGYRO_BENCH_BASE.
#include <cstdio>
#include <cstdlib>

#include <perpgyro/reference/frame.hpp>
#include <perpgyro/model/spinner.hpp>

int main() {
  perpgyro::Parameters<double> p;
  if (const char* base = std::getenv("PERPGYRO_BENCH_BASE"))
    if (auto b = perpgyro::parse_base(base)) p.base = *b;
  const perpgyro::Matrix6<double> K = perpgyro::frame_tip_stiffness(p);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) std::printf("%.17g%c", K(i, j), j == 5 ? '\n' : ' ');
  const auto m = perpgyro::spinner_mass(p);
  for (int i = 0; i < 6; ++i) std::printf("%.17g%c", m(i), i == 5 ? '\n' : ' ');
  std::printf("%.17g\n", p.I1);
  return 0;
}
