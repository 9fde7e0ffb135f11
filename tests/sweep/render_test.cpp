#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "common/animation.hpp"
#include "common/render.hpp"

// Fontconfig (used by cairo for text) keeps its caches until exit by design; LeakSanitizer would
// report them. Only read by sanitizer builds.
extern "C" const char* __lsan_default_suppressions() { return "leak:libfontconfig\n"; }

namespace {

using udil::examples::Canvas;
using udil::examples::Color;

TEST(SweepRender, WorldToPixelKeepsAspectAndFlipsY) {
  const Canvas canvas(200, 100, {.x_min = -1, .x_max = 1, .y_min = -1, .y_max = 1});
  // The 2 x 2 world fits the 100-pixel height: 50 pixels per unit, centred horizontally.
  EXPECT_DOUBLE_EQ(canvas.scale(), 50.0);
  EXPECT_TRUE(canvas.to_pixels({0, 0}).isApprox(Eigen::Vector2d(100, 50)));
  EXPECT_TRUE(canvas.to_pixels({1, 1}).isApprox(Eigen::Vector2d(150, 0)));
  EXPECT_TRUE(canvas.to_pixels({-1, -1}).isApprox(Eigen::Vector2d(50, 100)));
}

TEST(SweepRender, FilledShapesColourTheirPixels) {
  Canvas canvas(40, 40, {.x_min = 0, .x_max = 4, .y_min = 0, .y_max = 4});
  canvas.clear({1, 1, 1});
  canvas.fill_circle({1, 1}, 0.5, {1, 0, 0});
  const auto square = udil::examples::rectangle_corners({3, 3}, 1.0, 1.0, 0.0);
  canvas.fill_polygon(square, {0, 0, 1});
  const auto rgb = canvas.rgb();
  const auto pixel = [&](int x, int y) {
    const std::size_t k = (static_cast<std::size_t>(y) * 40 + x) * 3;
    return std::array<int, 3>{rgb[k], rgb[k + 1], rgb[k + 2]};
  };
  EXPECT_EQ(pixel(10, 30), (std::array<int, 3>{255, 0, 0}));  // world (1, 1)
  EXPECT_EQ(pixel(30, 10), (std::array<int, 3>{0, 0, 255}));  // world (3, 3)
  EXPECT_EQ(pixel(30, 30), (std::array<int, 3>{255, 255, 255}));
}

TEST(SweepRender, WritesPngAndGif) {
  Canvas canvas(32, 32, {});
  canvas.clear({0.2, 0.4, 0.6});
  canvas.text(2, 20, "x", 10, {0, 0, 0});
  const std::string png = testing::TempDir() + "sweep_render_test.png";
  canvas.write_png(png);
  std::ifstream in(png, std::ios::binary);
  std::string head(8, '\0');
  in.read(head.data(), 8);
  EXPECT_EQ(head.substr(1, 3), "PNG");

  const std::string gif = testing::TempDir() + "sweep_render_test.gif";
  udil::examples::AnimationWriter writer(gif, 32, 32, 8);
  writer.add_frame(canvas);
  canvas.clear({1, 1, 1});
  writer.add_frame(canvas);
  writer.close();
  std::ifstream gin(gif, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(gin)), std::istreambuf_iterator<char>());
  EXPECT_EQ(bytes.substr(0, 6), "GIF89a");
  EXPECT_EQ(bytes.back(), ';');  // GIF trailer: the file was finished
  std::remove(png.c_str());
  std::remove(gif.c_str());
}

TEST(SweepRender, RejectsBadInput) {
  EXPECT_THROW(Canvas(0, 10, {}), udil::InvalidArgument);
  EXPECT_THROW(udil::examples::AnimationWriter("x.avi", 10, 10, 8), udil::InvalidArgument);
  Canvas canvas(8, 8, {});
  EXPECT_THROW(canvas.write_png("/nonexistent-dir/x.png"), udil::FileError);
}

}  // namespace
