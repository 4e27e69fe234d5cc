// Part of perpgyro::compiled: instantiations that PERPGYRO_EXTERN_TEMPLATES declares `extern`
// (see solve/model_solver.hpp), compiled once here instead of in every file that uses them.
// Split over several files so that a parallel build compiles them side by side.
#include <perpgyro/solve/model_solver.hpp>

namespace perpgyro {

template void Parameters<double>::validate() const;
template Matrix6<double> angled_tip_flexibility(const Parameters<double>&,
                                                const BaseSprings<double>&);
template Matrix6<long double> angled_tip_flexibility(const Parameters<long double>&,
                                                     const BaseSprings<long double>&);
template std::string ParameterSpec<double>::range() const;
template class ModelSolver<double, Model::perpendicular>;
template class ModelSolver<double, Model::ex_ctbc>;
template class ModelSolver<double, Model::parallel>;
template SpectralData<double, 6> gyroscopic_spectral_data<double, 6, long double>(
    Eigen::Matrix<long double, 6, 6>, const Eigen::Matrix<long double, 6, 1>&, int, int,
    long double, const Eigen::Matrix<double, 6, 6>*);
template SpectralData<double, 5> gyroscopic_spectral_data<double, 5, long double>(
    Eigen::Matrix<long double, 5, 5>, const Eigen::Matrix<long double, 5, 1>&, int, int,
    long double, const Eigen::Matrix<double, 5, 5>*);

}  // namespace perpgyro
