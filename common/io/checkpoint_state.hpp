// The state a checkpoint saves, gathered by name: float tensors, integers, doubles (stored
// bit for bit), random streams, networks and optimisers. save() writes one tensor file
// atomically (nn/serialize.hpp: versioned, checksummed); load() verifies every name and shape
// before it changes anything, then puts the values back.
//
//   rl::CheckpointState state;
//   state.network(actor, "actor.");  state.rng("exploration", explore_rng);  state.i64("step", step);
//   state.save(dir / "state.bin");   ...   state.load(dir / "state.bin");
#pragma once

#include <cstdint>
#include <cstring>
#include <deque>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "nn/serialize.hpp"
#include "random/rng.hpp"

namespace rl {

class CheckpointState {
 public:
  void i64(const std::string& name, std::int64_t& x) { tensors_.push_back(nn::scalar(name, x)); }
  // Doubles and other 8-byte values travel as int64 bit patterns, so they come back exactly.
  void f64(const std::string& name, double& x) { words(name, &x, 1); }
  void f64s(const std::string& name, std::vector<double>& v) {
    if (!v.empty()) words(name, v.data(), static_cast<Eigen::Index>(v.size()));  // an empty one has nothing to save
  }
  void boolean(const std::string& name, bool& b) {
    auto& w = stage(1);
    pre_.push_back([&b, &w] { w[0] = b; });
    post_.push_back([&b, &w] { b = w[0] != 0; });
    tensors_.push_back({name, nn::NamedTensor::kInt64, w.data(), 1, 1});
  }
  void rng(const std::string& name, Rng& r) {
    auto& w = stage(6);
    pre_.push_back([&r, &w] {
      const Rng::State s = r.state();
      for (int i = 0; i < 4; ++i) std::memcpy(&w[i], &s.s[i], 8);
      std::memcpy(&w[4], &s.cached_normal, 8);
      w[5] = s.has_cached_normal;
    });
    post_.push_back([&r, &w] {
      Rng::State s{};
      for (int i = 0; i < 4; ++i) std::memcpy(&s.s[i], &w[i], 8);
      std::memcpy(&s.cached_normal, &w[4], 8);
      s.has_cached_normal = w[5] != 0;
      r.set_state(s);
    });
    tensors_.push_back({"rng." + name, nn::NamedTensor::kInt64, w.data(), 6, 1});
  }
  void network(nn::Mlp& net, const std::string& prefix) {
    for (auto& t : nn::network_tensors(net, prefix)) tensors_.push_back(std::move(t));
  }
  void adam(nn::Adam& adam, const std::string& prefix) {
    for (auto& t : nn::optimizer_tensors(adam, prefix)) tensors_.push_back(std::move(t));
  }
  // For an object whose state save() cannot point at (a simulator, a ring's extent): it registers
  // copies, which `hold` keeps alive; `before_save` fills them from the object at the start of each
  // save(), and `after_load` puts them back into it at the end of each load(), once every value is in.
  template <class T>
  T& hold(T value) {
    auto p = std::make_shared<T>(std::move(value));
    T& ref = *p;
    held_.push_back(std::move(p));
    return ref;
  }
  void on_save_and_load(std::function<void()> before_save, std::function<void()> after_load) {
    before_save_.push_back(std::move(before_save));
    after_load_.push_back(std::move(after_load));
  }
  // A name that earlier builds wrote at this place and this one no longer does (one int64 value):
  // save() leaves it out; load() also accepts a file that has it, and drops its value.
  void retired(const std::string& name) {
    auto& w = stage(1);
    retired_.push_back({tensors_.size(), {name, nn::NamedTensor::kInt64, w.data(), 1, 1}});
  }
  void save(const std::filesystem::path& path) {
    for (auto& f : before_save_) f();
    for (auto& f : pre_) f();
    nn::save_tensors(path, tensors_);
  }
  void load(const std::filesystem::path& path) {
    try {
      nn::load_tensors(path, tensors_);
    } catch (const std::exception&) {
      if (retired_.empty()) throw;
      const std::exception_ptr today = std::current_exception();  // the error worth reporting
      std::vector<nn::NamedTensor> earlier = tensors_;
      for (auto it = retired_.rbegin(); it != retired_.rend(); ++it)
        earlier.insert(earlier.begin() + static_cast<std::ptrdiff_t>(it->first), it->second);
      try {
        nn::load_tensors(path, earlier);
      } catch (const std::exception&) {
        std::rethrow_exception(today);
      }
    }
    for (auto& f : post_) f();
    for (auto& f : after_load_) f();
  }

 private:
  std::vector<std::int64_t>& stage(std::size_t n) { return staging_.emplace_back(n, 0); }
  template <class T>
  void words(const std::string& name, T* data, Eigen::Index n) {
    static_assert(sizeof(T) == 8);
    tensors_.push_back({name, nn::NamedTensor::kInt64, data, n, 1});
  }
  std::vector<nn::NamedTensor> tensors_;
  std::deque<std::vector<std::int64_t>> staging_;  // stable addresses
  std::vector<std::function<void()>> pre_, post_, before_save_, after_load_;
  std::vector<std::shared_ptr<void>> held_;
  std::vector<std::pair<std::size_t, nn::NamedTensor>> retired_;  // (position among tensors_, tensor)
};

}  // namespace rl
