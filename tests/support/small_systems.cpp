// See small_systems.hpp.
#include "small_systems.hpp"

namespace perpgyro {

template class GyroscopicSolver<double, 3>;
template class GyroscopicSolver<double, 4>;
template SpectralData<double, 3> gyroscopic_spectral_data<double, 3, long double>(
    Eigen::Matrix<long double, 3, 3>, const Eigen::Matrix<long double, 3, 1>&, int, int,
    long double, const Eigen::Matrix<double, 3, 3>*);
template SpectralData<double, 4> gyroscopic_spectral_data<double, 4, long double>(
    Eigen::Matrix<long double, 4, 4>, const Eigen::Matrix<long double, 4, 1>&, int, int,
    long double, const Eigen::Matrix<double, 4, 4>*);

}  // namespace perpgyro
