// The code of docs/nn.md's quick start, compiled and run so the guide cannot rot.
#include <gtest/gtest.h>

#include <udil/imitation/affine_encoder.hpp>
#include <udil/imitation/discriminator.hpp>
#include <udil/nn/adam.hpp>
#include <udil/nn/mlp.hpp>
#include <udil/nn/serialization.hpp>

TEST(Guide, QuickStart) {
  // --- guide: mlp ---
  udil::Rng rng(0);
  udil::nn::Mlp<float> critic({.sizes = {17 + 6, 256, 256, 1}}, rng);  // ReLU hidden, linear output
  udil::nn::Adam<float> adam({.learning_rate = 1e-3}, critic.parameter_count());
  udil::nn::Matrix<float> x =
      udil::nn::Matrix<float>::Random(23, 100);  // 100 samples = 100 columns
  udil::nn::Matrix<float> target = udil::nn::Matrix<float>::Zero(1, 100);

  critic.zero_gradients();
  const udil::nn::Matrix<float>& q = critic.forward(x);      // 1 x 100
  critic.accumulate_gradients((2.0f / 100) * (q - target));  // dL/dq of the MSE
  adam.step(critic.parameters(), critic.gradients());

  udil::nn::Mlp<float> target_critic = critic;  // a copy
  const float tau = 0.005f;                     // soft update: one vector op
  target_critic.parameters() = (1 - tau) * target_critic.parameters() + tau * critic.parameters();
  // --- end ---
  EXPECT_LT((target_critic.parameters() - critic.parameters()).norm(),
            1e-5f);  // a mix of equal vectors

  // --- guide: imitation ---
  constexpr int dim = 3;  // expert embedding size
  udil::AffineEncoder<dim> g({.input_dim = 11, .use_bias = false, .max_magnitude = 5.0}, rng);
  udil::Discriminator<dim> d({.hidden = {256, 256}}, rng);  // DAC defaults, on (z, z')
  udil::nn::Adam<float> g_adam({.learning_rate = 1e-3}, g.parameter_count());

  udil::nn::Matrix<float> s = udil::nn::Matrix<float>::Random(11, 100);       // learner states
  udil::nn::Matrix<float> s_next = udil::nn::Matrix<float>::Random(11, 100);  // and successors
  udil::nn::Matrix<float> expert =
      udil::nn::Matrix<float>::Random(2 * dim, 100);  // [z; z'] of the expert
  udil::nn::Matrix<float> z, z_next, learner;
  g.forward(s, z);
  g.forward(s_next, z_next);
  udil::stack_transitions(z, z_next, learner);  // 6 x 100

  const udil::DiscriminatorStats stats = d.update(expert, learner, rng);  // one Adam step of D
  g.zero_gradients();
  udil::add_fooling_gradient(g, d, s, s_next);  // g minimises -L_D
  g_adam.step(g.parameters(), g.gradients());

  udil::nn::Matrix<float> reward;
  d.rewards(learner, udil::RewardForm::airl, reward);  // 1 x 100, r = logit
  // --- end ---
  EXPECT_GT(stats.loss, 0.0);
  EXPECT_EQ(reward.cols(), 100);

  // --- guide: files ---
  udil::nn::save_parameters(::testing::TempDir() + "critic.udilp", critic);
  udil::nn::load_parameters(::testing::TempDir() + "critic.udilp", target_critic);
  // --- end ---
  EXPECT_EQ(target_critic.parameters(), critic.parameters());
}
