// The generic solver at sizes no model has (3 and 4 DOFs), for the tests of the solver on
// synthetic systems: declared `extern` here and compiled once in small_systems.cpp, so that
// the tests that use them do not each instantiate them (tens of seconds each).
#pragma once

#include <perpgyro/solve/gyroscopic.hpp>

namespace perpgyro {

extern template class GyroscopicSolver<double, 3>;
extern template class GyroscopicSolver<double, 4>;
extern template SpectralData<double, 3> gyroscopic_spectral_data<double, 3, long double>(
    Eigen::Matrix<long double, 3, 3>, const Eigen::Matrix<long double, 3, 1>&, int, int,
    long double, const Eigen::Matrix<double, 3, 3>*);
extern template SpectralData<double, 4> gyroscopic_spectral_data<double, 4, long double>(
    Eigen::Matrix<long double, 4, 4>, const Eigen::Matrix<long double, 4, 1>&, int, int,
    long double, const Eigen::Matrix<double, 4, 4>*);

}  // namespace perpgyro
