// The network layer beyond the exercises: tanh and whole-network gradients, losses, Polyak
// averaging and copies, save/load (bit-exact round trip; corrupted and mismatched files refused),
// determinism.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "nn/adam.hpp"
#include "nn/gradcheck.hpp"
#include "nn/loss.hpp"
#include "nn/mlp.hpp"
#include "nn/params.hpp"
#include "nn/serialize.hpp"

namespace fs = std::filesystem;
using rl::nn::Matrix;
using rl::nn::Vector;

namespace {
Matrix random_matrix(Eigen::Index rows, Eigen::Index cols, rl::Rng& rng, double scale = 1.0) {
  return rl::nn::uniform_matrix(rows, cols, rng, -scale, scale);
}
fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("rl_test_nn_" + name + "_" + std::to_string(::getpid()));
}
}  // namespace

TEST_SUITE("nn") {
  TEST_CASE("nn: tanh networks (the actor) match finite differences") {
    rl::Rng rng(3);
    rl::nn::Mlp actor({6, 32, 32, 3}, rl::nn::Activation::kRelu, rl::nn::Activation::kTanh);
    actor.init_pytorch(rng);
    const Matrix x = random_matrix(6, 11, rng, 2.0);
    CHECK(rl::nn::check_parameter_gradients(actor, x, rng).max_rel_error < 1e-4);
    CHECK(rl::nn::check_input_gradients(actor, x, rng).max_rel_error < 1e-4);
    rl::nn::Mlp all_tanh({4, 8, 2}, rl::nn::Activation::kTanh, rl::nn::Activation::kIdentity);
    all_tanh.init_pytorch(rng);
    CHECK(rl::nn::check_parameter_gradients(all_tanh, random_matrix(4, 5, rng), rng).max_rel_error < 1e-4);
  }

  TEST_CASE("nn: a TD3-sized critic (256-256) matches finite differences on sampled parameters") {
    rl::Rng rng(5);
    rl::nn::Mlp critic({23, 256, 256, 1});
    critic.init_pytorch(rng);
    const Matrix x = random_matrix(23, 16, rng, 1.5);
    CHECK(rl::nn::check_parameter_gradients(critic, x, rng, 400).max_rel_error < 1e-3);
    CHECK(rl::nn::check_input_gradients(critic, x, rng).max_rel_error < 1e-3);
  }

  TEST_CASE("nn: bad shapes are refused, not silently miscomputed") {
    rl::nn::Mlp net({5, 16, 2});
    const Matrix x = Matrix::Random(5, 4), big = Matrix::Random(9, 4), narrow = Matrix::Random(4, 4);
    const Matrix wide_t = Matrix::Random(4, 5);
    CHECK_THROWS_AS(net.forward(narrow), std::invalid_argument);
    CHECK_THROWS_AS(net.forward(big.topRows(5)), std::invalid_argument);  // a row block is not contiguous
    CHECK_THROWS_AS(net.forward(wide_t.transpose()), std::invalid_argument);  // nor is a transpose
    net.forward(x);
    CHECK_THROWS_AS(net.backward(Matrix::Random(3, 4)), std::invalid_argument);
    CHECK_THROWS_AS(net.layer(1).backward(Matrix::Random(2, 5)), std::invalid_argument);
  }

  TEST_CASE("nn: backward_input_only gives the same input gradient and no weight gradients") {
    rl::Rng rng(6);
    rl::nn::Mlp net({5, 16, 2});
    net.init_pytorch(rng);
    const Matrix x = random_matrix(5, 4, rng), dy = random_matrix(2, 4, rng);
    net.zero_grad();
    net.forward(x);
    const Matrix full = net.backward_with_input(dy);
    net.zero_grad();
    net.forward(x);
    const Matrix only = net.backward_input_only(dy);
    CHECK((full - only).cwiseAbs().maxCoeff() == 0.0f);
    CHECK(net.gradients().cwiseAbs().maxCoeff() == 0.0f);
  }

  TEST_CASE("nn: MSE and Huber losses and their gradients against finite differences") {
    rl::Rng rng(7);
    const Matrix pred = random_matrix(1, 50, rng, 3.0), target = random_matrix(1, 50, rng, 3.0);
    Matrix grad(1, 50);
    for (const bool huber : {false, true}) {
      const float loss = huber ? rl::nn::huber_loss(pred, target, rl::nn::MatrixMap(grad.data(), 1, 50))
                               : rl::nn::mse_loss(pred, target, rl::nn::MatrixMap(grad.data(), 1, 50));
      auto reference = [&](const Eigen::VectorXd& p) {
        double total = 0;
        for (Eigen::Index i = 0; i < p.size(); ++i) {
          const double e = p(i) - static_cast<double>(target(0, i));
          total += huber ? (std::abs(e) <= 1 ? 0.5 * e * e : std::abs(e) - 0.5) : e * e;
        }
        return total / static_cast<double>(p.size());
      };
      Eigen::VectorXd p = pred.transpose().cast<double>();
      CHECK(loss == doctest::Approx(reference(p)).epsilon(1e-5));
      for (Eigen::Index i = 0; i < p.size(); ++i) {
        const double h = 1e-6, saved = p(i);
        p(i) = saved + h;
        const double up = reference(p);
        p(i) = saved - h;
        const double down = reference(p);
        p(i) = saved;
        CHECK(grad(0, i) == doctest::Approx((up - down) / (2 * h)).epsilon(1e-4));
      }
    }
  }

  TEST_CASE("nn: PyTorch's default initialisation bounds, and DDPG's final layer") {
    rl::Rng rng(8);
    rl::nn::Mlp net({17, 256, 6});
    net.init_pytorch(rng);
    CHECK(net.layer(0).W().cwiseAbs().maxCoeff() <= 1.0f / std::sqrt(17.0f));
    CHECK(net.layer(0).W().cwiseAbs().maxCoeff() > 0.9f / std::sqrt(17.0f));
    CHECK(net.layer(1).b().cwiseAbs().maxCoeff() <= 1.0f / 16.0f);
    net.init_ddpg(rng);
    CHECK(net.layer(1).W().cwiseAbs().maxCoeff() <= 3e-3f);
    CHECK(net.layer(0).W().cwiseAbs().maxCoeff() > 0.2f);
  }

  TEST_CASE("nn: Polyak averaging, hard copy, parameter noise") {
    rl::Rng rng(10);
    rl::nn::Mlp online({3, 4, 2}), target({3, 4, 2});
    online.init_pytorch(rng);
    target.init_pytorch(rng);
    const Vector before = target.parameters();
    rl::nn::polyak_update(target, online, 0.005f);
    const Vector expected = 0.995f * before + 0.005f * online.parameters();
    CHECK((target.parameters() - expected).cwiseAbs().maxCoeff() < 1e-7f);
    rl::nn::hard_copy(target, online);
    CHECK(target.parameters() == online.parameters());
    rl::Rng noise(11);
    rl::nn::add_gaussian_noise(target, 0.01, noise);
    const Vector diff = target.parameters() - online.parameters();
    const double std = std::sqrt(diff.cast<double>().squaredNorm() / static_cast<double>(diff.size()));
    CHECK(std > 0.005);
    CHECK(std < 0.02);
    rl::nn::Mlp other({3, 5, 2});
    CHECK_THROWS_AS(rl::nn::hard_copy(other, online), std::invalid_argument);
  }

  TEST_CASE("nn: same seed, same bits (initialisation, forward, backward, Adam)") {
    auto run = [] {
      rl::Rng rng = rl::Rng::stream(42, "init");
      rl::nn::Mlp net({4, 32, 32, 2});
      net.init_pytorch(rng);
      rl::nn::Adam adam(net.parameters().size(), {});
      rl::Rng data = rl::Rng::stream(42, "data");
      for (int step = 0; step < 20; ++step) {
        const Matrix x = random_matrix(4, 64, data), dy = random_matrix(2, 64, data);
        net.forward(x);
        net.zero_grad();
        net.backward(dy);
        adam.step(net.parameters(), net.gradients());
      }
      return Vector(net.parameters());
    };
    const Vector a = run(), b = run();
    CHECK(std::memcmp(a.data(), b.data(), sizeof(float) * static_cast<std::size_t>(a.size())) == 0);
  }

  TEST_CASE("nn: save and load round trip is bit-exact, optimiser state included") {
    rl::Rng rng(12);
    rl::nn::Mlp net({3, 8, 1});
    net.init_pytorch(rng);
    rl::nn::Adam adam(net.parameters().size(), {});
    net.gradients().setConstant(0.1f);
    adam.step(net.parameters(), net.gradients());
    const auto path = temp_file("roundtrip");
    auto tensors = rl::nn::network_tensors(net, "critic.");
    for (auto& t : rl::nn::optimizer_tensors(adam, "critic.")) tensors.push_back(t);
    rl::nn::save_tensors(path, tensors);

    rl::nn::Mlp loaded({3, 8, 1});
    rl::nn::Adam loaded_adam(loaded.parameters().size(), {});
    auto into = rl::nn::network_tensors(loaded, "critic.");
    for (auto& t : rl::nn::optimizer_tensors(loaded_adam, "critic.")) into.push_back(t);
    rl::nn::load_tensors(path, into);
    CHECK(std::memcmp(loaded.parameters().data(), net.parameters().data(), 4 * 41) == 0);
    CHECK(loaded_adam.m() == adam.m());
    CHECK(loaded_adam.v() == adam.v());
    CHECK(loaded_adam.steps() == 1);
    fs::remove(path);
  }

  TEST_CASE("nn: truncated, corrupted and mismatched files are refused and nothing is loaded") {
    rl::Rng rng(13);
    rl::nn::Mlp net({3, 8, 1});
    net.init_pytorch(rng);
    const auto path = temp_file("corrupt");
    rl::nn::save_tensors(path, rl::nn::network_tensors(net, ""));
    const std::string good = rl::read_file(path);

    auto refused = [&](const std::string& bytes, rl::nn::Mlp& target, const std::string& expected) {
      rl::write_file_atomic(path, bytes);
      const Vector before = target.parameters();
      std::string message;
      try {
        rl::nn::load_tensors(path, rl::nn::network_tensors(target, ""));
      } catch (const std::runtime_error& e) {
        message = e.what();
      }
      CAPTURE(message);
      CHECK(message.find(expected) != std::string::npos);
      CHECK(target.parameters() == before);  // never half-loaded
    };
    rl::nn::Mlp fresh({3, 8, 1});
    refused(good.substr(0, good.size() - 20), fresh, "checksum");
    refused(good.substr(0, 10), fresh, "too short");
    std::string flipped = good;
    flipped[good.size() / 2] = static_cast<char>(flipped[good.size() / 2] ^ 1);
    refused(flipped, fresh, "checksum");
    refused("NOTATENSORFILE-xxxxxxxxxxxxxxxx", fresh, "bad magic");
    rl::nn::Mlp wider({3, 9, 1});
    refused(good, wider, "expected");
    rl::nn::Mlp same_count({40, 1});  // 41 parameters too, but another architecture
    refused(good, same_count, "3-8-1");
    rl::nn::Mlp tanh_out({3, 8, 1}, rl::nn::Activation::kRelu, rl::nn::Activation::kTanh);
    refused(good, tanh_out, "expected");
    fs::remove(path);
  }

  TEST_CASE("nn: load_network rebuilds a saved network from its file alone, and refuses other files") {
    rl::Rng rng(14);
    rl::nn::Mlp actor({5, 16, 7, 2}, rl::nn::Activation::kRelu, rl::nn::Activation::kTanh);
    actor.init_pytorch(rng);
    const auto path = temp_file("network");
    rl::nn::save_tensors(path, rl::nn::network_tensors(actor, "actor_target."));
    const rl::nn::SavedNetwork saved = rl::nn::load_network(path);
    CHECK(saved.prefix == "actor_target.");
    CHECK(saved.net.sizes() == std::vector<int>{5, 16, 7, 2});
    CHECK(saved.net.hidden_activation() == rl::nn::Activation::kRelu);
    CHECK(saved.net.output_activation() == rl::nn::Activation::kTanh);
    CHECK(saved.net.parameters() == actor.parameters());

    auto refused = [&](const std::vector<rl::nn::NamedTensor>& tensors, const std::string& expected) {
      rl::nn::save_tensors(path, tensors);
      std::string message;
      try {
        rl::nn::load_network(path);
      } catch (const rl::UsageError& e) {
        message = e.what();
      }
      INFO("load_network must refuse this file with a message naming the problem: " << message);
      CHECK(message.find(expected) != std::string::npos);
    };
    rl::nn::Adam adam(actor.parameters().size(), {});
    auto two = rl::nn::network_tensors(actor, "actor.");
    for (auto& t : rl::nn::optimizer_tensors(adam, "actor.")) two.push_back(t);
    refused(two, "holds 4 tensors; a network file holds 1");
    rl::nn::Vector v = rl::nn::Vector::Zero(3);
    refused({rl::nn::tensor("weights", v)}, "is not a network's parameters");
    refused({rl::nn::tensor("actor.params[3-2; relu, tanh]", v)}, "is 3x1, expected 8x1");  // the name says 8
    refused({rl::nn::tensor("actor.params[3-0; relu, tanh]", v)}, "layer size outside");
    fs::remove(path);
  }
}
