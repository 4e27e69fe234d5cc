// The solver instantiations that the project's own targets declare `extern`
// (PERPGYRO_EXTERN_TEMPLATES, see roots.hpp), compiled once here instead of in every test.
#include <perpgyro/ex_ctbc.hpp>
#include <perpgyro/parallel.hpp>
#include <perpgyro/roots.hpp>

namespace perpgyro {

template SpectralData<double, 6> spectral_data<double>(const Parameters<double>&);
template SpectralData<double, 6> ex_ctbc_spectral_data<double>(const Parameters<double>&);
template SpectralData<double, 5> parallel_spectral_data<double>(const Parameters<double>&);
template class GyroscopicSolver<double, 6>;
template class GyroscopicSolver<double, 5>;

}  // namespace perpgyro
