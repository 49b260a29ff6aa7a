#pragma once
/// Dense float32 matrices used across the learning code. Batches are row-major:
/// one row per sample, so a sample's features are contiguous.

#include <Eigen/Core>

namespace mact::common {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Vector = Eigen::VectorXf;

/// A read-only view of a row-major batch: a whole RowMatrix, or a block of one
/// (rows and/or columns; columns keep the parent's row stride). Passing a
/// column-major matrix makes Eigen copy it into a temporary, so don't.
using ConstRowMatrixRef = Eigen::Ref<const RowMatrix>;
/// A writable view of a row-major batch (blocks allowed, see ConstRowMatrixRef).
using RowMatrixRef = Eigen::Ref<RowMatrix>;

}  // namespace mact::common
