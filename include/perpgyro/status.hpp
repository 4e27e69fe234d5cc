// Stable include path: the per-point Status of every result.
#pragma once

#include <perpgyro/solve/status.hpp>
