// Must not compile: a 3-dimensional encoder cannot feed a discriminator on 4-dimensional
// embeddings.
#include <udil/imitation/affine_encoder.hpp>
#include <udil/imitation/discriminator.hpp>

void train_encoder(udil::AffineEncoder<3>& g, const udil::Discriminator<4>& d,
                   const udil::nn::Matrix<float>& s, const udil::nn::Matrix<float>& s_next) {
  udil::add_fooling_gradient(g, d, s, s_next);
}
