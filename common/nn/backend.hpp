// Which matrix library runs the network layer's products (nn/matmul.hpp): one per process.
//
//   cli.setting("--backend", cfg.backend, rl::nn::kBackendHelp)->check(rl::nn::backend_check());
//   rl::nn::set_backend(cfg.backend);            // after parsing, before the first product
//   RunFolder::open(cli, run, path, 1, rl::nn::backend_json());   // recorded in config.json
//
// Same seed, same build, same thread count and the same instruction set (backend_json's "isa"):
// the same bits. The two backends round differently, so a run's backend is one of its settings.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "io/cli.hpp"

namespace rl::nn {

enum class Backend { kEigen, kOnednn };

// The executables' default: oneDNN, the faster one (issue 13; tools/bench/README.md). The process
// itself starts on Eigen (set_backend changes it), so unit tests run the reference.
inline constexpr const char* kDefaultBackend = "onednn";
inline constexpr const char* kBackendHelp =
    "matrix library of the network layer: onednn (the default, faster) or eigen (the reference; other rounding)";

Backend backend();                         // the process's backend
void set_backend(Backend b);
void set_backend(const std::string& name);  // "eigen" or "onednn"; anything else throws UsageError
std::string_view backend_name(Backend b);   // "eigen" or "onednn"
std::optional<Backend> parse_backend(std::string_view name);
CLI::Validator backend_check();             // for the --backend setting

std::string onednn_version();  // e.g. "2.6.3"
std::string onednn_isa();      // the instruction set oneDNN's kernels use on this CPU, e.g. "avx512_core"
// A portable build (RL_PORTABLE) holds oneDNN to its ISA level on every machine (avx512_core or
// avx2). oneDNN fixes its ISA at its first query, so this runs before any: matmul's first product
// and onednn_isa() call it.
void hold_onednn_isa();

// {"nn": {"backend": ..., "onednn_version": ..., "onednn_isa": ..., "threads": 1}} for config.json.
nlohmann::json backend_json();

}  // namespace rl::nn
