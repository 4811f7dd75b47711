// The two backends of the network layer's products (nn/matmul.hpp): oneDNN against Eigen on every
// product a Linear layer makes (forward with bias and ReLU, the three backward variants), on the
// shapes of the deep RL chapters and on awkward ones; whole networks; gradient checks on both;
// oneDNN's bits the same from call to call.
#include <doctest/doctest.h>

#include <cmath>
#include <tuple>
#include <vector>

#include "core/error.hpp"
#include "nn/backend.hpp"
#include "nn/gradcheck.hpp"
#include "nn/matmul.hpp"
#include "nn/mlp.hpp"
#include "nn/params.hpp"

using rl::nn::Accumulate;
using rl::nn::Backend;
using rl::nn::Matrix;
using rl::nn::MatrixMap;
using rl::nn::Op;

namespace {

// Selects a backend for one scope and restores Eigen (the tests' default) after it.
struct UseBackend {
  explicit UseBackend(Backend b) { rl::nn::set_backend(b); }
  ~UseBackend() { rl::nn::set_backend(Backend::kEigen); }
};

Matrix random_matrix(Eigen::Index rows, Eigen::Index cols, rl::Rng& rng) {
  return rl::nn::uniform_matrix(rows, cols, rng, -1.0, 1.0);
}

// The two backends' results differ by rounding only: float sums of k products, each bounded by
// the sum of |a_ij b_jk|. Relative to that bound, 1e-5 is a few float epsilons times sqrt(k).
double relative_difference(const Matrix& x, const Matrix& y, const Matrix& bound) {
  return ((x - y).array().abs() / (bound.array() + 1e-6f)).maxCoeff();
}

Matrix op(const Matrix& m, Op o) { return o == Op::kN ? m : Matrix(m.transpose()); }

}  // namespace

TEST_SUITE("nn backend") {
  TEST_CASE("nn backend: names parse and anything else is refused") {
    CHECK(rl::nn::parse_backend("eigen") == Backend::kEigen);
    CHECK(rl::nn::parse_backend("onednn") == Backend::kOnednn);
    CHECK_FALSE(rl::nn::parse_backend("mkl").has_value());
    CHECK_THROWS_AS(rl::nn::set_backend(std::string("blas")), rl::UsageError);
    CHECK(rl::nn::backend() == Backend::kEigen);
    const auto json = rl::nn::backend_json();
    CHECK(json["nn"]["backend"] == "eigen");
    UseBackend dnn(Backend::kOnednn);
    CHECK(rl::nn::backend_json()["nn"]["onednn_version"] == rl::nn::onednn_version());
    CHECK_FALSE(rl::nn::onednn_isa().empty());
  }

  TEST_CASE("nn backend: matmul agrees on every transpose, with and without accumulation") {
    rl::Rng rng(11);
    // (m, n, k): TD3's products (batch 256, 256 units, Hopper's 11 + 3 inputs), DQN's, a batched
    // evaluation (10 columns), td3-2018's 400-300 at batch 100, and single rows and columns.
    const std::vector<std::tuple<int, int, int>> shapes = {
        {256, 256, 14}, {256, 256, 256}, {14, 256, 256}, {256, 14, 256}, {400, 100, 11}, {300, 100, 400},
        {256, 10, 256}, {1, 256, 256}, {256, 1, 256}, {256, 256, 1}, {7, 5, 3}, {64, 32, 4}};
    for (const auto& [m, n, k] : shapes)
      for (const Op oa : {Op::kN, Op::kT})
        for (const Op ob : {Op::kN, Op::kT})
          for (const Accumulate acc : {Accumulate::kNo, Accumulate::kYes}) {
            CAPTURE(m);
            CAPTURE(n);
            CAPTURE(k);
            CAPTURE(static_cast<int>(oa));
            CAPTURE(static_cast<int>(ob));
            CAPTURE(static_cast<int>(acc));
            const Matrix A = oa == Op::kN ? random_matrix(m, k, rng) : random_matrix(k, m, rng);
            const Matrix B = ob == Op::kN ? random_matrix(k, n, rng) : random_matrix(n, k, rng);
            const Matrix C0 = random_matrix(m, n, rng);
            Matrix bound = op(A, oa).cwiseAbs() * op(B, ob).cwiseAbs();
            if (acc == Accumulate::kYes) bound += C0.cwiseAbs();
            Matrix ce = C0, cd = C0;
            rl::nn::matmul(A, oa, B, ob, MatrixMap(ce.data(), m, n), acc);
            {
              UseBackend dnn(Backend::kOnednn);
              rl::nn::matmul(A, oa, B, ob, MatrixMap(cd.data(), m, n), acc);
            }
            // Eigen against the textbook product, then oneDNN against Eigen.
            const Matrix exact = (acc == Accumulate::kYes ? C0 : Matrix::Zero(m, n)) + op(A, oa) * op(B, ob);
            CHECK(relative_difference(ce, exact, bound) < 1e-5);
            CHECK(relative_difference(cd, ce, bound) < 1e-5);
          }
  }

  TEST_CASE("nn backend: views with a leading dimension larger than their rows are read correctly") {
    rl::Rng rng(12);
    const Matrix big = random_matrix(40, 30, rng), other = random_matrix(20, 17, rng);
    const auto A = big.topLeftCorner(25, 20);  // outer stride 40
    Matrix ce(25, 17), cd(25, 17);
    rl::nn::matmul(A, Op::kN, other, Op::kN, MatrixMap(ce.data(), 25, 17));
    {
      UseBackend dnn(Backend::kOnednn);
      rl::nn::matmul(A, Op::kN, other, Op::kN, MatrixMap(cd.data(), 25, 17));
    }
    const Matrix bound = A.cwiseAbs() * other.cwiseAbs();
    CHECK(relative_difference(ce, Matrix(A * other), bound) < 1e-5);
    CHECK(relative_difference(cd, ce, bound) < 1e-5);
  }

  TEST_CASE("nn backend: the fused forward (bias, ReLU) agrees with the unfused one") {
    rl::Rng rng(13);
    for (const auto act : {rl::nn::Activation::kIdentity, rl::nn::Activation::kRelu})
      for (const auto& [out, in, batch] :
           std::vector<std::tuple<int, int, int>>{{256, 17, 256}, {1, 256, 256}, {6, 256, 10}, {256, 11, 1}}) {
        CAPTURE(out);
        CAPTURE(in);
        CAPTURE(batch);
        const Matrix W = random_matrix(out, in, rng), x = random_matrix(in, batch, rng);
        const rl::nn::Vector b = random_matrix(out, 1, rng);
        Matrix ye(out, batch), yd(out, batch);
        rl::nn::linear_forward(W, rl::nn::ConstVectorMap(b.data(), out), x, MatrixMap(ye.data(), out, batch), act);
        {
          UseBackend dnn(Backend::kOnednn);
          rl::nn::linear_forward(W, rl::nn::ConstVectorMap(b.data(), out), x, MatrixMap(yd.data(), out, batch), act);
        }
        Matrix reference = (W * x).colwise() + b;
        if (act == rl::nn::Activation::kRelu) reference = reference.cwiseMax(0.0f);
        const Matrix bound = (W.cwiseAbs() * x.cwiseAbs()).colwise() + b.cwiseAbs();
        CHECK(relative_difference(ye, reference, bound) < 1e-5);
        CHECK(relative_difference(yd, ye, bound) < 1e-5);
      }
    Matrix y(3, 2);
    CHECK_THROWS_AS(rl::nn::linear_forward(Matrix::Ones(3, 2), rl::nn::ConstVectorMap(y.data(), 3), Matrix::Ones(2, 2),
                                           MatrixMap(y.data(), 3, 2), rl::nn::Activation::kTanh),
                    std::invalid_argument);
  }

  TEST_CASE("nn backend: bad shapes are refused on both backends") {
    for (const Backend b : {Backend::kEigen, Backend::kOnednn}) {
      UseBackend use(b);
      Matrix C(3, 3);
      CHECK_THROWS_AS(rl::nn::matmul(Matrix::Ones(3, 4), Op::kN, Matrix::Ones(5, 3), Op::kN, MatrixMap(C.data(), 3, 3)),
                      std::invalid_argument);
      CHECK_THROWS_AS(rl::nn::matmul(Matrix::Ones(3, 4), Op::kN, Matrix::Ones(4, 2), Op::kN, MatrixMap(C.data(), 3, 3)),
                      std::invalid_argument);
    }
  }

  TEST_CASE("nn backend: a TD3 critic and actor give the same outputs and gradients on both") {
    rl::Rng rng(14);
    rl::nn::Mlp critic({23, 256, 256, 1}),
        actor({17, 256, 256, 6}, rl::nn::Activation::kRelu, rl::nn::Activation::kTanh);
    critic.init_pytorch(rng);
    actor.init_pytorch(rng);
    const Matrix xc = random_matrix(23, 256, rng), xa = random_matrix(17, 256, rng);
    const Matrix dq = random_matrix(1, 256, rng), da = random_matrix(6, 256, rng);
    auto run = [&](rl::nn::Mlp& net, const Matrix& x, const Matrix& dy) {
      net.zero_grad();
      const Matrix y = net.forward(x);
      const Matrix dx = net.backward_with_input(dy);
      return std::tuple<Matrix, Matrix, rl::nn::Vector>(y, dx, net.gradients());
    };
    for (auto* pair : {&critic, &actor}) {
      const Matrix& x = pair == &critic ? xc : xa;
      const Matrix& dy = pair == &critic ? dq : da;
      const auto [ye, dxe, ge] = run(*pair, x, dy);
      UseBackend dnn(Backend::kOnednn);
      const auto [yd, dxd, gd] = run(*pair, x, dy);
      const auto [yd2, dxd2, gd2] = run(*pair, x, dy);
      // Relative to each quantity's scale: three layers of float sums of up to 256 terms.
      CHECK((yd - ye).cwiseAbs().maxCoeff() <= 1e-5f * (1 + ye.cwiseAbs().maxCoeff()));
      CHECK((dxd - dxe).cwiseAbs().maxCoeff() <= 1e-4f * dxe.cwiseAbs().maxCoeff());
      CHECK((gd - ge).cwiseAbs().maxCoeff() <= 1e-4f * ge.cwiseAbs().maxCoeff());
      // oneDNN is deterministic: the same bits on every call.
      CHECK(yd2 == yd);
      CHECK(dxd2 == dxd);
      CHECK(gd2 == gd);
    }
  }

  TEST_CASE("nn backend: gradient checks pass on both backends") {
    for (const Backend b : {Backend::kEigen, Backend::kOnednn}) {
      CAPTURE(rl::nn::backend_name(b));
      UseBackend use(b);
      rl::Rng rng(15);
      rl::nn::Mlp critic({23, 256, 256, 1});
      critic.init_pytorch(rng);
      const Matrix x = random_matrix(23, 16, rng);
      CHECK(rl::nn::check_parameter_gradients(critic, x, rng, 400).max_rel_error < 1e-3);
      CHECK(rl::nn::check_input_gradients(critic, x, rng).max_rel_error < 1e-3);
      rl::nn::Mlp actor({11, 64, 64, 3}, rl::nn::Activation::kRelu, rl::nn::Activation::kTanh);
      actor.init_pytorch(rng);
      const Matrix xa = random_matrix(11, 32, rng);
      CHECK(rl::nn::check_parameter_gradients(actor, xa, rng).max_rel_error < 1e-4);
      CHECK(rl::nn::check_input_gradients(actor, xa, rng).max_rel_error < 1e-4);
    }
  }
}
