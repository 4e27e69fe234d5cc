// Part of perpgyro::compiled: instantiations that PERPGYRO_EXTERN_TEMPLATES declares `extern`
// (see solve/model_solver.hpp), compiled once here instead of in every file that uses them.
// Split over several files so that a parallel build compiles them side by side.
#include <perpgyro/analysis/modes.hpp>
#include <perpgyro/analysis/tip_modes.hpp>

namespace perpgyro {

template class ModeShapes<double>;
template class TipModes<double, 6>;
template class TipModes<double, 5>;
template TipModes<double, 6> model_tip_modes<Model::perpendicular, double>(
    const Parameters<double>&, const BaseSprings<long double>&);
template TipModes<double, 6> model_tip_modes<Model::ex_ctbc, double>(
    const Parameters<double>&, const BaseSprings<long double>&);
template TipModes<double, 5> model_tip_modes<Model::parallel, double>(
    const Parameters<double>&, const BaseSprings<long double>&);

}  // namespace perpgyro
