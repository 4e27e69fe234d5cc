// Part of perpgyro::compiled: instantiations that PERPGYRO_EXTERN_TEMPLATES declares `extern`
// (see solve/model_solver.hpp), compiled once here instead of in every file that uses them.
// Split over several files so that a parallel build compiles them side by side.
#include <perpgyro/model/base.hpp>
#include <perpgyro/model/ex_ctbc.hpp>
#include <perpgyro/model/q_matrix.hpp>

namespace perpgyro {

template BaseSprings<double> base_springs<double>(const Parameters<double>&);
template BaseSprings<long double> base_springs<long double>(const Parameters<long double>&);
template QMatrix<double> assemble_q<double>(const Parameters<double>&);
template QMatrix<long double> assemble_q<long double>(const Parameters<long double>&);
template QMatrix<double> assemble_q<double>(const Parameters<double>&, const BaseSprings<double>&);
template QMatrix<long double> assemble_q<long double>(const Parameters<long double>&,
                                                      const BaseSprings<long double>&);
template struct QMatrix<double>;
template struct QMatrix<long double>;
template QMatrix<double> assemble_ex_ctbc<double>(const Parameters<double>&,
                                                  const BaseSprings<double>&);
template QMatrix<long double> assemble_ex_ctbc<long double>(const Parameters<long double>&,
                                                            const BaseSprings<long double>&);
template QMatrix<double> assemble_ex_ctbc<double>(const Parameters<double>&);
template QMatrix<long double> assemble_ex_ctbc<long double>(const Parameters<long double>&);

}  // namespace perpgyro
