// Stable include path: the solvers, the Ω grid and the sweeps.
#pragma once

#include <perpgyro/solve/sweep.hpp>
