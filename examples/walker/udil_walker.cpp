// udil-walker: render, train experts for, and record demonstrations of the planar walkers.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>

#include "common/animation.hpp"
#include "common/render.hpp"
#include "walker/draw.hpp"
#include "walker/environment.hpp"

namespace {

using namespace udil::walker;

struct RenderOptions {
  std::string body = "hopper";
  std::string policy = "random";
  std::string png;
  std::string animation;
  int steps = 200;
  int frame_every = 2;
  std::uint64_t seed = 0;
};

// A rollout of a simple policy, written as a PNG of the last state and/or an animation.
template <class Env>
void render(const RenderOptions& o) {
  Env env;
  env.reset(o.seed);
  udil::Rng rng(o.seed + 1);
  const DrawOptions draw;
  std::unique_ptr<udil::examples::AnimationWriter> anim;
  const double seconds_per_frame = env.spec().control_step * o.frame_every;
  if (!o.animation.empty())
    anim = std::make_unique<udil::examples::AnimationWriter>(
        o.animation, draw.width, draw.height, std::max(1, static_cast<int>(std::lround(1.0 / seconds_per_frame))));
  const auto caption = [&](int t) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%s  t = %d  x = %.2f m", env.spec().name.c_str(), t, env.task_metric());
    return std::string(buf);
  };
  for (int t = 0; t <= o.steps; ++t) {
    if (anim && t % o.frame_every == 0) anim->add_frame(draw_walker(env.spec(), env.link_poses(), draw, caption(t)));
    if (t == o.steps) break;
    typename Env::Action a = Env::Action::Zero();
    if (o.policy == "random")
      for (Eigen::Index i = 0; i < a.size(); ++i) a(i) = rng.uniform(-1.0, 1.0);
    env.step(a);
  }
  if (anim) anim->close();
  if (!o.png.empty()) draw_walker(env.spec(), env.link_poses(), draw, caption(o.steps)).write_png(o.png);
  std::printf("%s: %d steps of the %s policy, distance %.3f m\n", env.spec().name.c_str(), o.steps,
              o.policy.c_str(), env.task_metric());
}

// Calls f.template operator()<Env>() for the environment named `body`.
template <class F>
void with_body(const std::string& body, F&& f) {
  if (body == "hopper") f.template operator()<HopperEnvironment>();
  else if (body == "walker") f.template operator()<Walker2dEnvironment>();
  else if (body == "cheetah") f.template operator()<CheetahEnvironment>();
  else throw udil::InvalidArgument("unknown body '" + body + "' (hopper, walker, cheetah)");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"udil-walker: the planar walker family (hopper, walker, cheetah) on Box2D"};
  app.require_subcommand(1);

  RenderOptions render_options;
  CLI::App* render_cmd = app.add_subcommand("render", "Roll out a zero or random policy; write a PNG and/or a GIF/MP4");
  render_cmd->add_option("--body", render_options.body, "hopper, walker or cheetah")->check(CLI::IsMember({"hopper", "walker", "cheetah"}));
  render_cmd->add_option("--policy", render_options.policy, "zero or random")->check(CLI::IsMember({"zero", "random"}));
  render_cmd->add_option("--png", render_options.png, "PNG of the last state");
  render_cmd->add_option("--animation", render_options.animation, "animation file (.gif, or .mp4 with ffmpeg)");
  render_cmd->add_option("--steps", render_options.steps, "env steps")->check(CLI::Range(0, 1000));
  render_cmd->add_option("--frame-every", render_options.frame_every, "env steps per animation frame")->check(CLI::PositiveNumber);
  render_cmd->add_option("--seed", render_options.seed, "reset and policy seed");

  CLI11_PARSE(app, argc, argv);
  try {
    if (*render_cmd)
      with_body(render_options.body, [&]<class Env>() { render<Env>(render_options); });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "udil-walker: %s\n", e.what());
    return 1;
  }
  return 0;
}
