// Part of perpgyro::compiled: the complex self-adjoint eigensolvers (solve/linalg.hpp).
#include <perpgyro/solve/linalg.hpp>

#define PERPGYRO_LINALG_EXTERN
namespace perpgyro::linalg {
PERPGYRO_LINALG_SELF_ADJOINT_COMPLEX(PERPGYRO_LINALG_DECLARE_SELF_ADJOINT)
}  // namespace perpgyro::linalg
