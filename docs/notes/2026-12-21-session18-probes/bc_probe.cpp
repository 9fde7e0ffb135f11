// Scratch diagnostic (not committed): behavioural cloning of the scripted expert from
// observations (MLP, tanh output, MSE), then the clone's score. Usage: bc_probe BODY N ITERS SEED HIDDEN
#include <udil/nn/adam.hpp>
#include <udil/nn/mlp.hpp>
#include <udil/rl/evaluation.hpp>
#include <cstdio>
#include <cstdlib>
#include "sweep/bodies.hpp"
#include "sweep/environment.hpp"
#include "sweep/experts.hpp"
#include "sweep/rollout.hpp"
using namespace udil;
using namespace udil::sweep;
template <class Body>
int probe(int n, int iters, std::uint64_t seed, int hidden) {
  using Env = SweepEnvironment<Body>;
  const Demonstrations d = record_demonstrations<Body>(n, 5000);
  const int T = Body::horizon, O = Body::observation_dim, A = Body::action_dim;
  nn::Matrix<float> X(O, n * T), Y(A, n * T);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < T; ++k) {
      X.col(i * T + k) = d.trajectories[i].states.row(k).transpose().cast<float>();
      Y.col(i * T + k) = d.trajectories[i].actions.row(k).transpose().cast<float>().cwiseMax(-1).cwiseMin(1);
    }
  Rng rng(seed);
  nn::Mlp<float> net({.sizes = {O, hidden, hidden, A}, .output = nn::Activation::tanh}, rng);
  nn::Adam<float> adam({.learning_rate = 1e-3}, net.parameter_count());
  Env eval_env;
  const int B = 256;
  nn::Matrix<float> xb(O, B), yb(A, B);
  for (int it = 1; it <= iters; ++it) {
    for (int b = 0; b < B; ++b) {
      const auto j = static_cast<Eigen::Index>(rng.uniform_index(static_cast<std::uint64_t>(n * T)));
      xb.col(b) = X.col(j);
      yb.col(b) = Y.col(j);
    }
    const nn::Matrix<float>& y = net.forward(xb);
    net.zero_gradients();
    net.accumulate_gradients((y - yb) * (2.0f / B));
    adam.step(net.parameters(), net.gradients());
    if (it % (iters / 5) == 0) {
      nn::Matrix<float> p;
      net.predict(X, p);
      auto e = evaluate(eval_env, [&](const typename Env::Observation& s) {
        nn::Matrix<float> o = s.template cast<float>(), out;
        net.predict(o, out);
        return typename Env::Action(out.col(0).template cast<double>());
      }, 20, 1000000);
      std::printf("iter %d train mse %.4f score %.3f\n", it, (p - Y).squaredNorm() / (n * T), e.mean);
      std::fflush(stdout);
    }
  }
  return 0;
}
int main(int argc, char** argv) {
  std::string body = argv[1];
  return with_body(body, [&]<class B>() {
    return probe<B>(std::atoi(argv[2]), std::atoi(argv[3]), std::strtoull(argv[4], nullptr, 10), std::atoi(argv[5]));
  });
}
