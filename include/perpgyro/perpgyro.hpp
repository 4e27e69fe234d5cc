// perpgyro: eigenfrequency branches of the perpendicular gyroscope (Madine & Colquitt,
// Phil. Trans. R. Soc. A 382 (2024) 20230358). Umbrella header.
#pragma once

#include "base.hpp"
#include "ex_ctbc.hpp"
#include "frame.hpp"
#include "gyroscopic.hpp"
#include "hermitian.hpp"
#include "junction.hpp"
#include "modes.hpp"
#include "parallel.hpp"
#include "parameters.hpp"
#include "plate_field.hpp"
#include "q_matrix.hpp"
#include "roots.hpp"
#include "spinner.hpp"
#include "status.hpp"
#include "sweep.hpp"
#include <perpgyro/version.hpp>
