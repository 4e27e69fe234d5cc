// Part of perpgyro::compiled: instantiations that PERPGYRO_EXTERN_TEMPLATES declares `extern`
// (see solve/model_solver.hpp), compiled once here instead of in every file that uses them.
// Split over several files so that a parallel build compiles them side by side.
#include <perpgyro/reference/frame.hpp>
#include <perpgyro/reference/hermitian.hpp>

namespace perpgyro {

template Matrix6<double> frame_tip_flexibility<double>(const Parameters<double>&);
template Matrix6<double> frame_tip_stiffness<double>(const Parameters<double>&);
template Matrix6<double> frame_tip_stiffness<double>(const Parameters<double>&,
                                                     const BaseSprings<long double>&);
template std::array<double, 6> hermitian_eigenfrequencies<double>(const Matrix6<double>&,
                                                                  const Parameters<double>&,
                                                                  double);
template Matrix6<long double> frame_tip_flexibility<long double>(const Parameters<long double>&);
template Matrix6<long double> frame_tip_stiffness<long double>(const Parameters<long double>&);
template std::array<long double, 6> hermitian_eigenfrequencies<long double>(
    const Matrix6<long double>&, const Parameters<long double>&, long double);
template int inertia_count<double>(const Matrix6<std::complex<double>>&);
template int inertia_count<long double>(const Matrix6<std::complex<long double>>&);

}  // namespace perpgyro
