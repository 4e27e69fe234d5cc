// Part of perpgyro::compiled: instantiations that PERPGYRO_EXTERN_TEMPLATES declares `extern`
// (see solve/model_solver.hpp), compiled once here instead of in every file that uses them.
// Split over several files so that a parallel build compiles them side by side.
#include <perpgyro/analysis/asymptotes.hpp>
#include <perpgyro/analysis/critical.hpp>

namespace perpgyro {

namespace detail {
template std::array<long double, 4> locked_corrections(const GyroscopicSystem<long double, 6>&);
template std::array<long double, 3> locked_corrections(const GyroscopicSystem<long double, 5>&);
}  // namespace detail

template CriticalSpeeds<double, 6> critical_speeds(const Solver<double>&, double);
template CriticalSpeeds<double, 6> critical_speeds(const ExCtbcSolver<double>&, double);
template CriticalSpeeds<double, 5> critical_speeds(const ParallelSolver<double>&, double);

}  // namespace perpgyro
