// The third part of the shared instantiations (see solvers.cpp): critical speeds, the models'
// systems in extended precision, and the sensitivities.
#include <perpgyro/critical.hpp>
#include <perpgyro/sensitivity.hpp>

namespace perpgyro {

template GyroscopicSystem<long double, 6> perpendicular_system<long double>(
    const Parameters<double>&);
template GyroscopicSystem<long double, 6> ex_ctbc_system<long double>(const Parameters<double>&);
template GyroscopicSystem<long double, 5> parallel_system<long double>(const Parameters<double>&);
template CriticalSpeeds<double, 6> critical_speeds(const Solver<double>&, double);
template CriticalSpeeds<double, 6> critical_speeds(const ExCtbcSolver<double>&, double);
template CriticalSpeeds<double, 5> critical_speeds(const ParallelSolver<double>&, double);
template class SensitivitySolver<Solver<double>>;
template class SensitivitySolver<ExCtbcSolver<double>>;
template class SensitivitySolver<ParallelSolver<double>>;

}  // namespace perpgyro
