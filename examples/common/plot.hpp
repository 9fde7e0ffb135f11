#pragma once
/// @file
/// A small line plot written to PNG with cairo: axes with ticks, one or more series (lines with
/// optional point markers and an optional shaded band, e.g. mean +- standard error), optional
/// vertical markers and a legend. For the example programs' curves (cumulative MI, learning
/// curves over seeds).

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <udil/core/errors.hpp>

#include "common/render.hpp"

namespace udil::examples {

/// One curve of a plot.
struct PlotSeries {
  std::vector<double> x;               ///< Abscissae (same length as y).
  std::vector<double> y;               ///< Ordinates.
  std::string label;                   ///< Legend text (empty: not in the legend).
  Color color{0.12, 0.35, 0.70, 1.0};  ///< Line and marker colour.
  bool markers = true;                 ///< Draw a dot at every point.
  std::vector<double> lower;           ///< Band's lower edge at each x (empty: no band).
  std::vector<double> upper;           ///< Band's upper edge at each x (empty: no band).
  double band_opacity = 0.2;           ///< Opacity of the band's fill, in the series' colour.
};

/// A vertical line at x, e.g. a selected elbow.
struct PlotMarker {
  double x = 0.0;                      ///< Position on the x axis.
  std::string label;                   ///< Text beside the line.
  Color color{0.80, 0.15, 0.15, 1.0};  ///< Line colour.
};

/// A line plot: what to draw and the picture size.
struct LinePlot {
  std::string title;                ///< Text above the plot.
  std::string x_label;              ///< Text under the x axis.
  std::string y_label;              ///< Text left of the y axis.
  std::vector<PlotSeries> series;   ///< The curves.
  std::vector<PlotMarker> markers;  ///< Vertical lines.
  int width = 720;                  ///< Picture width, pixels.
  int height = 460;                 ///< Picture height, pixels.
};

namespace detail {

// About five "nice" tick positions (1, 2 or 5 times a power of ten) covering [lo, hi].
inline std::vector<double> nice_ticks(double lo, double hi) {
  const double span = hi - lo;
  const double raw = span / 5.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double frac = raw / power;
  const double step = (frac < 1.5 ? 1.0 : frac < 3.5 ? 2.0 : frac < 7.5 ? 5.0 : 10.0) * power;
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * span; t += step)
    ticks.push_back(std::abs(t) < 1e-12 * span ? 0.0 : t);
  return ticks;
}

inline std::string tick_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

}  // namespace detail

/// Draws `plot` and writes it to the PNG file `path`; bands are drawn under all lines and
/// included in the y range. Throws InvalidArgument for a series whose y, lower or upper (when
/// given) differ in length from x, a band opacity outside [0, 1], or nothing finite to plot;
/// FileError when the file cannot be written.
inline void write_line_plot_png(const std::string& path, const LinePlot& plot) {
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  const auto has_band = [](const PlotSeries& s) { return !s.lower.empty() || !s.upper.empty(); };
  for (const PlotSeries& s : plot.series) {
    const auto check_length = [&](const std::vector<double>& v, const char* what) {
      if (v.size() != s.x.size())
        throw InvalidArgument("write_line_plot_png: series '" + s.label + "' has " +
                              std::to_string(s.x.size()) + " x values but " +
                              std::to_string(v.size()) + " " + what + " values");
    };
    check_length(s.y, "y");
    if (has_band(s)) {
      check_length(s.lower, "lower");
      check_length(s.upper, "upper");
      if (!(s.band_opacity >= 0.0 && s.band_opacity <= 1.0))
        throw InvalidArgument("write_line_plot_png: series '" + s.label + "' has band opacity " +
                              std::to_string(s.band_opacity) + ", not in [0, 1]");
    }
    const auto extend = [&](double x, double y) {
      if (!std::isfinite(x) || !std::isfinite(y)) return;
      x_lo = std::min(x_lo, x);
      x_hi = std::max(x_hi, x);
      y_lo = std::min(y_lo, y);
      y_hi = std::max(y_hi, y);
    };
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      extend(s.x[i], s.y[i]);
      if (has_band(s)) {
        extend(s.x[i], s.lower[i]);
        extend(s.x[i], s.upper[i]);
      }
    }
  }
  if (!(x_lo <= x_hi))
    throw InvalidArgument("write_line_plot_png: nothing finite to plot in " + path);
  if (x_hi - x_lo <= 0.0) x_hi = x_lo + 1.0;
  if (y_hi - y_lo <= 0.0) y_hi = y_lo + 1.0;
  const double y_pad = 0.05 * (y_hi - y_lo);
  y_lo -= y_pad;
  y_hi += y_pad;

  const auto surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, plot.width, plot.height),
      &cairo_surface_destroy);
  const auto cr_owner = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>(
      cairo_create(surface.get()), &cairo_destroy);
  cairo_t* cr = cr_owner.get();
  const double left = 80, right = 24, top = 44, bottom = 60;
  const double pw = plot.width - left - right, ph = plot.height - top - bottom;
  const auto px = [&](double x) { return left + (x - x_lo) / (x_hi - x_lo) * pw; };
  const auto py = [&](double y) { return top + (1.0 - (y - y_lo) / (y_hi - y_lo)) * ph; };
  const auto color = [&](const Color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); };
  const auto text = [&](double x, double y, const std::string& s, double size, double align_x) {
    cairo_set_font_size(cr, size);
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    cairo_move_to(cr, x - align_x * e.width, y);
    cairo_show_text(cr, s.c_str());
  };

  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

  // Grid, ticks and tick labels.
  cairo_set_line_width(cr, 1.0);
  for (const double t : detail::nice_ticks(x_lo, x_hi)) {
    color({0.88, 0.88, 0.88, 1});
    cairo_move_to(cr, px(t), top);
    cairo_line_to(cr, px(t), top + ph);
    cairo_stroke(cr);
    color({0.2, 0.2, 0.2, 1});
    text(px(t), top + ph + 18, detail::tick_text(t), 12, 0.5);
  }
  for (const double t : detail::nice_ticks(y_lo, y_hi)) {
    color({0.88, 0.88, 0.88, 1});
    cairo_move_to(cr, left, py(t));
    cairo_line_to(cr, left + pw, py(t));
    cairo_stroke(cr);
    color({0.2, 0.2, 0.2, 1});
    text(left - 8, py(t) + 4, detail::tick_text(t), 12, 1.0);
  }
  color({0.1, 0.1, 0.1, 1});
  cairo_rectangle(cr, left, top, pw, ph);
  cairo_stroke(cr);
  text(left + pw / 2, plot.height - 16, plot.x_label, 14, 0.5);
  text(left + pw / 2, 26, plot.title, 16, 0.5);
  cairo_save(cr);
  cairo_translate(cr, 22, top + ph / 2);
  cairo_rotate(cr, -std::numbers::pi / 2);
  text(0, 0, plot.y_label, 14, 0.5);
  cairo_restore(cr);

  // Clip the data to the plot area.
  cairo_save(cr);
  cairo_rectangle(cr, left, top, pw, ph);
  cairo_clip(cr);
  for (const PlotMarker& m : plot.markers) {
    color(m.color);
    const double dash[] = {6.0, 4.0};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_line_width(cr, 1.5);
    cairo_move_to(cr, px(m.x), top);
    cairo_line_to(cr, px(m.x), top + ph);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    text(px(m.x) + 6, top + 16, m.label, 12, 0.0);
  }
  // Bands first, so that no fill covers a line. A band is one polygon per run of points whose x,
  // lower and upper are all finite: along the upper edge, then back along the lower one.
  for (const PlotSeries& s : plot.series) {
    if (!has_band(s)) continue;
    color({s.color.r, s.color.g, s.color.b, s.band_opacity});
    const auto finite = [&](std::size_t i) {
      return std::isfinite(s.x[i]) && std::isfinite(s.lower[i]) && std::isfinite(s.upper[i]);
    };
    for (std::size_t begin = 0; begin < s.x.size();) {
      if (!finite(begin)) {
        ++begin;
        continue;
      }
      std::size_t end = begin;
      while (end < s.x.size() && finite(end)) ++end;
      cairo_new_path(cr);  // text drawing leaves a current point behind
      for (std::size_t i = begin; i < end; ++i) cairo_line_to(cr, px(s.x[i]), py(s.upper[i]));
      for (std::size_t i = end; i-- > begin;) cairo_line_to(cr, px(s.x[i]), py(s.lower[i]));
      cairo_close_path(cr);
      cairo_fill(cr);
      begin = end;
    }
  }
  for (const PlotSeries& s : plot.series) {
    color(s.color);
    cairo_set_line_width(cr, 2.0);
    bool pen_down = false;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        pen_down = false;
        continue;
      }
      if (pen_down)
        cairo_line_to(cr, px(s.x[i]), py(s.y[i]));
      else
        cairo_move_to(cr, px(s.x[i]), py(s.y[i]));
      pen_down = true;
    }
    cairo_stroke(cr);
    if (s.markers)
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
        cairo_arc(cr, px(s.x[i]), py(s.y[i]), 3.5, 0, 2 * std::numbers::pi);
        cairo_fill(cr);
      }
  }
  cairo_restore(cr);

  // Legend, top left inside the plot area.
  double legend_y = top + 36;
  for (const PlotSeries& s : plot.series) {
    if (s.label.empty()) continue;
    if (has_band(s)) {
      color({s.color.r, s.color.g, s.color.b, s.band_opacity});
      cairo_rectangle(cr, left + 12, legend_y - 10, 24, 12);
      cairo_fill(cr);
    }
    color(s.color);
    cairo_set_line_width(cr, 2.0);
    cairo_move_to(cr, left + 12, legend_y - 4);
    cairo_line_to(cr, left + 36, legend_y - 4);
    cairo_stroke(cr);
    color({0.1, 0.1, 0.1, 1});
    text(left + 42, legend_y, s.label, 12, 0.0);
    legend_y += 18;
  }

  cairo_surface_flush(surface.get());
  if (cairo_surface_write_to_png(surface.get(), path.c_str()) != CAIRO_STATUS_SUCCESS)
    throw FileError(path, "could not write the PNG file");
}

}  // namespace udil::examples
