// Part of perpgyro::compiled: the real self-adjoint eigensolvers (solve/linalg.hpp).
#include <perpgyro/solve/linalg.hpp>

#define PERPGYRO_LINALG_EXTERN
namespace perpgyro::linalg {
PERPGYRO_LINALG_SELF_ADJOINT_REAL(PERPGYRO_LINALG_DECLARE_SELF_ADJOINT)
}  // namespace perpgyro::linalg
