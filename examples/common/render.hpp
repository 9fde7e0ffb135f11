#pragma once
/// @file
/// Drawing for the example environments: a cairo canvas addressed in world coordinates (y up),
/// with filled and stroked polygons and circles, lines, text, PNG output and raw RGB frames for
/// the animation writers in animation.hpp.

#include <cairo.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <udil/core/errors.hpp>

namespace udil::examples {

/// An RGBA colour, each channel in [0, 1].
struct Color {
  double r = 0.0;  ///< Red.
  double g = 0.0;  ///< Green.
  double b = 0.0;  ///< Blue.
  double a = 1.0;  ///< Opacity (1 = opaque).
};

/// The world rectangle a canvas shows. The mapping keeps the aspect ratio (no stretching) and
/// centres the rectangle when the canvas' aspect differs.
struct WorldView {
  double x_min = -1.0;  ///< Left edge, world units.
  double x_max = 1.0;   ///< Right edge, world units.
  double y_min = -1.0;  ///< Bottom edge, world units.
  double y_max = 1.0;   ///< Top edge, world units.
};

/// An RGB24 cairo image with a world-to-pixel transform (world y points up, pixel y down).
class Canvas {
 public:
  /// A `width` x `height` pixel canvas showing `view`. Throws InvalidArgument on empty sizes.
  Canvas(int width, int height, const WorldView& view) : width_(width), height_(height) {
    if (width <= 0 || height <= 0)
      throw InvalidArgument("Canvas: width and height must be positive, got " +
                            std::to_string(width) + " x " + std::to_string(height));
    if (!(view.x_max > view.x_min) || !(view.y_max > view.y_min))
      throw InvalidArgument("Canvas: the world view must have x_max > x_min and y_max > y_min");
    surface_.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
    if (cairo_surface_status(surface_.get()) != CAIRO_STATUS_SUCCESS)
      throw InvalidArgument("Canvas: cairo could not create a " + std::to_string(width) + " x " +
                            std::to_string(height) + " image");
    cr_.reset(cairo_create(surface_.get()));
    scale_ = std::min(width / (view.x_max - view.x_min), height / (view.y_max - view.y_min));
    offset_x_ = 0.5 * width - scale_ * 0.5 * (view.x_min + view.x_max);
    offset_y_ = 0.5 * height + scale_ * 0.5 * (view.y_min + view.y_max);
    cairo_set_line_join(cr_.get(), CAIRO_LINE_JOIN_ROUND);
  }

  /// Width in pixels.
  int width() const noexcept { return width_; }
  /// Height in pixels.
  int height() const noexcept { return height_; }
  /// Pixels per world unit.
  double scale() const noexcept { return scale_; }

  /// The pixel position of a world point.
  Eigen::Vector2d to_pixels(const Eigen::Vector2d& world) const noexcept {
    return {offset_x_ + scale_ * world.x(), offset_y_ - scale_ * world.y()};
  }

  /// Fill the whole canvas with one colour.
  void clear(const Color& color) {
    set_color(color);
    cairo_paint(cr_.get());
  }

  /// Fill a polygon given by its world-coordinate vertices (at least 3).
  void fill_polygon(std::span<const Eigen::Vector2d> points, const Color& color) {
    if (!polygon_path(points)) return;
    set_color(color);
    cairo_fill(cr_.get());
  }

  /// Outline a closed polygon; `line_width` in pixels.
  void stroke_polygon(std::span<const Eigen::Vector2d> points, const Color& color,
                      double line_width = 1.0) {
    if (!polygon_path(points)) return;
    stroke(color, line_width);
  }

  /// Fill a circle (centre in world units, radius in world units).
  void fill_circle(const Eigen::Vector2d& centre, double radius, const Color& color) {
    circle_path(centre, radius);
    set_color(color);
    cairo_fill(cr_.get());
  }

  /// Outline a circle; `line_width` in pixels.
  void stroke_circle(const Eigen::Vector2d& centre, double radius, const Color& color,
                     double line_width = 1.0) {
    circle_path(centre, radius);
    stroke(color, line_width);
  }

  /// A straight line between two world points; `line_width` in pixels.
  void line(const Eigen::Vector2d& from, const Eigen::Vector2d& to, const Color& color,
            double line_width = 1.0) {
    const Eigen::Vector2d a = to_pixels(from), b = to_pixels(to);
    cairo_move_to(cr_.get(), a.x(), a.y());
    cairo_line_to(cr_.get(), b.x(), b.y());
    stroke(color, line_width);
  }

  /// Text whose baseline starts at pixel (x, y) (pixel coordinates: labels stay put when the
  /// world view changes); `size` in pixels.
  void text(double x, double y, const std::string& s, double size, const Color& color) {
    cairo_select_font_face(cr_.get(), "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                           CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr_.get(), size);
    set_color(color);
    cairo_move_to(cr_.get(), x, y);
    cairo_show_text(cr_.get(), s.c_str());
  }

  /// Write the canvas as a PNG file. Throws FileError when cairo cannot write it.
  void write_png(const std::string& path) const {
    cairo_surface_flush(surface_.get());
    const cairo_status_t status = cairo_surface_write_to_png(surface_.get(), path.c_str());
    if (status != CAIRO_STATUS_SUCCESS)
      throw FileError(path, std::string("cannot write PNG: ") + cairo_status_to_string(status));
  }

  /// The pixels as packed RGB bytes, row by row from the top (width * height * 3 bytes).
  std::vector<std::uint8_t> rgb() const {
    cairo_surface_flush(surface_.get());
    const unsigned char* data = cairo_image_surface_get_data(surface_.get());
    const int stride = cairo_image_surface_get_stride(surface_.get());
    std::vector<std::uint8_t> out(static_cast<std::size_t>(width_) * height_ * 3);
    std::size_t k = 0;
    for (int y = 0; y < height_; ++y) {
      const auto* row =
          reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
      for (int x = 0; x < width_; ++x) {
        const std::uint32_t p = row[x];  // RGB24: 0x00RRGGBB in native endianness
        out[k++] = static_cast<std::uint8_t>((p >> 16) & 0xff);
        out[k++] = static_cast<std::uint8_t>((p >> 8) & 0xff);
        out[k++] = static_cast<std::uint8_t>(p & 0xff);
      }
    }
    return out;
  }

 private:
  struct SurfaceDeleter {
    void operator()(cairo_surface_t* s) const noexcept { cairo_surface_destroy(s); }
  };
  struct ContextDeleter {
    void operator()(cairo_t* c) const noexcept { cairo_destroy(c); }
  };

  void set_color(const Color& c) { cairo_set_source_rgba(cr_.get(), c.r, c.g, c.b, c.a); }

  void stroke(const Color& color, double line_width) {
    set_color(color);
    cairo_set_line_width(cr_.get(), line_width);
    cairo_stroke(cr_.get());
  }

  bool polygon_path(std::span<const Eigen::Vector2d> points) {
    if (points.size() < 3) return false;
    Eigen::Vector2d p = to_pixels(points[0]);
    cairo_move_to(cr_.get(), p.x(), p.y());
    for (std::size_t i = 1; i < points.size(); ++i) {
      p = to_pixels(points[i]);
      cairo_line_to(cr_.get(), p.x(), p.y());
    }
    cairo_close_path(cr_.get());
    return true;
  }

  void circle_path(const Eigen::Vector2d& centre, double radius) {
    const Eigen::Vector2d c = to_pixels(centre);
    cairo_new_sub_path(cr_.get());
    cairo_arc(cr_.get(), c.x(), c.y(), radius * scale_, 0.0, 2.0 * std::numbers::pi);
  }

  int width_;
  int height_;
  double scale_ = 1.0;
  double offset_x_ = 0.0;
  double offset_y_ = 0.0;
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface_;
  std::unique_ptr<cairo_t, ContextDeleter> cr_;
};

/// The corners of a w x h rectangle centred at `centre`, rotated by `angle` (radians, CCW).
inline std::vector<Eigen::Vector2d> rectangle_corners(const Eigen::Vector2d& centre, double w,
                                                      double h, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<Eigen::Vector2d> out;
  out.reserve(4);
  constexpr double signs[4][2] = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  for (const auto& sign : signs) {
    const double x = sign[0] * w, y = sign[1] * h;
    out.emplace_back(centre.x() + c * x - s * y, centre.y() + s * x + c * y);
  }
  return out;
}

}  // namespace udil::examples
