// Scratch diagnostic (lab notebook, not part of the build; see README.md beside it): TD3 on a
// sweep body's dense reward with n-step returns, the time, egocentric or sorted block features for
// the policy, exploring starts, and a per-column delivery count.
// Env: BODY STEPS SEED HIDDEN DISCOUNT NSTEP REPEAT TIME EGO SORT NOISE REWARD QGREEDY EXPLORE EVAL_EXPLORE
#include <udil/rl/evaluation.hpp>
#include <udil/rl/off_policy.hpp>
#include <udil/rl/td3.hpp>
#include <udil/rl/dac_learner.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include "sweep/bodies.hpp"
#include "sweep/environment.hpp"
#include "sweep/experts.hpp"
#include "sweep/rollout.hpp"
using namespace udil;
using namespace udil::sweep;
static double envd(const char* k, double d) { const char* v = std::getenv(k); return v ? std::atof(v) : d; }
template <class Body>
int probe() {
  using Env = SweepEnvironment<Body>;
  const bool sparse = std::getenv("REWARD") && std::string(std::getenv("REWARD")) == "sparse";
  Env env({.reward = sparse ? RewardKind::sparse : RewardKind::dense, .exploring_start = envd("EXPLORE", 0)});
  Td3Config c = dac_td3_config();
  const int hidden = (int)envd("HIDDEN", 64);
  c.actor_hidden = c.critic_hidden = {hidden, hidden};
  const double gamma = envd("DISCOUNT", 0.99);
  const int n = (int)envd("NSTEP", 1);
  const int repeat = (int)envd("REPEAT", 1);  // env steps per decision (action repeat)
  const bool timed = envd("TIME", 0) != 0;
  c.discount = std::pow(gamma, n);
  c.exploration_noise = envd("NOISE", 0.1);
  const std::uint64_t steps = (std::uint64_t)envd("STEPS", 300000);
  Rng rng((std::uint64_t)envd("SEED", 100));
  const bool ego = envd("EGO", 0) != 0;
  const bool sorted_blocks = envd("SORT", 0) != 0;
  const int base = Env::Observation::RowsAtCompileTime;
  const int O = base + (ego ? 6 : 0) + (timed ? 1 : 0);
  const int A = Body::action_dim;
  Td3<float> agent(O, A, c, rng);
  ReplayBuffer<float> buffer(O, A, c.buffer_capacity);
  auto input = [&](const Eigen::VectorXd& o, int t) {
    Eigen::VectorXd x(O);
    x.head(o.size()) = o;
    if (sorted_blocks) {  // blocks by height, lowest first: slot 0 is always the one to fetch
      int idx[3] = {0, 1, 2};
      std::sort(idx, idx + 3, [&](int a, int b) { return o(3 + 2 * a) < o(3 + 2 * b); });
      for (int k = 0; k < 3; ++k) {
        x(2 + 2 * k) = o(2 + 2 * idx[k]);
        x(3 + 2 * k) = o(3 + 2 * idx[k]);
        x(10 + k) = o(10 + idx[k]);
        x(13 + k) = o(13 + idx[k]);
      }
    }
    if (ego) {  // each block's offset in the robot's frame (right, forward)
      const double c = o(8), sn = o(9);
      for (int b = 0; b < 3; ++b) {
        const double dx = x(2 + 2 * b) - o(0), dy = x(3 + 2 * b) - o(1);
        x(base + 2 * b) = c * dx + sn * dy;
        x(base + 2 * b + 1) = -sn * dx + c * dy;
      }
    }
    if (timed) x(O - 1) = double(t) / Body::horizon;
    return x;
  };
  Env eval_env({.exploring_start = envd("EVAL_EXPLORE", 0)});
  const int greedy = (int)envd("QGREEDY", 0);
  Rng greedy_rng(12345);
  // The action of highest Q1 among the actor's and `greedy` uniform ones.
  auto greedy_action = [&](const Eigen::VectorXd& x) {
    Eigen::MatrixXf sa(O + A, greedy + 1), q;
    sa.topRows(O) = x.cast<float>().replicate(1, greedy + 1);
    sa.block(O, 0, A, 1) = agent.act(x).cast<float>();
    for (int j = 1; j <= greedy; ++j) sa.block(O, j, A, 1) = random_action(A, greedy_rng).cast<float>();
    agent.critic1().predict(sa, q);
    Eigen::Index best;
    q.row(0).maxCoeff(&best);
    return Eigen::VectorXd(sa.block(O, best, A, 1).cast<double>());
  };
  TransitionBatch<float> batch;
  std::uint64_t t = 0;
  while (t < steps) {
    Eigen::VectorXd o = env.reset(rng());
    std::deque<std::pair<Eigen::VectorXd, std::pair<Eigen::VectorXd, double>>> window;  // (x, (a, r))
    bool done = false;
    int k = 0;
    Eigen::VectorXd x0, a;
    double acc = 0.0;
    while (!done && t < steps) {
      if (k % repeat == 0) {
        x0 = input(o, k);
        a = t < c.random_steps ? random_action(A, rng) : agent.explore(x0, rng);
        acc = 0.0;
      }
      auto s = env.step(typename Env::Action(a));
      ++k;
      acc += s.reward;
      o = s.observation;
      done = s.terminated || s.truncated;
      if (k % repeat == 0 || done) {
        window.push_back({x0, {a, acc}});
        if ((int)window.size() == n) {
          double ret = 0, w = 1;
          for (auto& e : window) { ret += w * e.second.second; w *= gamma; }
          buffer.add(window.front().first, window.front().second.first, ret, input(o, k), s.terminated);
          window.pop_front();
        }
      }
      ++t;
      if (t >= c.random_steps) {
        agent.apply_learning_rate_schedule(t);
        buffer.sample(c.batch_size, rng, batch);
        agent.update(batch, rng);
      }
      if (t % 10000 == 0) {
        Eigen::VectorXd held;
        auto e = evaluate(eval_env, [&](const typename Env::Observation& s, std::int64_t tt) {
          if (tt % repeat == 0) held = agent.act(input(s, (int)tt));
          return typename Env::Action(held); }, 20, 1000000);
        std::printf("%llu,%f,%f", (unsigned long long)t, e.mean, e.standard_error);
        if (greedy > 0) {
          auto g = evaluate(eval_env, [&](const typename Env::Observation& s, std::int64_t tt) {
            return typename Env::Action(greedy_action(input(s, (int)tt))); }, 20, 1000000);
          std::printf(",%f", g.mean);
        }
        std::printf("\n");
        std::fflush(stdout);
      }
    }
  }
  // Delivery rate of each block by its starting x (TestLayout's four columns).
  const double xs[4] = {-0.8, -0.32, 0.16, 0.64};
  int tried[4] = {0, 0, 0, 0}, done_[4] = {0, 0, 0, 0};
  for (int e = 0; e < 200; ++e) {
    Eigen::VectorXd o = eval_env.reset(2000000 + e);
    const Eigen::VectorXd first = o;
    Eigen::VectorXd held;
    for (int k = 0; k < Body::horizon; ++k) {
      if (k % repeat == 0) held = agent.act(input(o, k));
      o = eval_env.step(typename Env::Action(held)).observation;
    }
    for (int b = 0; b < 3; ++b) {
      int col = 0;
      for (int c = 1; c < 4; ++c) if (std::abs(first(2 + 2 * b) - xs[c]) < std::abs(first(2 + 2 * b) - xs[col])) col = c;
      ++tried[col];
      if (o(3 + 2 * b) > 0.866) ++done_[col];
    }
  }
  std::printf("delivered by column:");
  for (int c = 0; c < 4; ++c) std::printf(" x=%.2f %d/%d", xs[c], done_[c], tried[c]);
  std::printf("\n");
  return 0;
}
int main() {
  const char* b = std::getenv("BODY");
  return with_body(b ? b : "shortstick", [&]<class B>() { return probe<B>(); });
}
