// Part of perpgyro::compiled: Cholesky, inverses and determinants (solve/linalg.hpp).
#include <perpgyro/solve/linalg.hpp>

#define PERPGYRO_LINALG_EXTERN
namespace perpgyro::linalg {
PERPGYRO_LINALG_CHOLESKY(PERPGYRO_LINALG_DECLARE_CHOLESKY)
PERPGYRO_LINALG_INVERSE(PERPGYRO_LINALG_DECLARE_INVERSE)
PERPGYRO_LINALG_DETERMINANT(PERPGYRO_LINALG_DECLARE_DETERMINANT)
}  // namespace perpgyro::linalg
