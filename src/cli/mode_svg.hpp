// Drawings of mode shapes: the deformed L-frame with its tip orbit (one panel per mode), and
// the plate's deflection as colour maps over a sequence of phases.
#pragma once

#include <perpgyro/analysis/massive_fields.hpp>
#include <perpgyro/plate/field.hpp>
#include <string>
#include <vector>

#include "options.hpp"

namespace perpgyro::cli {

/// One panel per mode: undeformed (grey) and deformed L-frame in a 3-D projection, the tip's
/// orbit with an arrow for its sense, and a caption with ω and the whirl.
/// `units`: the unit of ω in the captions.
std::string modes_svg(const Parameters<double>& p, const std::vector<Mode<double>>& modes,
                      const std::string& title, const std::string& desc,
                      Units units = Units::rad_s);
/// The same for beams with mass, from their exact fields (docs/equations.md §26.9).
std::string modes_svg(const Parameters<double>& p, const std::vector<MassiveMode<double>>& modes,
                      const std::string& title, const std::string& desc,
                      Units units = Units::rad_s);

/// `frames` colour maps of Re[u_p e^{iωt}] at ωt = 2πk/frames, one colour scale for all,
/// the Z-beam's direction marked (seen from above, at the junction angle given in degrees).
std::string plate_svg(const PlateField<double>& f, int frames, const std::string& title,
                      const std::string& desc, double junction_angle = 90);

/// The same as one animated disc: SMIL animations of the cells' colour through the `frames`
/// phases (discrete keyframes, one period in 3 s), the crest ring moving with them. Colours
/// are quantised to 31 levels and neighbouring cells of a ring with the same colours in every
/// frame merged, to keep the file small.
std::string plate_animation_svg(const PlateField<double>& f, int frames, const std::string& title,
                                const std::string& desc, double junction_angle = 90);

}  // namespace perpgyro::cli
