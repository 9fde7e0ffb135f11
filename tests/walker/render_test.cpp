// Side-view drawing: the torso is drawn where the observation puts it, the image follows the
// state, and bad input is rejected.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>

#include "walker/draw.hpp"

namespace {

using namespace udil::walker;

std::array<int, 3> pixel(const udil::examples::Canvas& c, const Eigen::Vector2d& world) {
  const Eigen::Vector2d p = c.to_pixels(world);
  const auto rgb = c.rgb();
  const std::size_t i = (static_cast<std::size_t>(p.y()) * c.width() + static_cast<std::size_t>(p.x())) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

TEST(WalkerRender, TorsoIsDrawnWhereTheObservationPutsIt) {
  const BodySpec spec = Hopper::spec();
  Eigen::VectorXd o = Eigen::VectorXd::Zero(12);
  o(0) = 3.0;   // torso x
  o(1) = 1.25;  // torso height
  const auto canvas = draw_observation(spec, o);
  const auto torso = pixel(canvas, {3.0, 1.25});
  EXPECT_GT(torso[0], 150);  // the torso's red
  EXPECT_LT(torso[2], 100);
  const auto sky = pixel(canvas, {3.5, 1.25});  // beside the torso: background
  EXPECT_GT(sky[2], 200);
  const auto ground = pixel(canvas, {3.5, -0.1});
  EXPECT_LT(ground[2], 150);
  // A bent knee moves the foot: the picture must change.
  o(4) = 1.0;
  EXPECT_NE(draw_observation(spec, o).rgb(), canvas.rgb());
}

TEST(WalkerRender, WritesAPngOfAnEnvironmentState) {
  CheetahEnvironment env;
  env.reset(0);
  // No caption: cairo's text goes through fontconfig, whose caches LeakSanitizer reports.
  const auto canvas = draw_walker(env.spec(), env.link_poses());
  const std::string path = ::testing::TempDir() + "walker_render_test.png";
  canvas.write_png(path);
  std::FILE* f = std::fopen(path.c_str(), "rb");
  ASSERT_NE(f, nullptr);
  unsigned char magic[8] = {};
  EXPECT_EQ(std::fread(magic, 1, 8, f), 8u);
  std::fclose(f);
  std::remove(path.c_str());
  EXPECT_EQ(magic[1], 'P');
  EXPECT_EQ(magic[2], 'N');
  EXPECT_EQ(magic[3], 'G');
}

TEST(WalkerRender, RejectsMismatchedInput) {
  const BodySpec spec = Walker2d::spec();
  EXPECT_THROW(draw_observation(spec, Eigen::VectorXd::Zero(12)), udil::InvalidArgument);
  EXPECT_THROW(draw_walker(spec, std::vector<LinkPose>(3)), udil::InvalidArgument);
}

}  // namespace
