// The network layer's matrix types: float32, column-major, one sample per column, so an
// (obs_dim x batch) matrix is a batch of observations. Layers own their output and gradient
// buffers and hand out Maps onto their first `batch` columns; a buffer grows once, to the largest
// batch seen, and is never freed in a training loop (no allocation in a steady-state step).
#pragma once

#include <Eigen/Core>

namespace rl::nn {

using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic>;  // column-major
using Vector = Eigen::Matrix<float, Eigen::Dynamic, 1>;
using MatrixMap = Eigen::Map<Matrix>;
using ConstMatrixMap = Eigen::Map<const Matrix>;
using VectorMap = Eigen::Map<Vector>;
using ConstVectorMap = Eigen::Map<const Vector>;
using ConstRef = Eigen::Ref<const Matrix>;  // any contiguous float matrix: Matrix, Map, leftCols(n)
using ConstVectorRef = Eigen::Ref<const Vector>;

// A view of the first `cols` columns of `buffer`, growing the buffer (once) if it is too small.
inline MatrixMap columns(Matrix& buffer, Eigen::Index rows, Eigen::Index cols) {
  if (buffer.rows() != rows || buffer.cols() < cols) buffer.resize(rows, cols);
  return MatrixMap(buffer.data(), rows, cols);
}

}  // namespace rl::nn
