// udil-sweep: demonstrations, pictures and scores of the sweep arena (SweepToTop).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <udil/io/demonstrations.hpp>

#include "common/animation.hpp"
#include "common/body_option.hpp"
#include "common/render.hpp"
#include "sweep/draw.hpp"
#include "sweep/rollout.hpp"

namespace {

using namespace udil::sweep;

// Calls f.template operator()<Body>() for the body named `name`, or for every body ("all").
template <class F>
void for_bodies(const std::string& name, F&& f) {
  if (name != "all") return with_body(name, f);
  for (const std::string& body : body_names) with_body(body, f);
}

/// Who drives the body in a render.
enum class RenderPolicy { scripted, random };

const std::map<std::string, RenderPolicy> render_policy_names{{"scripted", RenderPolicy::scripted},
                                                              {"random", RenderPolicy::random}};

// --layout: test (randomised, X-Magical's TestLayout) or demo.
void add_layout_option(CLI::App& command, Layout& layout) {
  command.add_option("--layout", layout, "test (randomised) or demo")
      ->transform(CLI::CheckedTransformer(layout_names()))
      ->default_str(to_string(layout));
}

struct RenderOptions {
  std::string body = "gripper";
  RenderPolicy policy = RenderPolicy::scripted;
  Layout layout = Layout::test;
  std::string out = "sweep.gif";
  std::uint64_t seed = 0;
  int step = -1;
  int size = 480;
};

template <class Body, class Policy>
void render_with(const RenderOptions& o, Policy& policy) {
  SweepEnvironment<Body> env({.layout = o.layout});
  env.reset(o.seed);
  policy.reset();
  const auto caption = [&] {
    char text[96];
    std::snprintf(text, sizeof text, "%s  step %d  score %.2f", std::string(Body::name).c_str(),
                  env.steps_taken(), env.task_metric());
    return std::string(text);
  };
  udil::examples::Canvas canvas(o.size, o.size, arena_view());
  if (udil::examples::is_png_path(o.out)) {
    const int until = o.step < 0 ? 0 : std::min(o.step, Body::horizon);
    while (env.steps_taken() < until) env.step(policy.act(env.state()));
    draw_state<Body>(canvas, env.state(), caption());
    canvas.write_png(o.out);
  } else {
    udil::examples::AnimationWriter writer(o.out, o.size, o.size,
                                           udil::sweep::arena::steps_per_second);
    draw_state<Body>(canvas, env.state(), caption());
    writer.add_frame(canvas);
    while (env.steps_taken() < Body::horizon) {
      env.step(policy.act(env.state()));
      draw_state<Body>(canvas, env.state(), caption());
      writer.add_frame(canvas);
    }
    writer.close();
  }
  std::printf(
      "%s: %s policy, seed %llu, score %.3f after %d steps -> %s\n",
      std::string(Body::name).c_str(), o.policy == RenderPolicy::scripted ? "scripted" : "random",
      static_cast<unsigned long long>(o.seed), env.task_metric(), env.steps_taken(), o.out.c_str());
}

template <class Body>
void render(const RenderOptions& o) {
  if (o.policy == RenderPolicy::scripted) {
    ScriptedExpert<Body> policy;
    render_with<Body>(o, policy);
  } else {
    RandomPolicy<Body> policy(o.seed);
    render_with<Body>(o, policy);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"udil-sweep: the X-Magical-style sweep arena (SweepToTop) on Box2D"};
  app.require_subcommand(1);

  std::string demo_body = "all", demo_dir = ".";
  Layout demo_layout = Layout::test;
  int demo_count = 100;
  std::uint64_t demo_seed = 0;
  auto* demos = app.add_subcommand(
      "demos", "write scripted-expert demonstrations <out-dir>/<body>_demos.npz");
  udil::examples::add_body_option(*demos, "--body", demo_body, body_names, "body", "all");
  demos->add_option("--count", demo_count, "demonstrations per body")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  demos->add_option("--seed", demo_seed, "episode i uses reset(seed + i)")->capture_default_str();
  add_layout_option(*demos, demo_layout);
  demos->add_option("--out-dir", demo_dir, "output directory")->capture_default_str();

  RenderOptions ro;
  auto* render_cmd = app.add_subcommand("render", "PNG of a state, or GIF/MP4 of a rollout");
  udil::examples::add_body_option(*render_cmd, "--body", ro.body, body_names, "body");
  render_cmd->add_option("--policy", ro.policy, "scripted or random")
      ->transform(CLI::CheckedTransformer(render_policy_names))
      ->default_str("scripted");
  add_layout_option(*render_cmd, ro.layout);
  render_cmd->add_option("--seed", ro.seed, "episode seed (also the random policy's)")
      ->capture_default_str();
  render_cmd->add_option("--step", ro.step,
                         "PNG: the state after this many steps (default: the start)");
  render_cmd->add_option("--size", ro.size, "image side in pixels (even)")->capture_default_str();
  render_cmd->add_option("--out", ro.out, "file ending in .png, .gif or .mp4 (ffmpeg)")
      ->capture_default_str();

  std::string score_body = "all";
  Layout score_layout = Layout::test;
  int score_count = 100;
  std::uint64_t score_seed = 0;
  auto* score = app.add_subcommand("score", "mean final score of the scripted experts");
  udil::examples::add_body_option(*score, "--body", score_body, body_names, "body", "all");
  score->add_option("--count", score_count, "episodes (seeds seed .. seed + count - 1)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  score->add_option("--seed", score_seed, "first seed")->capture_default_str();
  add_layout_option(*score, score_layout);

  CLI11_PARSE(app, argc, argv);
  try {
    if (*demos) {
      std::filesystem::create_directories(demo_dir);
      for_bodies(demo_body, [&]<class Body>() {
        const auto d = record_demonstrations<Body>(demo_count, demo_seed, {.layout = demo_layout});
        const std::string path = demo_dir + "/" + std::string(Body::name) + "_demos.npz";
        udil::save_demonstrations(path, d);
        double final_score = 0.0;
        for (const auto& t : d.trajectories) final_score += t.rewards(t.rewards.size() - 1);
        std::printf("%s: %d demonstrations (mean final score %.3f) -> %s\n",
                    std::string(Body::name).c_str(), demo_count, final_score / demo_count,
                    path.c_str());
      });
    } else if (*render_cmd) {
      with_body(ro.body, [&]<class Body>() { render<Body>(ro); });
    } else if (*score) {
      for_bodies(score_body, [&]<class Body>() {
        const double s = scripted_score<Body>(score_count, score_seed, {.layout = score_layout});
        std::printf(
            "%-12s scripted expert: mean final score %.3f over %d seeds from %llu (%s layout)\n",
            std::string(Body::name).c_str(), s, score_count,
            static_cast<unsigned long long>(score_seed), to_string(score_layout).c_str());
      });
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "udil-sweep: %s\n", e.what());
    return 1;
  }
  return 0;
}
