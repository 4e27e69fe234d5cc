// Part of perpgyro::compiled: the solver of beams with mass in its working precision (see
// solve/model_solver.hpp), with the frame it counts on, the LDLᴴ factors of the count, and the
// fields along the beams.
#include <perpgyro/analysis/massive_fields.hpp>
#include <perpgyro/solve/massive.hpp>

namespace perpgyro {

namespace detail {
template class HermitianLdl<std::complex<long double>, 6>;
template class HermitianLdl<std::complex<long double>, 5>;
template class HermitianLdl<long double, 6>;
}  // namespace detail

template class MassiveFrame<long double>;
template FrameCount<long double> frame_count(const MassiveFrame<long double>&, long double,
                                             long double);
template class MassiveFrame<double>;
template FrameCount<double> frame_count(const MassiveFrame<double>&, double, double);
template double root_rounding(const MassiveFrame<double>&, double, double, double);
template class MassiveSolver<double, long double>;
template MassiveMode<double> massive_mode(const MassiveSolver<double>&, double, double, int, Status);
template std::vector<MassiveMode<double>> massive_modes(const MassiveSolver<double>&,
                                                        const MassiveSpectrum<double>&);

}  // namespace perpgyro
