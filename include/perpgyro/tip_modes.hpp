// Stable include path: mode shapes of the Ex-CTBC and parallel models.
#pragma once

#include <perpgyro/analysis/tip_modes.hpp>
