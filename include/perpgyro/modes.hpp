// Stable include path: mode shapes of the perpendicular gyroscope, ModeShapes.
#pragma once

#include <perpgyro/analysis/modes.hpp>
