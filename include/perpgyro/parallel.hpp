// Stable include path: the parallel gyroscope and its solver, ParallelSolver.
#pragma once

#include <perpgyro/model/parallel.hpp>
#include <perpgyro/solve/model_solver.hpp>
