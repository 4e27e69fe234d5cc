// Part of perpgyro::compiled: the analyses of beams with mass (see solve/model_solver.hpp):
// asymptotes, sensitivities and branch slopes, critical speeds. Apart from massive.cpp so that
// a parallel build compiles the two side by side.
#include <perpgyro/analysis/massive_asymptotes.hpp>
#include <perpgyro/analysis/massive_critical.hpp>
#include <perpgyro/analysis/massive_sensitivity.hpp>

namespace perpgyro {

template MassiveAsymptotes<double> massive_asymptotes(const MassiveSolver<double>&, int, double);
template RootSensitivity<double> massive_sensitivity(const MassiveSolver<double>&, double, double,
                                                     Status, int);
template std::vector<double> branch_slopes(const MassiveBranches<double>&,
                                           const MassiveSpectrum<double>&);
template MassiveCriticalSpeeds<double> massive_critical_speeds(const MassiveSolver<double>&, double,
                                                               int, int, double);

}  // namespace perpgyro
