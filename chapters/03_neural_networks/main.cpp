// ch03_neural_networks: fit a one-dimensional regression and a two-dimensional function with the
// Mlp of common/nn, trained by Adam on minibatches, after checking its gradients against finite
// differences. Writes gradient_check.csv, training.csv, fit_1d.csv, fit_2d.csv and summary.json.
// See README.md in this folder.
#include <chrono>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "io/progress.hpp"
#include "io/run_folder.hpp"
#include "nn/adam.hpp"
#include "nn/backend.hpp"
#include "nn/gradcheck.hpp"
#include "nn/loss.hpp"
#include "nn/mlp.hpp"
#include "random/rng.hpp"

namespace {

using rl::nn::Matrix;

// The program's settings. Each one's doc is its --help text, where main() registers it.
struct Config {
  std::string problem = "both";
  std::string backend = rl::nn::kDefaultBackend;
  int hidden = 64;
  std::string activation = "relu";
  std::string loss = "mse";
  int steps = 4000;
  int batch_size = 64;
  double learning_rate = 1e-3;
  int eval_freq = 100;
  int train_points = 256;
  double noise = 0.1;
};

// The two target functions. 1-d: a wiggle on a parabola; 2-d: a product of waves.
double target_1d(double x) { return std::sin(3 * x) + 0.3 * x * x; }
double target_2d(double x, double y) { return std::sin(std::numbers::pi * x) * std::cos(std::numbers::pi * y); }

struct Dataset {
  Matrix x;  // (in x N)
  Matrix y;  // (1 x N)
};

struct Problem {
  std::string name;
  Dataset train, test;
};

Problem make_1d(const Config& cfg, rl::Rng& rng) {
  Problem p{"1d", {Matrix(1, cfg.train_points), Matrix(1, cfg.train_points)}, {Matrix(1, 401), Matrix(1, 401)}};
  for (int i = 0; i < cfg.train_points; ++i) {
    const double x = rng.uniform(-2, 2);
    p.train.x(0, i) = static_cast<float>(x);
    p.train.y(0, i) = static_cast<float>(target_1d(x) + cfg.noise * rng.normal());
  }
  for (int i = 0; i < 401; ++i) {  // the test set: a noiseless grid
    const double x = -2 + 4.0 * i / 400;
    p.test.x(0, i) = static_cast<float>(x);
    p.test.y(0, i) = static_cast<float>(target_1d(x));
  }
  return p;
}

Problem make_2d(const Config& cfg, rl::Rng& rng) {
  const int n = cfg.train_points * 4, g = 41;
  Problem p{"2d", {Matrix(2, n), Matrix(1, n)}, {Matrix(2, g * g), Matrix(1, g * g)}};
  for (int i = 0; i < n; ++i) {
    const double x = rng.uniform(-1, 1), y = rng.uniform(-1, 1);
    p.train.x(0, i) = static_cast<float>(x);
    p.train.x(1, i) = static_cast<float>(y);
    p.train.y(0, i) = static_cast<float>(target_2d(x, y));
  }
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j) {
      const double x = -1 + 2.0 * i / (g - 1), y = -1 + 2.0 * j / (g - 1);
      const int k = i * g + j;
      p.test.x(0, k) = static_cast<float>(x);
      p.test.x(1, k) = static_cast<float>(y);
      p.test.y(0, k) = static_cast<float>(target_2d(x, y));
    }
  return p;
}

float loss_of(const Config& cfg, const rl::nn::ConstRef& prediction, const rl::nn::ConstRef& target, Matrix& grad) {
  auto g = rl::nn::columns(grad, prediction.rows(), prediction.cols());
  return cfg.loss == "mse" ? rl::nn::mse_loss(prediction, target, g) : rl::nn::huber_loss(prediction, target, g);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string program = rl::program_name(argv[0]);
  return rl::run_main(program, [&] {
    Config cfg;
    rl::Cli cli(program, "Fit a 1-d regression and a 2-d function with the network layer of common/nn");
    cli.setting("--problem", cfg.problem, "which fits to run")->check(rl::one_of({"1d", "2d", "both"}));
    cli.setting("--hidden", cfg.hidden, "units per hidden layer (two hidden layers)")->check(rl::in_range(1, 4096));
    cli.setting("--activation", cfg.activation, "hidden activation")->check(rl::one_of({"relu", "tanh"}));
    cli.setting("--loss", cfg.loss, "training loss")->check(rl::one_of({"mse", "huber"}));
    cli.setting("--steps", cfg.steps, "Adam steps per problem")->check(rl::at_least(1));
    cli.setting("--batch-size", cfg.batch_size, "samples per step")->check(rl::in_range(1, 65536));
    cli.setting("--learning-rate", cfg.learning_rate, "Adam's learning rate")->check(rl::in_range(0, 1, rl::kOpenLow));
    cli.setting("--eval-freq", cfg.eval_freq, "steps between rows of training.csv")->check(rl::at_least(1));
    cli.setting("--train-points", cfg.train_points, "training samples (the 2-d problem uses 4x)")
        ->check(rl::at_least(1));
    cli.setting("--noise", cfg.noise, "noise std on the 1-d targets")->check(rl::at_least(0));
    cli.setting("--backend", cfg.backend, rl::nn::kBackendHelp)->check(rl::nn::backend_check());
    rl::RunOptions& run = cli.run_options();
    cli.parse(argc, argv);
    rl::nn::set_backend(cfg.backend);
    const auto default_path = rl::default_run_path("neural_networks", cfg.problem, "default", run.seed);
    if (rl::RunFolder::finished_already(run, default_path)) return 0;  // --resume of a finished run
    rl::exit_if_dry_run(cli, run);  // every setting checked: print the config.toml, write nothing
    const auto start_time = std::chrono::steady_clock::now();
    const auto hidden = cfg.activation == "relu" ? rl::nn::Activation::kRelu : rl::nn::Activation::kTanh;

    // 1. Gradient check of the architecture we are about to train, on a small random batch.
    rl::CsvTable gradient_check({"problem", "what", "checked", "max_abs_error", "max_rel_error"});
    std::vector<Problem> problems;
    rl::Rng data_1d = rl::Rng::stream(run.seed, "data/1d"), data_2d = rl::Rng::stream(run.seed, "data/2d");
    if (cfg.problem != "2d") problems.push_back(make_1d(cfg, data_1d));  // each its own stream: --problem 2d
    if (cfg.problem != "1d") problems.push_back(make_2d(cfg, data_2d));  // gives the same 2-d data as both

    rl::CsvTable training({"problem", "step", "train_loss", "test_loss"});
    rl::CsvTable fit_1d({"x", "target", "prediction"});
    rl::CsvTable fit_2d({"x", "y", "target", "prediction"});
    nlohmann::json summary = nlohmann::json::object();
    for (Problem& p : problems) {
      const int in = static_cast<int>(p.train.x.rows());
      rl::nn::Mlp net({in, cfg.hidden, cfg.hidden, 1}, hidden);
      rl::Rng init_rng = rl::Rng::stream(run.seed, "init/" + p.name);
      net.init_pytorch(init_rng);

      rl::Rng check_rng = rl::Rng::stream(run.seed, "gradcheck/" + p.name);
      const Matrix probe = p.train.x.leftCols(std::min<Eigen::Index>(8, p.train.x.cols()));
      const auto params = rl::nn::check_parameter_gradients(net, probe, check_rng, 500);
      const auto inputs = rl::nn::check_input_gradients(net, probe, check_rng);
      gradient_check.row(p.name, "parameters", params.checked, params.max_abs_error, params.max_rel_error);
      gradient_check.row(p.name, "inputs", inputs.checked, inputs.max_abs_error, inputs.max_rel_error);
      fmt::print("{}: gradient check, max relative error {:.2e} over {} sampled parameters, {:.2e} over {} inputs\n",
                 p.name, params.max_rel_error, params.checked, inputs.max_rel_error, inputs.checked);

      // 2. Training: minibatches drawn with replacement, Adam, the loss of --loss.
      rl::nn::Adam adam(net.parameters().size(), {.learning_rate = cfg.learning_rate});
      rl::Rng batch_rng = rl::Rng::stream(run.seed, "batches/" + p.name);
      Matrix xb(in, cfg.batch_size), yb(1, cfg.batch_size), grad;
      auto evaluate = [&](const Dataset& d) {
        const Matrix prediction = net.forward(d.x);
        return loss_of(cfg, prediction, d.y, grad);
      };
      rl::Progress progress("fit " + p.name, static_cast<std::uint64_t>(cfg.steps), !run.quiet);
      float test_loss = evaluate(p.test);
      training.row(p.name, 0, evaluate(p.train), test_loss);
      for (int step = 1; step <= cfg.steps; ++step) {
        for (int j = 0; j < cfg.batch_size; ++j) {
          const auto i = static_cast<Eigen::Index>(batch_rng.uniform_int(static_cast<std::uint64_t>(p.train.x.cols())));
          xb.col(j) = p.train.x.col(i);
          yb(0, j) = p.train.y(0, i);
        }
        const auto prediction = net.forward(xb);
        loss_of(cfg, prediction, yb, grad);
        net.zero_grad();
        net.backward(rl::nn::columns(grad, 1, cfg.batch_size));
        adam.step(net.parameters(), net.gradients());
        if (step % cfg.eval_freq == 0 || step == cfg.steps) {
          test_loss = evaluate(p.test);
          training.row(p.name, step, evaluate(p.train), test_loss);
        }
        progress.update(static_cast<std::uint64_t>(step), test_loss);
      }
      progress.finish();

      const Matrix prediction = net.forward(p.test.x);
      for (Eigen::Index k = 0; k < p.test.x.cols(); ++k) {
        if (in == 1) fit_1d.row(p.test.x(0, k), p.test.y(0, k), prediction(0, k));
        else fit_2d.row(p.test.x(0, k), p.test.x(1, k), p.test.y(0, k), prediction(0, k));
      }
      summary[p.name] = {{"final_test_loss", test_loss},
                         {"gradient_check_max_rel_error", std::max(params.max_rel_error, inputs.max_rel_error)}};
      fmt::print("{}: final {} on the test grid {:.3e}\n", p.name, cfg.loss, test_loss);
    }
    summary["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();

    const auto folder = rl::RunFolder::open(cli, run, default_path, 1, rl::nn::backend_json());
    folder.save("gradient_check.csv", gradient_check);
    folder.save("training.csv", training);
    if (fit_1d.size()) folder.save("fit_1d.csv", fit_1d);
    if (fit_2d.size()) folder.save("fit_2d.csv", fit_2d);
    folder.save("summary.json", summary);
    fmt::print("wrote {}\n", folder.path().string());
    return 0;
  });
}
