// matmul() and linear_forward() on Eigen and on oneDNN (see matmul.hpp).
//
// oneDNN's matmul is row-major: dst (M x N) = src (M x K) * weights (K x N), each a 2-D tensor
// with arbitrary strides. Our matrices are column-major, and a column-major (r x c) matrix with
// leading dimension ld is the row-major (c x r) matrix of its transpose, strides {ld, 1}. So
// C = op(A) op(B) is handed to oneDNN as C^T = op(B)^T op(A)^T: src = op(B)^T, weights = op(A)^T,
// dst = C^T. For a Linear layer's forward pass (y = W x) that is y^T = x^T W^T, the same product
// PyTorch's nn.Linear runs, with the bias along dst's rows.
#include "nn/matmul.hpp"

#include <dnnl.hpp>
#include <omp.h>

#include <memory>
#include <stdexcept>
#include <vector>

namespace rl::nn {
namespace {

// ---------------------------------------------------------------------------------------- Eigen
void eigen_matmul(const ConstRef& A, Op op_a, const ConstRef& B, Op op_b, MatrixMap C, Accumulate acc) {
  // The same product expressions the layer used before the seam, so the Eigen bits are unchanged.
  const auto product = [&](const auto& a, const auto& b) {
    if (acc == Accumulate::kYes) C.noalias() += a * b;
    else C.noalias() = a * b;
  };
  if (op_a == Op::kN && op_b == Op::kN) product(A, B);
  else if (op_a == Op::kN) product(A, B.transpose());
  else if (op_b == Op::kN) product(A.transpose(), B);
  else product(A.transpose(), B.transpose());
}

void eigen_linear_forward(const ConstRef& W, const ConstVectorRef& b, const ConstRef& x, MatrixMap y, Activation act) {
  y.noalias() = W * x;  // eq. (3.1)
  y.colwise() += b;
  if (act == Activation::kRelu) relu_forward(y);
}

// --------------------------------------------------------------------------------------- oneDNN
using dnnl::memory;
using Dims = memory::dims;

// The row-major view of op(X)^T for a column-major X.
memory::desc transposed_view(const ConstRef& X, Op op) {
  const auto r = static_cast<memory::dim>(X.rows()), c = static_cast<memory::dim>(X.cols());
  const auto ld = static_cast<memory::dim>(X.outerStride());
  if (op == Op::kN) return memory::desc(Dims{c, r}, memory::data_type::f32, Dims{ld, 1});  // X^T
  return memory::desc(Dims{r, c}, memory::data_type::f32, Dims{1, ld});                    // (X^T)^T = X
}

// Everything that selects a primitive: shapes, strides, transposes and fused operations.
struct Key {
  Eigen::Index a_rows, a_cols, a_ld, b_rows, b_cols, b_ld, c_ld;
  Op op_a, op_b;
  Accumulate acc;
  bool bias;
  Activation act;
  bool operator==(const Key&) const = default;
};

struct Entry {
  Key key;
  dnnl::matmul prim;
  memory src, weights, bias, dst, scratchpad;
  std::vector<char> scratch;  // the primitive's own scratchpad, allocated once
};

class Onednn {
 public:
  Onednn() : engine_(dnnl::engine::kind::cpu, 0), stream_(engine_) {}

  Entry& entry(const Key& k, const ConstRef& A, const ConstRef& B, Eigen::Index c_rows, Eigen::Index c_cols) {
    for (auto& e : entries_)
      if (e->key == k) return *e;
    // op(A)^T is the weights, op(B)^T the source; dst = C^T, (c_cols x c_rows) with stride c_ld.
    const memory::desc weights_md = transposed_view(A, k.op_a);
    const memory::desc src_md = transposed_view(B, k.op_b);
    const auto m = static_cast<memory::dim>(c_cols), n = static_cast<memory::dim>(c_rows);
    const memory::desc dst_md(Dims{m, n}, memory::data_type::f32, Dims{static_cast<memory::dim>(k.c_ld), 1});
    const memory::desc bias_md = k.bias ? memory::desc(Dims{1, n}, memory::data_type::f32, Dims{n, 1}) : memory::desc();
    dnnl::post_ops ops;
    if (k.acc == Accumulate::kYes) ops.append_sum(1.0f);
    if (k.act == Activation::kRelu) ops.append_eltwise(1.0f, dnnl::algorithm::eltwise_relu, 0.0f, 0.0f);
    dnnl::primitive_attr attr;
    attr.set_post_ops(ops);
    attr.set_scratchpad_mode(dnnl::scratchpad_mode::user);
    const dnnl::matmul::primitive_desc pd(dnnl::matmul::desc(src_md, weights_md, bias_md, dst_md), attr, engine_);
    auto e = std::make_unique<Entry>();
    e->key = k;
    e->prim = dnnl::matmul(pd);
    e->src = memory(src_md, engine_, DNNL_MEMORY_NONE);
    e->weights = memory(weights_md, engine_, DNNL_MEMORY_NONE);
    if (k.bias) e->bias = memory(bias_md, engine_, DNNL_MEMORY_NONE);
    e->dst = memory(dst_md, engine_, DNNL_MEMORY_NONE);
    e->scratch.resize(pd.scratchpad_desc().get_size());
    e->scratchpad = memory(pd.scratchpad_desc(), engine_, e->scratch.empty() ? nullptr : e->scratch.data());
    entries_.push_back(std::move(e));
    return *entries_.back();
  }

  // Runs the primitive through the C API with a fixed argument array: the C++ API's
  // std::unordered_map of arguments would allocate on every call.
  void execute(Entry& e, const float* a, const float* b, const float* bias, float* c) {
    dnnl_memory_set_data_handle(e.weights.get(), const_cast<float*>(a));
    dnnl_memory_set_data_handle(e.src.get(), const_cast<float*>(b));
    dnnl_memory_set_data_handle(e.dst.get(), c);
    dnnl_exec_arg_t args[5] = {{DNNL_ARG_SRC, e.src.get()},
                               {DNNL_ARG_WEIGHTS, e.weights.get()},
                               {DNNL_ARG_DST, e.dst.get()},
                               {DNNL_ARG_SCRATCHPAD, e.scratchpad.get()},
                               {DNNL_ARG_BIAS, e.bias.get(/*allow_empty=*/true)}};
    int n = 4;
    if (bias) {
      dnnl_memory_set_data_handle(e.bias.get(), const_cast<float*>(bias));
      n = 5;
    }
    if (dnnl_primitive_execute(e.prim.get(), stream_.get(), n, args) != dnnl_success)
      throw std::runtime_error("oneDNN: matmul failed");
  }

 private:
  dnnl::engine engine_;
  dnnl::stream stream_;
  std::vector<std::unique_ptr<Entry>> entries_;  // a dozen shapes in a run: a linear search is enough
};

// The process's oneDNN state. Products run on one thread at a time (the training loop's; the
// batched evaluator steps its copies on threads but runs the actor on the calling thread), so the
// table of primitives needs no lock.
Onednn& onednn() {
  // One thread: runs are single-threaded, and sweeps put one run on each core. (oneDNN's OpenMP
  // runtime would otherwise start a thread per core inside every product.)
  static Onednn* instance = [] {
    omp_set_num_threads(1);
    hold_onednn_isa();  // a portable build: its level's kernels on every machine (nn/backend.hpp)
    return new Onednn();  // never destroyed, so no product at exit can outlive it
  }();
  return *instance;
}

bool is_vector_product(Eigen::Index c_rows, Eigen::Index c_cols) { return c_rows == 1 || c_cols == 1; }

void check_shapes(const ConstRef& A, Op op_a, const ConstRef& B, Op op_b, const MatrixMap& C) {
  const Eigen::Index m = op_a == Op::kN ? A.rows() : A.cols(), ka = op_a == Op::kN ? A.cols() : A.rows();
  const Eigen::Index kb = op_b == Op::kN ? B.rows() : B.cols(), n = op_b == Op::kN ? B.cols() : B.rows();
  if (ka != kb || C.rows() != m || C.cols() != n)
    throw std::invalid_argument("nn::matmul: shapes do not match (C = op(A) op(B))");
}

}  // namespace

void matmul(const ConstRef& A, Op op_a, const ConstRef& B, Op op_b, MatrixMap C, Accumulate acc) {
  check_shapes(A, op_a, B, op_b, C);
  if (C.size() == 0) return;
  if (backend() == Backend::kEigen || is_vector_product(C.rows(), C.cols())) {
    eigen_matmul(A, op_a, B, op_b, C, acc);
    return;
  }
  auto& dnn = onednn();
  const Key key{A.rows(), A.cols(), A.outerStride(), B.rows(), B.cols(), B.outerStride(), C.outerStride(),
                op_a, op_b, acc, false, Activation::kIdentity};
  dnn.execute(dnn.entry(key, A, B, C.rows(), C.cols()), A.data(), B.data(), nullptr, C.data());
}

void linear_forward(const ConstRef& W, const ConstVectorRef& b, const ConstRef& x, MatrixMap y, Activation act) {
  if (act == Activation::kTanh) throw std::invalid_argument("nn::linear_forward: only identity or ReLU is fused");
  check_shapes(W, Op::kN, x, Op::kN, y);
  if (b.size() != y.rows()) throw std::invalid_argument("nn::linear_forward: the bias must have one entry per output");
  if (y.size() == 0) return;
  if (backend() == Backend::kEigen || is_vector_product(y.rows(), y.cols())) {
    eigen_linear_forward(W, b, x, y, act);
    return;
  }
  auto& dnn = onednn();
  const Key key{W.rows(), W.cols(), W.outerStride(), x.rows(), x.cols(), x.outerStride(), y.outerStride(),
                Op::kN, Op::kN, Accumulate::kNo, true, act};
  dnn.execute(dnn.entry(key, W, x, y.rows(), y.cols()), W.data(), x.data(), b.data(), y.data());
}

}  // namespace rl::nn
