// Stable include path: the Ex-CTBC model and its solver, ExCtbcSolver.
#pragma once

#include <perpgyro/model/ex_ctbc.hpp>
#include <perpgyro/solve/model_solver.hpp>
