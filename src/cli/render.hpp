// The formats --plot writes, chosen by the file's extension: the SVG the commands draw, or
// that drawing rendered to PNG or PDF by librsvg and cairo.
#pragma once

#include <string>
#include <string_view>

namespace perpgyro::cli {

enum class PlotFormat { svg, png, pdf };

/// The format of a --plot path: .png and .pdf (any case) those, .svg or no extension (a
/// device such as /dev/null) SVG. Throws UsageError on any other extension, or on .png/.pdf
/// when the tool was built without librsvg and cairo.
PlotFormat plot_format(const std::string& path);

/// PNG pixels per SVG pixel (user unit): 2, about 190 dpi for the drawings' 96-dpi units.
inline constexpr double png_scale = 2;

/// `svg` rendered as `format` (svg: unchanged). PNG at png_scale, PDF at the drawing's size in
/// points (one SVG pixel is 0.75 pt). Throws std::runtime_error if the renderer fails.
std::string render(std::string_view svg, PlotFormat format);

}  // namespace perpgyro::cli
