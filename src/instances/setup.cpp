// Part of perpgyro::compiled: instantiations that PERPGYRO_EXTERN_TEMPLATES declares `extern`
// (see solve/model_solver.hpp), compiled once here instead of in every file that uses them.
// Split over several files so that a parallel build compiles them side by side.
#include <perpgyro/solve/model_solver.hpp>

namespace perpgyro {

template class ModelSolver<double, Model::perpendicular>;
template class ModelSolver<double, Model::ex_ctbc>;
template class ModelSolver<double, Model::parallel>;

}  // namespace perpgyro
