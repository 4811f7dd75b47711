// The actor-critic layer beyond its exercises: the critic with the action at the second layer
// (original DDPG), the Beta(4, 4) smoothing noise, and the checkpoint machinery (named state,
// replay buffer, CSV tables).
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>

#include "07_td3/td3.hpp"
#include "io/checkpoint_state.hpp"
#include "io/csv.hpp"
#include "nn/params.hpp"
#include "rl/replay_buffer.hpp"

using ch06::Matrix;

namespace {

Eigen::MatrixXd relu_net(const rl::nn::Mlp& net, Eigen::MatrixXd h, bool relu_last) {
  for (std::size_t i = 0; i < net.depth(); ++i) {
    h = (net.layer(i).W().cast<double>() * h).colwise() + net.layer(i).b().cast<double>();
    if (i + 1 < net.depth() || relu_last) h = h.cwiseMax(0.0);
  }
  return h;
}

// Q(s, a) of a critic whose action enters at the second layer, in double.
Eigen::MatrixXd q_double(ch06::Critic& c, const Eigen::MatrixXd& s, const Eigen::MatrixXd& a) {
  const auto nets = c.nets();
  REQUIRE(nets.size() == 2);
  const Eigen::MatrixXd h1 = relu_net(*nets[0], s, true);
  Eigen::MatrixXd in(h1.rows() + a.rows(), s.cols());
  in << h1, a;
  return relu_net(*nets[1], in, false);
}

std::filesystem::path scratch(const char* name) { return std::filesystem::temp_directory_path() / name; }

}  // namespace

TEST_SUITE("actor_critic") {
  TEST_CASE("critic with the action at the second layer: Q, weight gradients and action gradient") {
    rl::Rng rng(11);
    ch06::Critic critic(3, 2, {5, 4}, 1);
    REQUIRE(critic.action_layer() == 1);
    for (auto* net : critic.nets()) net->init_pytorch(rng);
    CHECK(critic.nets()[0]->sizes() == std::vector<int>{3, 5});
    CHECK(critic.nets()[1]->sizes() == std::vector<int>{7, 4, 1});
    const Matrix s = rl::nn::uniform_matrix(3, 4, rng, -1, 1), a = rl::nn::uniform_matrix(2, 4, rng, -1, 1);
    const Eigen::MatrixXd sd = s.cast<double>(), ad = a.cast<double>();
    const Matrix q = critic.forward(s, a);
    const Eigen::MatrixXd qd = q_double(critic, sd, ad);
    for (int j = 0; j < 4; ++j) CHECK(static_cast<double>(q(0, j)) == doctest::Approx(qd(0, j)).epsilon(1e-5));

    // dQ/da against central differences (L = sum_j Q_j, so dq = 1).
    const Matrix ones = Matrix::Ones(1, 4);
    critic.forward(s, a);
    const Matrix da = critic.action_gradient(ones);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 4; ++j) {
        Eigen::MatrixXd up = ad, down = ad;
        up(i, j) += 1e-6;
        down(i, j) -= 1e-6;
        const double numeric = (q_double(critic, sd, up).sum() - q_double(critic, sd, down).sum()) / 2e-6;
        CHECK(static_cast<double>(da(i, j)) == doctest::Approx(numeric).epsilon(1e-3).scale(1e-3));
      }

    // Weight gradients of sum_j Q_j in both networks, against central differences.
    critic.zero_grad();
    critic.forward(s, a);
    critic.backward(ones);
    for (auto* net : critic.nets()) {
      for (Eigen::Index k = 0; k < net->parameters().size(); ++k) {
        const float p = net->parameters()(k);
        net->parameters()(k) = p + 1e-3f;
        const double up = q_double(critic, sd, ad).sum();
        net->parameters()(k) = p - 1e-3f;
        const double down = q_double(critic, sd, ad).sum();
        net->parameters()(k) = p;
        const double h = static_cast<double>(p + 1e-3f) - static_cast<double>(p - 1e-3f);
        CHECK(static_cast<double>(net->gradients()(k)) == doctest::Approx((up - down) / h).epsilon(2e-3).scale(1e-3));
      }
    }
  }

  TEST_CASE("Beta(4, 4) smoothing noise: bounded by the clip, standard deviation clip / 3") {
    // The C-TD3 code's eps = (2 Beta(4,4) - 1) * 0.5: mean 0, variance 4 * 16/(64 * 9) * 0.25 = 1/36.
    rl::Rng rng(21);
    const int n = 100000;
    double sum = 0, sum_sq = 0;
    for (int i = 0; i < n; ++i) {
      const double e = (2 * ch07::beta_integer(rng, 4, 4) - 1) * 0.5;
      REQUIRE(std::abs(e) < 0.5);
      sum += e;
      sum_sq += e * e;
    }
    const double mean = sum / n, var = sum_sq / n - mean * mean;
    CHECK(std::abs(mean) < 5 * std::sqrt(1.0 / 36 / n));
    CHECK(var == doctest::Approx(1.0 / 36).epsilon(0.02));
  }

  TEST_CASE("checkpoint state: every kind of value comes back bit for bit; a mismatch is refused") {
    rl::Rng r(5);
    r.normal();  // leaves a cached normal in the state
    std::int64_t counter = 42;
    double x = 0.1 + 0.2;
    bool flag = true;
    std::vector<double> v = {1.0 / 3, -2.5};
    rl::nn::Mlp net({3, 4, 2});
    net.init_pytorch(r);
    rl::CheckpointState state;
    state.rng("r", r);
    state.i64("counter", counter);
    state.f64("x", x);
    state.boolean("flag", flag);
    state.f64s("v", v);
    state.network(net, "net.");
    const auto path = scratch("rl_test_state.bin");
    state.save(path);
    const rl::nn::Vector params = net.parameters();
    const double next_normal = rl::Rng(r).normal();
    counter = 0;
    x = 0;
    flag = false;
    v = {0, 0};
    net.parameters().setZero();
    r = rl::Rng(99);
    state.load(path);
    CHECK(counter == 42);
    CHECK(x == 0.1 + 0.2);
    CHECK(flag);
    CHECK(v[0] == 1.0 / 3);
    CHECK(net.parameters() == params);
    CHECK(r.normal() == next_normal);
    // A state with another architecture refuses the file and changes nothing.
    rl::nn::Mlp other({3, 5, 2});
    rl::CheckpointState wrong;
    wrong.i64("counter", counter);
    wrong.network(other, "net.");
    counter = 7;
    CHECK_THROWS(wrong.load(path));
    CHECK(counter == 7);
    std::filesystem::remove(path);
  }

  TEST_CASE("replay buffer and CSV tables survive a checkpoint") {
    rl::ReplayBuffer buffer(2, 1, 5);
    for (int i = 0; i < 7; ++i) {  // wraps: slots hold transitions 5, 6, 2, 3, 4
      const std::vector<float> o = {float(i), float(-i)}, a = {0.5f * float(i)};
      buffer.add(o, a, float(i), o, i == 3, i == 4);
    }
    const auto path = scratch("rl_test_replay.bin");
    rl::nn::save_tensors(path, buffer.tensors());
    rl::ReplayBuffer restored(2, 1, 5);
    restored.restore_extent(buffer.size(), buffer.next_index());
    rl::nn::load_tensors(path, restored.tensors());
    std::filesystem::remove(path);
    rl::Batch a, b;
    rl::Rng r1(3), r2(3);
    buffer.sample(16, r1, a);
    restored.sample(16, r2, b);
    CHECK(a.obs == b.obs);
    CHECK(a.rewards == b.rewards);
    CHECK(a.terminated == b.terminated);
    CHECK(a.truncated == b.truncated);
    CHECK(restored.next_index() == buffer.next_index());
    CHECK_THROWS(restored.restore_extent(3, 0));  // not full, so the next slot must be 3

    rl::CsvTable t({"step", "value"});
    t.row(1, 0.5);
    t.row(2, -1.25);
    rl::CsvTable u({"step", "value"});
    u.restore(t.str());
    CHECK(u.str() == t.str());
    rl::CsvTable w({"step", "other"});
    CHECK_THROWS(w.restore(t.str()));
  }

  TEST_CASE("checkpoint state: a retired name is left out by save, and read and dropped by load") {
    const auto older_file = scratch("rl_retired_older.bin"), newer_file = scratch("rl_retired_newer.bin");
    std::int64_t a = 11, b = 22;
    bool flag = true;
    rl::CheckpointState older;  // an earlier build's layout: a switch between two values
    older.i64("a", a);
    older.boolean("agent.switch", flag);
    older.i64("b", b);
    older.save(older_file);
    std::int64_t a2 = 0, b2 = 0;
    rl::CheckpointState newer;
    newer.i64("a", a2);
    newer.retired("agent.switch");
    newer.i64("b", b2);
    newer.load(older_file);
    CHECK_MESSAGE((a2 == 11 && b2 == 22), "the values around the retired one come back from the older file");
    newer.save(newer_file);
    std::int64_t a3 = 0, b3 = 0;
    rl::CheckpointState plain;  // the layout newer builds write: no switch
    plain.i64("a", a3);
    plain.i64("b", b3);
    plain.load(newer_file);
    CHECK_MESSAGE((a3 == 11 && b3 == 22), "save() leaves the retired name out");
    newer.load(newer_file);  // and a newer build reads its own files
    std::int64_t c = 0;
    rl::CheckpointState other;  // a file that differs in another way is still refused, with today's message
    other.i64("a", a3);
    other.retired("agent.switch");
    other.i64("c", c);
    CHECK_THROWS_WITH(other.load(older_file), doctest::Contains("holds 3 tensors, expected 2"));
    std::filesystem::remove(older_file);
    std::filesystem::remove(newer_file);
  }
}
