#pragma once
/// Multi-layer perceptron: ReLU hidden layers, linear output, all parameters in
/// ONE flat float vector.
///
/// API summary
///   Mlp net({in, 256, 256, out}, rng);       // PyTorch-default uniform init
///   MlpWorkspace ws;                         // reuse across calls: no allocation
///   net.forward(x, ws);                      // x: batch x in (row-major)
///   const RowMatrix& y = ws.output();        // batch x out
///   net.backward(x, dy, ws, &grad);          // dy = dL/dy; grad: flat, = dL/dparams
///   net.backward(x, dy, ws, nullptr, &dx);   // input gradient only (no param grads)
///   net.forward(obs, act, ws);               // two-part input [obs act], no copy
///   net.backward(obs, act, dy, ws, &g, nullptr, &d_act);
///   net.backward_deferring(x, dy, ws, &g, l, ready, ctx);  // W_l's gradient left out:
///   net.deferred_weight_gradient(x, ws, l, &g);  //   ready(ctx) hands it to another thread
///   net.parameters()                         // Eigen::VectorXf, layer by layer:
///                                            //   W_l (in_l x out_l, row-major), b_l
///   adam_step(...), polyak_update(...)       // common/nn/optimizer.h, on parameters()
///   save_mlp(...), load_mlp(...)             // common/nn/serialization.h
///
/// Layer l computes  z_l = x_l W_l + b_l  (x_l: batch x in_l, one row per
/// sample), x_{l+1} = relu(z_l) for hidden layers; the last layer is linear.
/// Threading: an Mlp is immutable during forward/backward, so several threads
/// may call them concurrently with their own workspaces.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "common/nn/matrix.h"
#include "common/util/rng.h"

namespace mact::common {

/// Per-caller scratch for Mlp::forward/backward. Sized on first use for a
/// given batch size; later calls with the same batch size allocate nothing.
/// Hot data: (num_layers) activation matrices of batch x width floats plus two
/// batch x max-width gradient buffers.
struct MlpWorkspace {
  /// activations[l] = output of layer l (post-ReLU for hidden layers, linear
  /// for the last), batch x out_l. Kept for backward.
  std::vector<RowMatrix> activations;
  /// Ping-pong buffers for dL/dz during backward.
  RowMatrix delta_a;
  RowMatrix delta_b;
  /// dL/dz of the layer whose weight gradient backward_deferring() left to
  /// the caller (Mlp::deferred_weight_gradient reads it).
  RowMatrix delta_deferred;

  /// The network output of the last forward, batch x output_dim.
  const RowMatrix& output() const { return activations.back(); }
  int batch() const { return activations.empty() ? 0 : static_cast<int>(activations.back().rows()); }
};

class Mlp {
 public:
  using WeightMap = Eigen::Map<RowMatrix>;
  using ConstWeightMap = Eigen::Map<const RowMatrix>;
  using BiasMap = Eigen::Map<Eigen::VectorXf>;
  using ConstBiasMap = Eigen::Map<const Eigen::VectorXf>;

  Mlp() = default;
  /// layer_sizes = {input, hidden..., output}, at least 2 entries, all >= 1.
  /// Parameters are zero.
  explicit Mlp(std::vector<int> layer_sizes);
  /// As above, then initialize(rng).
  Mlp(std::vector<int> layer_sizes, Rng& rng);

  /// PyTorch nn.Linear default: every weight and bias of layer l uniform in
  /// [-1/sqrt(in_l), 1/sqrt(in_l)].
  void initialize(Rng& rng);

  const std::vector<int>& layer_sizes() const { return layer_sizes_; }
  int num_layers() const { return static_cast<int>(layer_sizes_.size()) - 1; }
  int input_dim() const { return layer_sizes_.front(); }
  int output_dim() const { return layer_sizes_.back(); }
  int num_parameters() const { return static_cast<int>(parameters_.size()); }
  bool empty() const { return layer_sizes_.empty(); }

  /// All parameters, flat: for each layer W_l (in_l x out_l row-major) then b_l.
  Eigen::VectorXf& parameters() { return parameters_; }
  const Eigen::VectorXf& parameters() const { return parameters_; }
  /// Views into parameters() (no copy). 0 <= layer < num_layers().
  WeightMap weight(int layer);
  ConstWeightMap weight(int layer) const;
  BiasMap bias(int layer);
  ConstBiasMap bias(int layer) const;
  /// Offset of layer's W in parameters(); b follows it.
  std::ptrdiff_t weight_offset(int layer) const { return offsets_[static_cast<std::size_t>(layer)]; }

  /// y = f(input); input: batch x input_dim, batch >= 1. Result in ws.output().
  void forward(ConstRowMatrixRef input, MlpWorkspace& ws) const;
  /// y = f([input_a input_b]) without forming the concatenation;
  /// input_a.cols() + input_b.cols() == input_dim, same rows.
  void forward(ConstRowMatrixRef input_a, ConstRowMatrixRef input_b, MlpWorkspace& ws) const;

  /// Backpropagates grad_output = dL/dy (batch x output_dim) through the last
  /// forward on `ws`, which must have been called with this same `input`.
  /// grad_parameters (if not null) is overwritten with dL/dparameters (resized
  /// to num_parameters()); grad_input (if not null) with dL/dinput (batch x
  /// input_dim). Work for a null output is skipped.
  void backward(ConstRowMatrixRef input, ConstRowMatrixRef grad_output, MlpWorkspace& ws,
                Eigen::VectorXf* grad_parameters, RowMatrix* grad_input = nullptr) const;
  /// Two-part form of backward (see the two-part forward); each input gradient
  /// is optional.
  void backward(ConstRowMatrixRef input_a, ConstRowMatrixRef input_b,
                ConstRowMatrixRef grad_output, MlpWorkspace& ws, Eigen::VectorXf* grad_parameters,
                RowMatrix* grad_input_a, RowMatrix* grad_input_b) const;

  /// Called by backward_deferring once the deferred layer's dL/dz is ready.
  using DeferredReady = void (*)(void* context);
  /// backward(input, grad_output, ws, grad_parameters) without the weight and
  /// bias gradient of layer `deferred_layer` (0 <= deferred_layer <
  /// num_layers() - 1): as soon as that layer's dL/dz is known (in
  /// ws.delta_deferred), it calls ready(context) and goes on with the rest.
  /// The caller completes grad_parameters with deferred_weight_gradient(),
  /// typically on another thread while this one propagates further down (the
  /// two write disjoint blocks of grad_parameters), and before the next
  /// forward or backward on `ws`. The result is the same floats as backward().
  void backward_deferring(ConstRowMatrixRef input, ConstRowMatrixRef grad_output, MlpWorkspace& ws,
                          Eigen::VectorXf* grad_parameters, int deferred_layer,
                          DeferredReady ready, void* context) const;
  /// Writes layer `layer`'s weight and bias gradient (its block of
  /// grad_parameters, nothing else) from the dL/dz that backward_deferring
  /// left in `ws`; `input` is the one given to it.
  void deferred_weight_gradient(ConstRowMatrixRef input, const MlpWorkspace& ws, int layer,
                                Eigen::VectorXf* grad_parameters) const;

  /// Multiply-adds of one forward per sample (sum of in_l * out_l).
  std::int64_t forward_macs_per_sample() const;

 private:
  void forward_impl(ConstRowMatrixRef input_a, const ConstRowMatrixRef* input_b,
                    MlpWorkspace& ws) const;
  void backward_impl(ConstRowMatrixRef input_a, const ConstRowMatrixRef* input_b,
                     ConstRowMatrixRef grad_output, MlpWorkspace& ws,
                     Eigen::VectorXf* grad_parameters, RowMatrix* grad_input_a,
                     RowMatrix* grad_input_b, int deferred_layer = -1,
                     DeferredReady ready = nullptr, void* context = nullptr) const;

  std::vector<int> layer_sizes_;
  std::vector<std::ptrdiff_t> offsets_;  // per layer: start of W_l in parameters_
  Eigen::VectorXf parameters_;
};

}  // namespace mact::common
