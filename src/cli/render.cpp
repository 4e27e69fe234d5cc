#include "render.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "options.hpp"

#if defined(PERPGYRO_HAVE_RSVG)
#include <cairo-pdf.h>
#include <cairo.h>
#include <dlfcn.h>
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

// librsvg and cairo are loaded when a PNG or PDF is first drawn, not at start-up: with their
// dependencies they are about 40 shared libraries, whose loading took most of the time of a
// short run (15 ms of a --version). The headers give the types; dlsym the functions.
struct Renderer {
#define PERPGYRO_RENDER_FUNCTIONS(X)                                                           \
  X(rsvg_handle_new_from_data) X(rsvg_handle_get_intrinsic_size_in_pixels)                     \
  X(rsvg_handle_render_document) X(g_error_free) X(g_object_unref)                             \
  X(cairo_image_surface_create) X(cairo_pdf_surface_create_for_stream) X(cairo_create)         \
  X(cairo_set_source_rgb) X(cairo_paint) X(cairo_scale) X(cairo_destroy)                       \
  X(cairo_surface_write_to_png_stream) X(cairo_surface_finish) X(cairo_surface_status)         \
  X(cairo_surface_destroy) X(cairo_status_to_string)
#define PERPGYRO_DECLARE(name) decltype(&::name) name = nullptr; /* NOLINT(bugprone-macro-parentheses): a declarator */
  PERPGYRO_RENDER_FUNCTIONS(PERPGYRO_DECLARE)
#undef PERPGYRO_DECLARE

  Renderer() {
    // the library and its dependencies (cairo, glib), kept for the life of the process
    void* lib = ::dlopen(PERPGYRO_RSVG_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (!lib) fail(std::string("cannot load ") + PERPGYRO_RSVG_SONAME + ": " + ::dlerror());
#define PERPGYRO_LOAD(name)                                                                    \
  name = reinterpret_cast<decltype(name)>(::dlsym(lib, #name));                                \
  if (!name) /* NOLINT(bugprone-macro-parentheses): a name */ fail(std::string(PERPGYRO_RSVG_SONAME " has no ") + #name);
    PERPGYRO_RENDER_FUNCTIONS(PERPGYRO_LOAD)
#undef PERPGYRO_LOAD
  }
};

const Renderer& renderer() {
  static const Renderer r;  // loaded once; a failure is thrown to the caller each time
  return r;
}
#undef PERPGYRO_RENDER_FUNCTIONS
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
  const Renderer& f = renderer();
  GError* error = nullptr;
  RsvgHandle* handle = f.rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()),
                                                 svg.size(), &error);
  if (!handle) {
    const std::string m = error ? error->message : "unreadable SVG";
    if (error) f.g_error_free(error);
    fail(m);
  }
  gdouble width = 0, height = 0;
  if (!f.rsvg_handle_get_intrinsic_size_in_pixels(handle, &width, &height) || !(width > 0) ||
      !(height > 0)) {
    f.g_object_unref(handle);
    fail("the drawing has no size");
  }
  std::string out;
  const bool png = format == PlotFormat::png;
  cairo_surface_t* surface =
      png ? f.cairo_image_surface_create(CAIRO_FORMAT_ARGB32,
                                       static_cast<int>(std::ceil(width * png_scale)),
                                       static_cast<int>(std::ceil(height * png_scale)))
          : f.cairo_pdf_surface_create_for_stream(append, &out, width * 0.75, height * 0.75);
  cairo_t* cr = f.cairo_create(surface);
  if (png) {  // an opaque white page, as the SVG shows in a browser
    f.cairo_set_source_rgb(cr, 1, 1, 1);
    f.cairo_paint(cr);
    f.cairo_scale(cr, png_scale, png_scale);
  } else {
    f.cairo_scale(cr, 0.75, 0.75);
  }
  const RsvgRectangle viewport = {0, 0, width, height};
  const bool drawn = f.rsvg_handle_render_document(handle, cr, &viewport, &error);
  f.cairo_destroy(cr);
  f.g_object_unref(handle);
  if (drawn && png) f.cairo_surface_write_to_png_stream(surface, append, &out);
  f.cairo_surface_finish(surface);  // the PDF is written out here
  const cairo_status_t status = f.cairo_surface_status(surface);
  f.cairo_surface_destroy(surface);
  if (!drawn) {
    const std::string m = error ? error->message : "the drawing could not be rendered";
    if (error) f.g_error_free(error);
    fail(m);
  }
  if (status != CAIRO_STATUS_SUCCESS) fail(f.cairo_status_to_string(status));
  return out;
#else
  (void)svg;
  throw std::runtime_error("--plot: built without librsvg and cairo");
#endif
}

}  // namespace perpgyro::cli
