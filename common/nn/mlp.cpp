#include "common/nn/mlp.h"

#include <cmath>
#include <random>
#include <utility>

#include "common/check.h"

namespace mact::common {
namespace {

// A view of a row-major batch with any row stride: the type of the "current
// dz" during backward, which is first the caller's grad_output and then one of
// the workspace buffers.
using ConstStridedMap = Eigen::Map<const RowMatrix, 0, Eigen::OuterStride<>>;

ConstStridedMap strided(const float* data, Eigen::Index rows, Eigen::Index cols,
                        Eigen::Index stride) {
  return ConstStridedMap(data, rows, cols, Eigen::OuterStride<>(stride));
}

}  // namespace

Mlp::Mlp(std::vector<int> layer_sizes) : layer_sizes_(std::move(layer_sizes)) {
  MACT_CHECK(layer_sizes_.size() >= 2) << "an Mlp needs at least input and output sizes";
  std::ptrdiff_t total = 0;
  for (std::size_t l = 0; l + 1 < layer_sizes_.size(); ++l) {
    MACT_CHECK(layer_sizes_[l] >= 1 && layer_sizes_[l + 1] >= 1)
        << "layer sizes must be >= 1, got " << layer_sizes_[l] << " -> " << layer_sizes_[l + 1];
    offsets_.push_back(total);
    total += static_cast<std::ptrdiff_t>(layer_sizes_[l]) * layer_sizes_[l + 1] + layer_sizes_[l + 1];
  }
  parameters_ = Eigen::VectorXf::Zero(total);
}

Mlp::Mlp(std::vector<int> layer_sizes, Rng& rng) : Mlp(std::move(layer_sizes)) { initialize(rng); }

void Mlp::initialize(Rng& rng) {
  for (int l = 0; l < num_layers(); ++l) {
    const float bound = 1.0f / std::sqrt(static_cast<float>(layer_sizes_[static_cast<std::size_t>(l)]));
    std::uniform_real_distribution<float> uniform(-bound, bound);
    WeightMap w = weight(l);
    for (Eigen::Index i = 0; i < w.size(); ++i) w.data()[i] = uniform(rng);
    BiasMap b = bias(l);
    for (Eigen::Index i = 0; i < b.size(); ++i) b[i] = uniform(rng);
  }
}

Mlp::WeightMap Mlp::weight(int layer) {
  const auto l = static_cast<std::size_t>(layer);
  return WeightMap(parameters_.data() + offsets_[l], layer_sizes_[l], layer_sizes_[l + 1]);
}

Mlp::ConstWeightMap Mlp::weight(int layer) const {
  const auto l = static_cast<std::size_t>(layer);
  return ConstWeightMap(parameters_.data() + offsets_[l], layer_sizes_[l], layer_sizes_[l + 1]);
}

Mlp::BiasMap Mlp::bias(int layer) {
  const auto l = static_cast<std::size_t>(layer);
  return BiasMap(parameters_.data() + offsets_[l] +
                     static_cast<std::ptrdiff_t>(layer_sizes_[l]) * layer_sizes_[l + 1],
                 layer_sizes_[l + 1]);
}

Mlp::ConstBiasMap Mlp::bias(int layer) const {
  const auto l = static_cast<std::size_t>(layer);
  return ConstBiasMap(parameters_.data() + offsets_[l] +
                          static_cast<std::ptrdiff_t>(layer_sizes_[l]) * layer_sizes_[l + 1],
                      layer_sizes_[l + 1]);
}

std::int64_t Mlp::forward_macs_per_sample() const {
  std::int64_t macs = 0;
  for (std::size_t l = 0; l + 1 < layer_sizes_.size(); ++l) {
    macs += static_cast<std::int64_t>(layer_sizes_[l]) * layer_sizes_[l + 1];
  }
  return macs;
}

void Mlp::forward(ConstRowMatrixRef input, MlpWorkspace& ws) const {
  forward_impl(input, nullptr, ws);
}

void Mlp::forward(ConstRowMatrixRef input_a, ConstRowMatrixRef input_b, MlpWorkspace& ws) const {
  forward_impl(input_a, &input_b, ws);
}

void Mlp::forward_impl(ConstRowMatrixRef input_a, const ConstRowMatrixRef* input_b,
                       MlpWorkspace& ws) const {
  MACT_CHECK(!empty()) << "forward on an empty Mlp";
  const Eigen::Index batch = input_a.rows();
  const Eigen::Index cols_a = input_a.cols();
  const Eigen::Index cols_b = input_b != nullptr ? input_b->cols() : 0;
  MACT_CHECK(batch >= 1) << "empty batch";
  MACT_CHECK(cols_a + cols_b == input_dim())
      << "input has " << cols_a << "+" << cols_b << " columns, network expects " << input_dim();
  MACT_CHECK(input_b == nullptr || input_b->rows() == batch) << "input parts differ in rows";

  const int layers = num_layers();
  if (ws.activations.size() != static_cast<std::size_t>(layers)) {
    ws.activations.resize(static_cast<std::size_t>(layers));
  }
  for (int l = 0; l < layers; ++l) {
    RowMatrix& z = ws.activations[static_cast<std::size_t>(l)];
    z.resize(batch, layer_sizes_[static_cast<std::size_t>(l) + 1]);
    const ConstWeightMap w = weight(l);
    // Start from the broadcast bias and let the GEMM accumulate into it: saves
    // the zero fill of `z = x W` and a separate bias pass.
    z.rowwise() = bias(l).transpose();
    if (l == 0) {
      z.noalias() += input_a * w.topRows(cols_a);
      if (cols_b > 0) z.noalias() += *input_b * w.bottomRows(cols_b);
    } else {
      z.noalias() += ws.activations[static_cast<std::size_t>(l) - 1] * w;
    }
    if (l + 1 < layers) z = z.cwiseMax(0.0f);
  }
}

void Mlp::backward(ConstRowMatrixRef input, ConstRowMatrixRef grad_output, MlpWorkspace& ws,
                   Eigen::VectorXf* grad_parameters, RowMatrix* grad_input) const {
  backward_impl(input, nullptr, grad_output, ws, grad_parameters, grad_input, nullptr);
}

void Mlp::backward(ConstRowMatrixRef input_a, ConstRowMatrixRef input_b,
                   ConstRowMatrixRef grad_output, MlpWorkspace& ws,
                   Eigen::VectorXf* grad_parameters, RowMatrix* grad_input_a,
                   RowMatrix* grad_input_b) const {
  backward_impl(input_a, &input_b, grad_output, ws, grad_parameters, grad_input_a, grad_input_b);
}

void Mlp::backward_deferring(ConstRowMatrixRef input, ConstRowMatrixRef grad_output,
                             MlpWorkspace& ws, Eigen::VectorXf* grad_parameters,
                             int deferred_layer, DeferredReady ready, void* context) const {
  MACT_CHECK(grad_parameters != nullptr && ready != nullptr) << "backward_deferring needs a gradient and a callback";
  MACT_CHECK(deferred_layer >= 0 && deferred_layer < num_layers() - 1)
      << "deferred layer " << deferred_layer << " of " << num_layers();
  backward_impl(input, nullptr, grad_output, ws, grad_parameters, nullptr, nullptr, deferred_layer,
                ready, context);
}

void Mlp::deferred_weight_gradient(ConstRowMatrixRef input, const MlpWorkspace& ws, int layer,
                                   Eigen::VectorXf* grad_parameters) const {
  MACT_CHECK(layer >= 0 && layer < num_layers() - 1 && grad_parameters != nullptr &&
             grad_parameters->size() == parameters_.size())
      << "deferred weight gradient of layer " << layer;
  const auto li = static_cast<std::size_t>(layer);
  const Eigen::Index in = layer_sizes_[li];
  const Eigen::Index out = layer_sizes_[li + 1];
  const Eigen::Index batch = ws.delta_deferred.rows();
  MACT_CHECK(ws.delta_deferred.cols() == out) << "no deferred gradient of layer " << layer << " in the workspace";
  // The same expressions as backward_impl's, so the same floats.
  const ConstStridedMap dz = strided(ws.delta_deferred.data(), batch, out, out);
  WeightMap gw(grad_parameters->data() + offsets_[li], in, out);
  BiasMap gb(grad_parameters->data() + offsets_[li] + in * out, out);
  if (layer > 0) {
    gw.noalias() = ws.activations[li - 1].transpose() * dz;
  } else {
    gw.noalias() = input.transpose() * dz;
  }
  gb.noalias() = dz.colwise().sum().transpose();
}

void Mlp::backward_impl(ConstRowMatrixRef input_a, const ConstRowMatrixRef* input_b,
                        ConstRowMatrixRef grad_output, MlpWorkspace& ws,
                        Eigen::VectorXf* grad_parameters, RowMatrix* grad_input_a,
                        RowMatrix* grad_input_b, int deferred_layer, DeferredReady ready,
                        void* context) const {
  const int layers = num_layers();
  MACT_CHECK(ws.activations.size() == static_cast<std::size_t>(layers))
      << "backward without a forward on this workspace";
  const Eigen::Index batch = ws.activations.back().rows();
  const Eigen::Index cols_a = input_a.cols();
  const Eigen::Index cols_b = input_b != nullptr ? input_b->cols() : 0;
  MACT_CHECK(grad_output.rows() == batch && grad_output.cols() == output_dim())
      << "grad_output is " << grad_output.rows() << "x" << grad_output.cols() << ", expected "
      << batch << "x" << output_dim();
  MACT_CHECK(input_a.rows() == batch && cols_a + cols_b == input_dim())
      << "backward input does not match the forward";
  if (grad_parameters != nullptr) grad_parameters->resize(parameters_.size());

  // dz of the current layer; starts as the caller's grad_output (linear output).
  const float* dz_data = grad_output.data();
  Eigen::Index dz_stride = grad_output.outerStride();
  bool into_a = true;
  for (int l = layers - 1; l >= 0; --l) {
    const auto li = static_cast<std::size_t>(l);
    const Eigen::Index in = layer_sizes_[li];
    const Eigen::Index out = layer_sizes_[li + 1];
    const ConstStridedMap dz = strided(dz_data, batch, out, dz_stride);
    const ConstWeightMap w = weight(l);
    if (grad_parameters != nullptr && l != deferred_layer) {
      WeightMap gw(grad_parameters->data() + offsets_[li], in, out);
      BiasMap gb(grad_parameters->data() + offsets_[li] + in * out, out);
      if (l > 0) {
        gw.noalias() = ws.activations[li - 1].transpose() * dz;
      } else if (cols_b == 0) {
        gw.noalias() = input_a.transpose() * dz;
      } else {
        gw.topRows(cols_a).noalias() = input_a.transpose() * dz;
        gw.bottomRows(cols_b).noalias() = input_b->transpose() * dz;
      }
      gb.noalias() = dz.colwise().sum().transpose();
    }
    if (l > 0) {
      // The deferred layer's dz gets a buffer of its own: it is read (by the
      // caller's deferred_weight_gradient) while the ping-pong goes on.
      const bool deferred_next = l - 1 == deferred_layer;
      RowMatrix& next = deferred_next ? ws.delta_deferred : into_a ? ws.delta_a : ws.delta_b;
      if (!deferred_next) into_a = !into_a;
      next.resize(batch, in);
      next.noalias() = dz * w.transpose();
      // ReLU'(z) = 1 where the activation is positive.
      const RowMatrix& activation = ws.activations[li - 1];
      next = (activation.array() > 0.0f).select(next, 0.0f);
      dz_data = next.data();
      dz_stride = in;
      if (deferred_next) ready(context);
    } else {
      if (grad_input_a != nullptr) {
        grad_input_a->resize(batch, cols_a);
        grad_input_a->noalias() = dz * w.topRows(cols_a).transpose();
      }
      if (grad_input_b != nullptr && cols_b > 0) {
        grad_input_b->resize(batch, cols_b);
        grad_input_b->noalias() = dz * w.bottomRows(cols_b).transpose();
      }
    }
  }
}

}  // namespace mact::common
