// The second half of the shared instantiations (see solvers.cpp): the assembly of Q, the base
// springs and the frame + Hermitian route.
#include <perpgyro/base.hpp>
#include <perpgyro/frame.hpp>
#include <perpgyro/hermitian.hpp>
#include <perpgyro/q_matrix.hpp>

namespace perpgyro {

template BaseSprings<double> base_springs<double>(const Parameters<double>&);
template BaseSprings<long double> base_springs<long double>(const Parameters<long double>&);
template QMatrix<double> assemble_q<double>(const Parameters<double>&);
template QMatrix<long double> assemble_q<long double>(const Parameters<long double>&);
template Matrix6<double> frame_tip_flexibility<double>(const Parameters<double>&);
template Matrix6<double> frame_tip_stiffness<double>(const Parameters<double>&);
template std::array<double, 6> hermitian_eigenfrequencies<double>(const Matrix6<double>&,
                                                                  const Parameters<double>&,
                                                                  double);

}  // namespace perpgyro
