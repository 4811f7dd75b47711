// bench_td3_update: times one full TD3 training step with the network layer of common/nn, on each
// of its backends (Eigen, oneDNN), next to this machine's GEMM rate for the step's own matrix
// shapes (Eigen, OpenBLAS, oneDNN) and the same step in PyTorch (Debian's python3-torch), all
// measured in one run.
//   bench_td3_update [--seconds S] [--json | --breakdown] [--no-torch] [--backend eigen|onednn|both]
//                    [--task Hopper|HalfCheetah|td3-2018|both|all]
// See tools/bench/README.md for what it measures and what we tried.
#include <cblas.h>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "io/build_info.hpp"
#include "io/cli.hpp"
#include "io/process.hpp"
#include "nn/backend.hpp"
#include "nn/params.hpp"
#include "gemm_step.hpp"
#include "td3_step.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// Best rates of several functions measured in interleaved rounds: this machine is a shared VM whose
// speed drifts by tens of percent over seconds, so each round times every function back to back and
// the best round of each is kept (the least disturbed one). Returns calls per second.
std::vector<double> best_rates(const std::vector<std::function<void()>>& fns, double seconds) {
  for (const auto& fn : fns)
    for (int i = 0; i < 10; ++i) fn();  // warm-up: buffers sized, caches and pages touched
  const int rounds = 9;
  const double per_call = seconds / (rounds * static_cast<double>(fns.size()));
  std::vector<double> best(fns.size(), 0.0);
  for (int round = 0; round < rounds; ++round) {
    for (std::size_t f = 0; f < fns.size(); ++f) {
      long n = 0;
      const auto start = Clock::now();
      double elapsed = 0;
      while (n < 4 || elapsed < per_call) {
        fns[f]();
        ++n;
        elapsed = std::chrono::duration<double>(Clock::now() - start).count();
      }
      best[f] = std::max(best[f], static_cast<double>(n) / elapsed);
    }
  }
  return best;
}

std::map<std::string, double> run_torch(const std::string& env, double seconds, std::string& note) {
  std::map<std::string, double> rates;
  const std::string script = std::string(RL_SOURCE_DIR) + "/tools/bench/td3_update_torch.py";
  const auto [status, out] =
      rl::run_command(env + " /usr/bin/python3 " + rl::shell_quote(script) + " " + fmt::format("{}", seconds));
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    try {
      const auto j = nlohmann::json::parse(line);
      rates[j.at("shape").get<std::string>()] = j.at("steps_per_s").get<double>();
    } catch (const std::exception&) {
    }
  }
  if (rates.empty()) {
    note = status != 0 && out.find("No module named 'torch'") != std::string::npos
               ? "PyTorch is not installed (Debian package python3-torch): torch columns skipped"
               : "PyTorch peer failed: " + out.substr(0, 200);
  }
  return rates;
}

// This core's single-precision FMA peak: 16 independent chains of 512-bit FMAs (enough to cover
// the FMA latency on two units), best of several rounds. 0 without AVX-512.
double fma_peak_gflops() {
#if defined(__AVX512F__)
  // Sixteen named accumulators (an array may be kept in memory by the optimiser).
  // Distinct starting values, or the compiler may merge identical chains.
  __m512 c0 = _mm512_set1_ps(0.00f), c1 = _mm512_set1_ps(0.01f), c2 = _mm512_set1_ps(0.02f),
         c3 = _mm512_set1_ps(0.03f), c4 = _mm512_set1_ps(0.04f), c5 = _mm512_set1_ps(0.05f),
         c6 = _mm512_set1_ps(0.06f), c7 = _mm512_set1_ps(0.07f), c8 = _mm512_set1_ps(0.08f),
         c9 = _mm512_set1_ps(0.09f), c10 = _mm512_set1_ps(0.10f), c11 = _mm512_set1_ps(0.11f),
         c12 = _mm512_set1_ps(0.12f), c13 = _mm512_set1_ps(0.13f), c14 = _mm512_set1_ps(0.14f),
         c15 = _mm512_set1_ps(0.15f);
  const __m512 a = _mm512_set1_ps(0.999f), b = _mm512_set1_ps(1e-4f);
  double best = 0;
  for (int round = 0; round < 9; ++round) {
    const long n = 4000000;
    const auto start = Clock::now();
    for (long i = 0; i < n; ++i) {
      c0 = _mm512_fmadd_ps(c0, a, b), c1 = _mm512_fmadd_ps(c1, a, b), c2 = _mm512_fmadd_ps(c2, a, b);
      c3 = _mm512_fmadd_ps(c3, a, b), c4 = _mm512_fmadd_ps(c4, a, b), c5 = _mm512_fmadd_ps(c5, a, b);
      c6 = _mm512_fmadd_ps(c6, a, b), c7 = _mm512_fmadd_ps(c7, a, b), c8 = _mm512_fmadd_ps(c8, a, b);
      c9 = _mm512_fmadd_ps(c9, a, b), c10 = _mm512_fmadd_ps(c10, a, b), c11 = _mm512_fmadd_ps(c11, a, b);
      c12 = _mm512_fmadd_ps(c12, a, b), c13 = _mm512_fmadd_ps(c13, a, b), c14 = _mm512_fmadd_ps(c14, a, b);
      c15 = _mm512_fmadd_ps(c15, a, b);
    }
    const double s = std::chrono::duration<double>(Clock::now() - start).count();
    best = std::max(best, static_cast<double>(n) * 16 * 32 / s / 1e9);
  }
  const __m512 sum = _mm512_add_ps(
      _mm512_add_ps(_mm512_add_ps(_mm512_add_ps(c0, c1), _mm512_add_ps(c2, c3)),
                    _mm512_add_ps(_mm512_add_ps(c4, c5), _mm512_add_ps(c6, c7))),
      _mm512_add_ps(_mm512_add_ps(_mm512_add_ps(c8, c9), _mm512_add_ps(c10, c11)),
                    _mm512_add_ps(_mm512_add_ps(c12, c13), _mm512_add_ps(c14, c15))));
  if (_mm512_reduce_add_ps(sum) == 12345.0f) std::puts("");  // keeps the loop from being optimised away
  return best;
#else
  return 0.0;
#endif
}

nlohmann::json or_null(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

// A network shape the benchmark times: a task's dimensions, the hidden layers, the batch.
struct Shape {
  std::string name;
  int obs, act;
  std::vector<int> hidden;
  int batch;
};

}  // namespace

int main(int argc, char** argv) {
  return rl::run_main("bench_td3_update", [&] {
    rl::Cli cli("bench_td3_update", "Time one TD3 training step against this machine's GEMM rate and PyTorch");
    double seconds = 5;
    bool json = false, no_torch = false, breakdown = false;
    std::string shape = "all", backend_choice = "both";
    cli.app().add_option("--seconds", seconds, "measuring time per column and shape")->check(rl::in_range(0.1, 600))
        ->capture_default_str();
    cli.app().add_flag("--json", json, "one JSON object per shape per line");
    cli.app().add_flag("--no-torch", no_torch, "skip the PyTorch columns");
    cli.app().add_flag("--breakdown", breakdown, "also time each part of the step (microseconds per call)")
        ->excludes("--json");
    cli.app()
        .add_option("--task", shape,
                    "which shapes: Hopper, HalfCheetah (256-256, batch 256), td3-2018 (Hopper's dimensions, 400-300, "
                    "batch 100), both (the first two) or all")
        ->check(rl::one_of({"Hopper", "HalfCheetah", "td3-2018", "both", "all"}))
        ->capture_default_str();
    cli.app().add_option("--backend", backend_choice, "the network layer's backend: eigen, onednn or both")
        ->check(rl::one_of({"eigen", "onednn", "both"}))
        ->capture_default_str();
    cli.parse(argc, argv);

    std::vector<Shape> shapes;
    const bool all = shape == "all", both = shape == "both";
    if (all || both || shape == "Hopper") shapes.push_back({"Hopper", 11, 3, {256, 256}, 256});
    if (all || both || shape == "HalfCheetah") shapes.push_back({"HalfCheetah", 17, 6, {256, 256}, 256});
    if (all || shape == "td3-2018") shapes.push_back({"td3-2018", 11, 3, {400, 300}, 100});
    std::vector<rl::nn::Backend> backends;
    if (backend_choice != "onednn") backends.push_back(rl::nn::Backend::kEigen);
    if (backend_choice != "eigen") backends.push_back(rl::nn::Backend::kOnednn);

    // OpenBLAS (the GEMM column, and PyTorch's BLAS) must run on one thread like everything else:
    // Debian's libopenblas0-pthread otherwise uses every core.
    openblas_set_num_threads(1);
    std::string torch_note;
    std::map<std::string, double> torch_plain, torch_tuned, torch_one;
    if (!no_torch) {
      // "As a user runs it": this environment, untouched, with torch.set_num_threads(1) as the
      // script calls it. NOTE: Debian's torch reaches OpenBLAS as a generic BLAS and does not pass
      // that setting on, so its products still use two threads; the third column pins them to one.
      // Tuned: OpenBLAS's AVX-512 kernels forced (Debian's 0.3.21 does not pick them on Zen 5 by
      // itself) and the malloc setting.
      const std::string tuned_env =
          "OPENBLAS_CORETYPE=COOPERLAKE "
          "GLIBC_TUNABLES=glibc.malloc.mmap_threshold=67108864:glibc.malloc.trim_threshold=268435456";
      torch_plain = run_torch("", seconds, torch_note);
      if (!torch_plain.empty()) {
        torch_tuned = run_torch(tuned_env, seconds, torch_note);
        torch_one = run_torch(tuned_env + " OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1", seconds, torch_note);
      }
    } else {
      torch_note = "--no-torch: torch columns skipped";
    }

    const double peak = fma_peak_gflops();
    if (!json) {
      fmt::print("One TD3 training step (one thread; actor update every 2nd step)\n");
      fmt::print("CPU: {}; FMA peak of one core: {:.1f} GFLOP/s; oneDNN {} ({})\n", rl::cpu_model(), peak,
                 rl::nn::onednn_version(), rl::nn::onednn_isa());
      if (!torch_note.empty()) fmt::print("note: {}\n", torch_note);
      fmt::print("{:<12} {:<7} {:>8} {:>10} {:>8} {:>10} {:>9} {:>8} {:>7} {:>7} {:>7} {:>7} {:>8} {:>8} {:>8}\n",
                 "shape", "backend", "steps/s", "MFLOP/step", "GFLOP/s", "Eigen GEMM", "OpenBLAS", "oneDNN", "of GEMM",
                 "torch", "tuned", "1-thread", "x torch", "x tuned", "x 1-thr");
    }
    using Library = rl::bench::GemmStep::Library;
    for (const Shape& sh : shapes) {
      const std::string& name = sh.name;
      // One step per backend and the three GEMM-only steps, timed in the same interleaved rounds.
      std::vector<std::unique_ptr<rl::bench::Td3Step>> steps;
      for (const auto b : backends) {
        rl::nn::set_backend(b);
        steps.push_back(std::make_unique<rl::bench::Td3Step>(sh.obs, sh.act, sh.hidden, sh.batch, 1));
      }
      const auto& gemm_list = steps.front()->gemms();
      rl::bench::GemmStep eigen_gemms(gemm_list, Library::kEigen), blas_gemms(gemm_list, Library::kOpenblas),
          dnn_gemms(gemm_list, Library::kOnednn);
      std::vector<std::function<void()>> fns;
      for (std::size_t i = 0; i < backends.size(); ++i)
        fns.push_back([&, i] { rl::nn::set_backend(backends[i]); steps[i]->run(); });
      fns.push_back([&] { eigen_gemms.run(); });
      fns.push_back([&] { blas_gemms.run(); });
      fns.push_back([&] { rl::nn::set_backend(rl::nn::Backend::kOnednn); dnn_gemms.run(); });
      const auto rates = best_rates(fns, seconds);
      const std::size_t g0 = backends.size();
      const double flops = steps.front()->flops_per_step();
      const double gemm_eigen = rates[g0] * flops / 1e9;
      const double gemm_blas = rates[g0 + 1] * flops / 1e9;
      const double gemm_dnn = rates[g0 + 2] * flops / 1e9;
      const std::optional<double> torch = torch_plain.count(name) ? std::optional(torch_plain[name]) : std::nullopt;
      const std::optional<double> tuned = torch_tuned.count(name) ? std::optional(torch_tuned[name]) : std::nullopt;
      const std::optional<double> one = torch_one.count(name) ? std::optional(torch_one[name]) : std::nullopt;
      std::optional<double> best_torch;
      for (const auto& t : {torch, tuned, one})
        if (t) best_torch = std::max(best_torch.value_or(0.0), *t);
      for (std::size_t bi = 0; bi < backends.size(); ++bi) {
        const bool is_dnn = backends[bi] == rl::nn::Backend::kOnednn;
        const double steps_per_s = rates[bi];
        const double gflops = steps_per_s * flops / 1e9;
        const double own_gemm = is_dnn ? gemm_dnn : gemm_eigen;  // the ceiling of this backend's own products
        const std::optional<double> ratio = torch ? std::optional(steps_per_s / *torch) : std::nullopt;
        const std::optional<double> ratio_tuned = tuned ? std::optional(steps_per_s / *tuned) : std::nullopt;
        const std::optional<double> ratio_one = one ? std::optional(steps_per_s / *one) : std::nullopt;
        const std::optional<double> ratio_best = best_torch ? std::optional(steps_per_s / *best_torch) : std::nullopt;
        if (json) {
          fmt::print("{}\n", nlohmann::json{{"shape", name},
                                            {"backend", rl::nn::backend_name(backends[bi])},
                                            {"steps_per_s", steps_per_s},
                                            {"flops_per_step", flops},
                                            {"gflops", gflops},
                                            {"gemm_gflops", gemm_eigen},
                                            {"gemm_openblas_gflops", gemm_blas},
                                            {"gemm_onednn_gflops", gemm_dnn},
                                            {"fma_peak_gflops", peak > 0 ? nlohmann::json(peak) : nullptr},
                                            {"fraction_of_gemm", gflops / own_gemm},
                                            {"torch_steps_per_s", or_null(torch)},
                                            {"ratio_vs_torch", or_null(ratio)},
                                            {"torch_tuned_steps_per_s", or_null(tuned)},
                                            {"ratio_vs_torch_tuned", or_null(ratio_tuned)},
                                            {"torch_one_thread_steps_per_s", or_null(one)},
                                            {"ratio_vs_torch_one_thread", or_null(ratio_one)},
                                            {"ratio_vs_best_torch", or_null(ratio_best)}}
                                            .dump());
        } else {
          auto cell = [](const std::optional<double>& v, const char* f) {
            return v ? fmt::format(fmt::runtime(f), *v) : "-";
          };
          fmt::print(
              "{:<12} {:<7} {:>8.1f} {:>10.1f} {:>8.1f} {:>10.1f} {:>9.1f} {:>8.1f} {:>6.0f}% {:>7} {:>7} {:>8} {:>8} "
              "{:>8} {:>8}\n",
              name, rl::nn::backend_name(backends[bi]), steps_per_s, flops / 1e6, gflops, gemm_eigen, gemm_blas,
              gemm_dnn,
              100 * gflops / own_gemm, cell(torch, "{:.1f}"), cell(tuned, "{:.1f}"), cell(one, "{:.1f}"),
              cell(ratio, "{:.2f}x"), cell(ratio_tuned, "{:.2f}x"), cell(ratio_one, "{:.2f}x"));
        }
      }
    }
    rl::nn::set_backend(rl::nn::Backend::kEigen);
    if (breakdown) {
      // Where a step's time goes: each part alone, best of interleaved rounds, microseconds per call.
      for (const auto b : backends)
      for (const Shape& sh : shapes) {
        rl::nn::set_backend(b);
        const std::string& name = sh.name;
        const int obs = sh.obs, act = sh.act, batch = sh.batch, h1 = sh.hidden.at(0), h2 = sh.hidden.at(1);
        rl::Rng rng(7);
        rl::nn::Mlp actor({obs, h1, h2, act}, rl::nn::Activation::kRelu, rl::nn::Activation::kTanh);
        rl::nn::Mlp critic({obs + act, h1, h2, 1}), target(critic);
        actor.init_pytorch(rng);
        critic.init_pytorch(rng);
        rl::nn::Adam adam(critic.parameters().size(), {});
        const rl::nn::Matrix sa = rl::nn::Matrix::Random(obs + act, batch), s = rl::nn::Matrix::Random(obs, batch);
        const rl::nn::Matrix dq = rl::nn::Matrix::Constant(1, batch, 1.0f / static_cast<float>(batch));
        const rl::nn::Matrix da = rl::nn::Matrix::Random(act, batch);
        rl::nn::Matrix noise(act, batch);
        const std::vector<std::pair<std::string, std::function<void()>>> parts = {
            {"critic forward", [&] { critic.forward(sa); }},
            {"critic forward + backward", [&] { critic.forward(sa); critic.zero_grad(); critic.backward(dq); }},
            {"critic forward + input-only backward", [&] { critic.forward(sa); critic.backward_input_only(dq); }},
            {"actor forward + backward", [&] { actor.forward(s); actor.zero_grad(); actor.backward(da); }},
            {"Adam step (one critic)", [&] { adam.step(critic.parameters(), critic.gradients()); }},
            {"Polyak update (one critic)", [&] { rl::nn::polyak_update(target, critic, 0.005f); }},
            {"smoothing noise (act x batch normals)",
             [&] {
               for (Eigen::Index i = 0; i < noise.size(); ++i) noise(i) = static_cast<float>(rng.normal());
             }},
        };
        std::vector<std::function<void()>> fns;
        for (const auto& p : parts) fns.push_back(p.second);
        const auto rates = best_rates(fns, seconds);
        fmt::print("\n{} (obs {}, act {}, {}-{}, batch {}) on {}: time per call\n", name, obs, act, h1, h2, batch,
                   rl::nn::backend_name(b));
        for (std::size_t i = 0; i < parts.size(); ++i)
          fmt::print("  {:<40} {:>8.1f} us\n", parts[i].first, 1e6 / rates[i]);
      }
    }
    return 0;
  });
}
