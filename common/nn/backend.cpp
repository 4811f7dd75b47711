// The process's matrix backend and what a run records about it.
#include "nn/backend.hpp"

#include <dnnl.h>

#include <stdexcept>

#include "core/error.hpp"

namespace rl::nn {
namespace {
Backend g_backend = Backend::kEigen;
}  // namespace

Backend backend() { return g_backend; }
void set_backend(Backend b) { g_backend = b; }

void set_backend(const std::string& name) {
  const auto b = parse_backend(name);
  if (!b) throw UsageError("--backend: '" + name + "' is not a backend; allowed: eigen, onednn");
  set_backend(*b);
}

std::string_view backend_name(Backend b) { return b == Backend::kEigen ? "eigen" : "onednn"; }

std::optional<Backend> parse_backend(std::string_view name) {
  if (name == "eigen") return Backend::kEigen;
  if (name == "onednn") return Backend::kOnednn;
  return std::nullopt;
}

CLI::Validator backend_check() { return rl::one_of({"eigen", "onednn"}); }

std::string onednn_version() {
  const dnnl_version_t* v = dnnl_version();
  return std::to_string(v->major) + "." + std::to_string(v->minor) + "." + std::to_string(v->patch);
}

void hold_onednn_isa() {
#if defined(RL_PORTABLE)
  static const bool held = [] {
    // x86-64-v4: AVX-512 (avx512_core, not the later extensions some CPUs add); x86-64-v3: AVX2.
    const bool v4 = std::string_view(RL_PORTABLE) == "x86-64-v4";
    if (dnnl_set_max_cpu_isa(v4 ? dnnl_cpu_isa_avx512_core : dnnl_cpu_isa_avx2) != dnnl_success)
      throw std::runtime_error("oneDNN: cannot hold its kernels to one ISA (it was queried before)");
    return true;
  }();
  (void)held;
#endif
}

std::string onednn_isa() {
  hold_onednn_isa();
  switch (dnnl_get_effective_cpu_isa()) {
    case dnnl_cpu_isa_sse41: return "sse41";
    case dnnl_cpu_isa_avx: return "avx";
    case dnnl_cpu_isa_avx2: return "avx2";
    case dnnl_cpu_isa_avx2_vnni: return "avx2_vnni";
    case dnnl_cpu_isa_avx512_core: return "avx512_core";
    case dnnl_cpu_isa_avx512_core_vnni: return "avx512_core_vnni";
    case dnnl_cpu_isa_avx512_core_bf16: return "avx512_core_bf16";
    case dnnl_cpu_isa_avx512_core_amx: return "avx512_core_amx";
    default: return "other";
  }
}

nlohmann::json backend_json() {
  nlohmann::json nn = {{"backend", backend_name(g_backend)}, {"threads", 1}};
  if (g_backend == Backend::kOnednn) {
    nn["onednn_version"] = onednn_version();
    nn["onednn_isa"] = onednn_isa();
  }
  return {{"nn", nn}};
}

}  // namespace rl::nn
