#include <gtest/gtest.h>

#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>

#include <udil/core/errors.hpp>

#include "common/plot.hpp"

// Fontconfig (used by cairo for text) keeps its caches until exit by design; LeakSanitizer would
// report them. Only read by sanitizer builds.
extern "C" const char* __lsan_default_suppressions() { return "leak:libfontconfig\n"; }

namespace {

using udil::examples::Color;
using udil::examples::LinePlot;
using udil::examples::PlotSeries;

// Number of pixels of the PNG at `path` within 3/255 per channel of `c` (opaque RGB).
int count_pixels_of(const std::string& path, const Color& c) {
  const auto image = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>(
      cairo_image_surface_create_from_png(path.c_str()), &cairo_surface_destroy);
  EXPECT_EQ(cairo_surface_status(image.get()), CAIRO_STATUS_SUCCESS) << path;
  cairo_surface_flush(image.get());
  const unsigned char* data = cairo_image_surface_get_data(image.get());
  const int stride = cairo_image_surface_get_stride(image.get());
  int count = 0;
  for (int y = 0; y < cairo_image_surface_get_height(image.get()); ++y)
    for (int x = 0; x < cairo_image_surface_get_width(image.get()); ++x) {
      std::uint32_t argb;
      std::memcpy(&argb, data + y * stride + 4 * x, 4);
      const double r = ((argb >> 16) & 0xff) / 255.0, g = ((argb >> 8) & 0xff) / 255.0,
                   b = (argb & 0xff) / 255.0;
      if (std::abs(r - c.r) < 3.5 / 255 && std::abs(g - c.g) < 3.5 / 255 &&
          std::abs(b - c.b) < 3.5 / 255)
        ++count;
    }
  return count;
}

LinePlot flat_line(bool band) {
  LinePlot plot;
  plot.width = 300;
  plot.height = 200;
  PlotSeries s;
  s.x = {0.0, 1.0, 2.0};
  s.y = {0.0, 0.0, 0.0};
  s.label = "mean";
  s.color = {0.0, 0.0, 1.0, 1.0};
  s.band_opacity = 0.25;
  if (band) {
    s.lower = {-1.0, -1.0, -1.0};
    s.upper = {1.0, 1.0, 1.0};
  }
  plot.series.push_back(s);
  return plot;
}

TEST(PlotBand, FillsBetweenTheEdgesInTheSeriesColour) {
  // Blue at opacity 0.25 over white is (0.75, 0.75, 1). The band spans the whole y range but the
  // 5% padding, so it covers most of the 196 x 96 pixel plot area (less the grid lines drawn
  // under it, the line and the legend); without it, no pixel has that tint.
  const Color tint{0.75, 0.75, 1.0, 1.0};
  const std::string with = testing::TempDir() + "plot_band_with.png";
  const std::string without = testing::TempDir() + "plot_band_without.png";
  udil::examples::write_line_plot_png(with, flat_line(true));
  udil::examples::write_line_plot_png(without, flat_line(false));
  EXPECT_GT(count_pixels_of(with, tint), 196 * 96 / 2);
  EXPECT_EQ(count_pixels_of(without, tint), 0);
  // The line itself stays on top of the band, opaque.
  EXPECT_GT(count_pixels_of(with, {0.0, 0.0, 1.0, 1.0}), 150);
}

TEST(PlotBand, RejectsBadBands) {
  LinePlot plot = flat_line(true);
  plot.series[0].upper.pop_back();
  EXPECT_THROW(udil::examples::write_line_plot_png(testing::TempDir() + "x.png", plot),
               udil::InvalidArgument);
  plot = flat_line(true);
  plot.series[0].lower.clear();
  EXPECT_THROW(udil::examples::write_line_plot_png(testing::TempDir() + "x.png", plot),
               udil::InvalidArgument);
  plot = flat_line(true);
  plot.series[0].band_opacity = 1.5;
  EXPECT_THROW(udil::examples::write_line_plot_png(testing::TempDir() + "x.png", plot),
               udil::InvalidArgument);
}

}  // namespace
