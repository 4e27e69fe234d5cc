// perpgyro: eigenfrequency branches of the perpendicular gyroscope (Madine & Colquitt,
// Phil. Trans. R. Soc. A 382 (2024) 20230358). Umbrella header.
#pragma once

#include "asymptotes.hpp"
#include "base.hpp"
#include "critical.hpp"
#include "crossings.hpp"
#include "dual.hpp"
#include "ex_ctbc.hpp"
#include "frame.hpp"
#include "gyroscopic.hpp"
#include "hermitian.hpp"
#include "junction.hpp"
#include "modes.hpp"
#include "parallel.hpp"
#include "parameters.hpp"
#include "plate_field.hpp"
#include "plate_stiffness.hpp"
#include "q_matrix.hpp"
#include "roots.hpp"
#include "sensitivity.hpp"
#include "spinner.hpp"
#include "status.hpp"
#include "sweep.hpp"
#include "tip_modes.hpp"
#include <perpgyro/version.hpp>
