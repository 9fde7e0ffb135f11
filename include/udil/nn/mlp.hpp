#pragma once
/// @file
/// A multilayer perceptron with layer sizes given at run time, batched forward and backward passes,
/// all parameters in one flat buffer. Batches are (features x batch) matrices: columns are samples.

#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <type_traits>
#include <vector>
#include <udil/core/errors.hpp>
#include <udil/core/random.hpp>
#include <udil/nn/activation.hpp>
#include <udil/nn/init.hpp>
#include <udil/nn/products.hpp>

namespace udil::nn {

/// A dynamic-size column-major matrix; batches have one sample per column.
template <class Scalar>
using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
/// A dynamic-size column vector.
template <class Scalar>
using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

/// The architecture and initialisation of an Mlp.
struct MlpConfig {
  std::vector<Eigen::Index> sizes;             ///< input, hidden..., output widths (at least 2 entries, all > 0)
  Activation hidden = Activation::relu;        ///< activation after every hidden layer
  Activation output = Activation::identity;    ///< activation after the last layer
  Init init = Init::pytorch_default;           ///< weight initialiser of every layer
  double gain = 1.0;                           ///< orthogonal / Xavier gain (DAC: 1; ignored by pytorch_default)
  /// Throws udil::InvalidArgument naming the bad field.
  void validate() const {
    if (sizes.size() < 2)
      throw InvalidArgument("udil::nn::MlpConfig::sizes: need at least an input and an output size, got " +
                            std::to_string(sizes.size()) + " entries");
    for (std::size_t i = 0; i < sizes.size(); ++i)
      if (sizes[i] <= 0)
        throw InvalidArgument("udil::nn::MlpConfig::sizes[" + std::to_string(i) +
                              "]: layer widths must be positive, got " + std::to_string(sizes[i]));
    if (!(gain > 0.0))
      throw InvalidArgument("udil::nn::MlpConfig::gain: must be positive, got " + std::to_string(gain));
  }
};

/// A fully connected network y = act_L(W_L ... act_1(W_1 x + b_1) ... + b_L), float or double.
/// forward() caches what backward() needs; after warm-up (the first call with a given batch size)
/// neither allocates. Copyable (target networks are copies).
template <class Scalar>
class Mlp {
  static_assert(std::is_floating_point_v<Scalar>, "udil::nn::Mlp: Scalar must be float or double");

 public:
  /// Builds the network and initialises it from `rng` (layer by layer, weights then bias).
  Mlp(const MlpConfig& config, Rng& rng) : config_(config) {
    config_.validate();
    Eigen::Index offset = 0;
    for (std::size_t l = 0; l + 1 < config_.sizes.size(); ++l) {
      Layer layer;
      layer.in = config_.sizes[l];
      layer.out = config_.sizes[l + 1];
      layer.weight_offset = offset;
      layer.bias_offset = offset + layer.in * layer.out;
      layer.activation = (l + 2 == config_.sizes.size()) ? config_.output : config_.hidden;
      offset = layer.bias_offset + layer.out;
      layers_.push_back(layer);
    }
    parameters_.setZero(offset);
    gradients_.setZero(offset);
    outputs_.resize(layers_.size());
    deltas_.resize(layers_.size());
    for (std::size_t l = 0; l < layers_.size(); ++l) {
      auto w = layer_weights(l);
      auto b = layer_bias(l);
      initialize_layer(w, b, config_.init, config_.gain, rng);
    }
  }

  /// The configuration the network was built from.
  const MlpConfig& config() const noexcept { return config_; }
  /// Number of input features.
  Eigen::Index input_dim() const noexcept { return layers_.front().in; }
  /// Number of outputs.
  Eigen::Index output_dim() const noexcept { return layers_.back().out; }
  /// Number of scalars in parameters() (all weights and biases).
  Eigen::Index parameter_count() const noexcept { return parameters_.size(); }
  /// Number of dense layers (sizes.size() - 1).
  std::size_t layer_count() const noexcept { return layers_.size(); }

  /// Batched forward pass (input_dim x batch) -> (output_dim x batch); caches inputs and layer
  /// outputs for backward(). The returned reference stays valid until the next forward().
  const Matrix<Scalar>& forward(const Eigen::Ref<const Matrix<Scalar>>& x) {
    check_input(x, "forward");
    input_ = x;
    for (std::size_t l = 0; l < layers_.size(); ++l) {
      const Matrix<Scalar>& previous = l == 0 ? input_ : outputs_[l - 1];
      Matrix<Scalar>& out = outputs_[l];
      out.resize(layers_[l].out, x.cols());
      multiply(out, layer_weights(l), previous);
      detail::add_bias_and_activate(out, layer_bias(l), layers_[l].activation);
    }
    has_forward_ = true;
    return outputs_.back();
  }

  /// Forward pass without caching: y = f(x); y must not alias x. Const and safe to call from several threads at once
  /// (scratch memory is thread-local, reused across calls, so it does not allocate after warm-up).
  void predict(const Eigen::Ref<const Matrix<Scalar>>& x, Matrix<Scalar>& y) const {
    check_input(x, "predict");
    const Eigen::Index batch = x.cols();
    thread_local Vector<Scalar> ping, pong;
    Eigen::Index widest = 0;
    for (const auto& layer : layers_) widest = std::max(widest, layer.out);
    if (ping.size() < widest * batch) ping.resize(widest * batch);
    if (pong.size() < widest * batch) pong.resize(widest * batch);
    y.resize(output_dim(), batch);
    const Scalar* in_data = x.data();
    Eigen::Index in_stride = x.outerStride();
    for (std::size_t l = 0; l < layers_.size(); ++l) {
      const Layer& layer = layers_[l];
      const bool last = l + 1 == layers_.size();
      Scalar* out_data = last ? y.data() : (l % 2 == 0 ? ping.data() : pong.data());
      Eigen::Map<const Matrix<Scalar>, 0, Eigen::OuterStride<>> in(in_data, layer.in, batch,
                                                                  Eigen::OuterStride<>(in_stride));
      Eigen::Map<Matrix<Scalar>> out(out_data, layer.out, batch);
      multiply(out, layer_weights(l), in);
      detail::add_bias_and_activate(out, layer_bias(l), layer.activation);
      in_data = out_data;
      in_stride = layer.out;
    }
  }

  /// Backward pass for the batch of the last forward(): ADDS dL/dparameters into gradients() and
  /// returns dL/dx (input_dim x batch), given dL/dy (output_dim x batch).
  const Matrix<Scalar>& backward(const Eigen::Ref<const Matrix<Scalar>>& grad_output) {
    backpropagate(grad_output, "backward");
    input_gradient_.resize(input_dim(), input_.cols());
    multiply_transposed(input_gradient_, layer_weights(0), deltas_.front(), transposed_weights_);
    return input_gradient_;
  }

  /// As backward(), but skips dL/dx (saves one product when the input gradient is not needed).
  void accumulate_gradients(const Eigen::Ref<const Matrix<Scalar>>& grad_output) {
    backpropagate(grad_output, "accumulate_gradients");
  }

  /// dL/dx rows [first_row, first_row + rows) for the batch of the last forward(), given dL/dy;
  /// gradients() is left untouched (no parameter-gradient products). For a network that is only
  /// differentiated through, e.g. TD3's critic on [s; a] in the actor step (rows of a only).
  const Matrix<Scalar>& input_gradient(const Eigen::Ref<const Matrix<Scalar>>& grad_output, Eigen::Index first_row,
                                       Eigen::Index rows) {
    if (first_row < 0 || rows < 0 || first_row + rows > input_dim())
      throw InvalidArgument("udil::nn::Mlp::input_gradient: rows [" + std::to_string(first_row) + ", " +
                            std::to_string(first_row + rows) + ") are outside the input's " +
                            std::to_string(input_dim()) + " rows");
    backpropagate(grad_output, "input_gradient", false);
    input_gradient_.resize(rows, input_.cols());
    multiply_transposed(input_gradient_, layer_weights(0).middleCols(first_row, rows),
                        deltas_.front(), transposed_weights_);
    return input_gradient_;
  }

  /// All weights and biases, one contiguous buffer: per layer W (out x in, column-major) then b.
  Eigen::Map<Vector<Scalar>> parameters() noexcept {
    return Eigen::Map<Vector<Scalar>>(parameters_.data(), parameters_.size());
  }
  /// Read-only view of parameters().
  Eigen::Map<const Vector<Scalar>> parameters() const noexcept {
    return Eigen::Map<const Vector<Scalar>>(parameters_.data(), parameters_.size());
  }
  /// Accumulated dL/dparameters, same layout as parameters().
  Eigen::Map<Vector<Scalar>> gradients() noexcept {
    return Eigen::Map<Vector<Scalar>>(gradients_.data(), gradients_.size());
  }
  /// Read-only view of gradients().
  Eigen::Map<const Vector<Scalar>> gradients() const noexcept {
    return Eigen::Map<const Vector<Scalar>>(gradients_.data(), gradients_.size());
  }
  /// Sets gradients() to zero (backward() accumulates).
  void zero_gradients() noexcept { gradients_.setZero(); }

  /// Weight matrix of layer l (out x in), a view into parameters().
  Eigen::Map<Matrix<Scalar>> layer_weights(std::size_t l) noexcept {
    return {parameters_.data() + layers_[l].weight_offset, layers_[l].out, layers_[l].in};
  }
  /// Read-only weight matrix of layer l.
  Eigen::Map<const Matrix<Scalar>> layer_weights(std::size_t l) const noexcept {
    return {parameters_.data() + layers_[l].weight_offset, layers_[l].out, layers_[l].in};
  }
  /// Bias of layer l, a view into parameters().
  Eigen::Map<Vector<Scalar>> layer_bias(std::size_t l) noexcept {
    return {parameters_.data() + layers_[l].bias_offset, layers_[l].out};
  }
  /// Read-only bias of layer l.
  Eigen::Map<const Vector<Scalar>> layer_bias(std::size_t l) const noexcept {
    return {parameters_.data() + layers_[l].bias_offset, layers_[l].out};
  }
  /// Gradient of the weights of layer l, a view into gradients().
  Eigen::Map<Matrix<Scalar>> layer_weight_gradients(std::size_t l) noexcept {
    return {gradients_.data() + layers_[l].weight_offset, layers_[l].out, layers_[l].in};
  }
  /// Gradient of the bias of layer l, a view into gradients().
  Eigen::Map<Vector<Scalar>> layer_bias_gradients(std::size_t l) noexcept {
    return {gradients_.data() + layers_[l].bias_offset, layers_[l].out};
  }
  /// Activation applied after layer l.
  Activation layer_activation(std::size_t l) const noexcept { return layers_[l].activation; }
  /// Output of layer l (after its activation) cached by the last forward().
  const Matrix<Scalar>& layer_output(std::size_t l) const noexcept { return outputs_[l]; }
  /// The input of the last forward().
  const Matrix<Scalar>& cached_input() const noexcept { return input_; }

 private:
  struct Layer {
    Eigen::Index in = 0, out = 0, weight_offset = 0, bias_offset = 0;
    Activation activation = Activation::identity;
  };

  template <class X>
  void check_input(const X& x, const char* where) const {
    if (x.rows() != input_dim())
      throw InvalidArgument(std::string("udil::nn::Mlp::") + where + ": input has " +
                            std::to_string(x.rows()) + " rows (features) but the network expects " +
                            std::to_string(input_dim()));
  }

  // Fills deltas_ (dL/da per layer) and, with parameter_gradients, adds dL/dW and dL/db.
  void backpropagate(const Eigen::Ref<const Matrix<Scalar>>& grad_output, const char* where,
                     bool parameter_gradients = true) {
    if (!has_forward_)
      throw InvalidArgument(std::string("udil::nn::Mlp::") + where + ": called before forward()");
    if (grad_output.rows() != output_dim() || grad_output.cols() != input_.cols())
      throw InvalidArgument(std::string("udil::nn::Mlp::") + where + ": gradient is " +
                            std::to_string(grad_output.rows()) + " x " +
                            std::to_string(grad_output.cols()) + " but the output of the last forward() is " +
                            std::to_string(output_dim()) + " x " + std::to_string(input_.cols()));
    for (std::size_t k = layers_.size(); k-- > 0;) {
      Matrix<Scalar>& delta = deltas_[k];
      if (k + 1 == layers_.size()) {
        delta = grad_output;
      } else {
        delta.resize(layers_[k].out, input_.cols());
        multiply_transposed(delta, layer_weights(k + 1), deltas_[k + 1], transposed_weights_);
      }
      detail::multiply_by_derivative(delta, outputs_[k], layers_[k].activation);
      if (!parameter_gradients) continue;
      const Matrix<Scalar>& previous = k == 0 ? input_ : outputs_[k - 1];
      add_product_transposed(layer_weight_gradients(k), delta, previous);
      layer_bias_gradients(k) += delta.rowwise().sum();
    }
  }

  MlpConfig config_;
  std::vector<Layer> layers_;
  Vector<Scalar> parameters_, gradients_;
  Matrix<Scalar> input_, input_gradient_;
  Vector<Scalar> transposed_weights_;             // scratch of multiply_transposed
  std::vector<Matrix<Scalar>> outputs_, deltas_;  // per layer: h_l, dL/da_l
  bool has_forward_ = false;
};

}  // namespace udil::nn
