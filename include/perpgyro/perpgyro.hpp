// perpgyro: eigenfrequency branches of the perpendicular gyroscope (Madine & Colquitt,
// Phil. Trans. R. Soc. A 382 (2024) 20230358). Umbrella header.
#pragma once

#include <perpgyro/analysis/asymptotes.hpp>
#include <perpgyro/model/base.hpp>
#include <perpgyro/analysis/critical.hpp>
#include <perpgyro/analysis/crossings.hpp>
#include <perpgyro/analysis/dual.hpp>
#include <perpgyro/model/ex_ctbc.hpp>
#include <perpgyro/reference/frame.hpp>
#include <perpgyro/solve/gyroscopic.hpp>
#include <perpgyro/solve/massive.hpp>
#include <perpgyro/reference/hermitian.hpp>
#include <perpgyro/model/junction.hpp>
#include <perpgyro/model/massive_frame.hpp>
#include <perpgyro/model/member.hpp>
#include <perpgyro/analysis/modes.hpp>
#include <perpgyro/model/parallel.hpp>
#include <perpgyro/model/parameters.hpp>
#include <perpgyro/plate/field.hpp>
#include <perpgyro/plate/stiffness.hpp>
#include <perpgyro/model/q_matrix.hpp>
#include <perpgyro/solve/model_solver.hpp>
#include <perpgyro/analysis/sensitivity.hpp>
#include <perpgyro/model/spinner.hpp>
#include <perpgyro/solve/status.hpp>
#include <perpgyro/solve/sweep.hpp>
#include <perpgyro/analysis/tip_modes.hpp>
#include <perpgyro/version.hpp>
