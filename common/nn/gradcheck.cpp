// Gradient checks against a double-precision forward pass written independently of Linear.
#include "nn/gradcheck.hpp"

#include <algorithm>
#include <cmath>

namespace rl::nn {
namespace {

using MatrixD = Eigen::MatrixXd;
using VectorD = Eigen::VectorXd;

MatrixD activate(Activation a, MatrixD z) {
  if (a == Activation::kRelu) return z.cwiseMax(0.0);
  if (a == Activation::kTanh) return z.array().tanh().matrix();
  return z;
}

// sum(c .* net(x)) in double, with the parameters p laid out as the Mlp lays them out.
double reference_loss(const Mlp& net, const VectorD& p, const MatrixD& x, const MatrixD& c, Activation hidden,
                      Activation output) {
  MatrixD h = x;
  Eigen::Index offset = 0;
  const auto& sizes = net.sizes();
  for (std::size_t i = 0; i + 1 < sizes.size(); ++i) {
    const int in = sizes[i], out = sizes[i + 1];
    const Eigen::Map<const MatrixD> W(p.data() + offset, out, in);
    const Eigen::Map<const VectorD> b(p.data() + offset + Eigen::Index{in} * out, out);
    offset += Linear::parameter_count(in, out);
    MatrixD z = W * h;
    z.colwise() += b;
    h = activate(i + 2 < sizes.size() ? hidden : output, std::move(z));
  }
  return (c.array() * h.array()).sum();
}

void record(GradCheckResult& r, double analytic, double numeric) {
  const double err = std::abs(analytic - numeric);
  r.max_abs_error = std::max(r.max_abs_error, err);
  r.max_rel_error = std::max(r.max_rel_error, err / std::max(std::abs(analytic) + std::abs(numeric), 1e-3));
  ++r.checked;
}

// The weights c of the check's loss L = sum(c .* y), one per output entry.
MatrixD loss_weights(const Mlp& net, Eigen::Index batch, Rng& rng) {
  MatrixD c(net.out(), batch);
  for (Eigen::Index i = 0; i < c.size(); ++i) c(i) = rng.uniform(-1, 1);
  return c;
}

// (L(v + h e_i) - L(v - h e_i)) / 2h, restoring v(i).
template <class Loss>
double central_difference(double& entry, double h, const Loss& loss) {
  const double saved = entry;
  entry = saved + h;
  const double up = loss();
  entry = saved - h;
  const double down = loss();
  entry = saved;
  return (up - down) / (2 * h);
}

}  // namespace

GradCheckResult check_parameter_gradients(Mlp& net, const Matrix& x, Rng& rng, int samples, double h) {
  const Activation hidden = net.hidden_activation(), output = net.output_activation();
  const MatrixD c = loss_weights(net, x.cols(), rng);
  const Matrix cf = c.cast<float>();
  net.zero_grad();
  net.forward(x);
  net.backward(cf);
  const Vector grads = net.gradients();

  VectorD p = net.parameters().cast<double>();
  const MatrixD xd = x.cast<double>();
  const Eigen::Index n = p.size();
  GradCheckResult r;
  const Eigen::Index count = samples <= 0 ? n : std::min<Eigen::Index>(samples, n);
  for (Eigen::Index k = 0; k < count; ++k) {
    const Eigen::Index i = samples <= 0 ? k : static_cast<Eigen::Index>(rng.uniform_int(static_cast<std::uint64_t>(n)));
    const double numeric = central_difference(p(i), h, [&] { return reference_loss(net, p, xd, c, hidden, output); });
    record(r, static_cast<double>(grads(i)), numeric);
  }
  return r;
}

GradCheckResult check_input_gradients(Mlp& net, const Matrix& x, Rng& rng, double h) {
  const Activation hidden = net.hidden_activation(), output = net.output_activation();
  const MatrixD c = loss_weights(net, x.cols(), rng);
  const Matrix cf = c.cast<float>();
  net.zero_grad();
  net.forward(x);
  const Matrix dx_full = net.backward_with_input(cf);
  net.forward(x);
  const Matrix dx_only = net.backward_input_only(cf);
  net.zero_grad();  // leave no gradients behind

  const VectorD p = net.parameters().cast<double>();
  MatrixD xd = x.cast<double>();
  GradCheckResult r;
  for (Eigen::Index i = 0; i < xd.size(); ++i) {
    const double numeric = central_difference(xd(i), h, [&] { return reference_loss(net, p, xd, c, hidden, output); });
    record(r, static_cast<double>(dx_full(i)), numeric);
    record(r, static_cast<double>(dx_only(i)), numeric);
  }
  r.checked = xd.size();  // each input once (compared for both backward variants)
  return r;
}

}  // namespace rl::nn
