#pragma once
/// Dense float32 matrices used across the learning code. Batches are row-major:
/// one row per sample, so a sample's features are contiguous.

#include <Eigen/Core>

namespace mact::common {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Vector = Eigen::VectorXf;

}  // namespace mact::common
