#include "render.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "options.hpp"

#if defined(PERPGYRO_HAVE_RSVG)
#include <cairo-pdf.h>
#include <cairo.h>
#include <librsvg/rsvg.h>
#endif

namespace perpgyro::cli {

namespace {

std::string extension(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash) ||
      dot == (slash == std::string::npos ? 0 : slash + 1))  // a hidden file's leading dot
    return "";
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

#if defined(PERPGYRO_HAVE_RSVG)
cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error("--plot: rendering failed: " + what);
}
#endif

}  // namespace

PlotFormat plot_format(const std::string& path) {
  const std::string e = extension(path);
  if (e.empty() || e == "svg") return PlotFormat::svg;
  if (e != "png" && e != "pdf")
    throw UsageError("--plot writes .svg, .png or .pdf, chosen by the extension; got '" + path +
                     "'");
#if !defined(PERPGYRO_HAVE_RSVG)
  throw UsageError("--plot: this perpgyro was built without librsvg and cairo, so it writes "
                   "SVG only; got '" + path + "'");
#endif
  return e == "png" ? PlotFormat::png : PlotFormat::pdf;
}

std::string render(std::string_view svg, PlotFormat format) {
  if (format == PlotFormat::svg) return std::string(svg);
#if defined(PERPGYRO_HAVE_RSVG)
  GError* error = nullptr;
  RsvgHandle* handle = rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()),
                                                 svg.size(), &error);
  if (!handle) {
    const std::string m = error ? error->message : "unreadable SVG";
    if (error) g_error_free(error);
    fail(m);
  }
  gdouble width = 0, height = 0;
  if (!rsvg_handle_get_intrinsic_size_in_pixels(handle, &width, &height) || !(width > 0) ||
      !(height > 0)) {
    g_object_unref(handle);
    fail("the drawing has no size");
  }
  std::string out;
  const bool png = format == PlotFormat::png;
  cairo_surface_t* surface =
      png ? cairo_image_surface_create(CAIRO_FORMAT_ARGB32,
                                       static_cast<int>(std::ceil(width * png_scale)),
                                       static_cast<int>(std::ceil(height * png_scale)))
          : cairo_pdf_surface_create_for_stream(append, &out, width * 0.75, height * 0.75);
  cairo_t* cr = cairo_create(surface);
  if (png) {  // an opaque white page, as the SVG shows in a browser
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_scale(cr, png_scale, png_scale);
  } else {
    cairo_scale(cr, 0.75, 0.75);
  }
  const RsvgRectangle viewport = {0, 0, width, height};
  const bool drawn = rsvg_handle_render_document(handle, cr, &viewport, &error);
  cairo_destroy(cr);
  g_object_unref(handle);
  if (drawn && png) cairo_surface_write_to_png_stream(surface, append, &out);
  cairo_surface_finish(surface);  // the PDF is written out here
  const cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (!drawn) {
    const std::string m = error ? error->message : "the drawing could not be rendered";
    if (error) g_error_free(error);
    fail(m);
  }
  if (status != CAIRO_STATUS_SUCCESS) fail(cairo_status_to_string(status));
  return out;
#else
  (void)svg;
  throw std::runtime_error("--plot: built without librsvg and cairo");
#endif
}

}  // namespace perpgyro::cli
