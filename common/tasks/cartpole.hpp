// CartPole-v1, as gym defines it (classic_control/cartpole.py; docs/reference/tasks.md 4.3):
// a pole on a cart, two actions (0: push left with 10 N, 1: push right), explicit Euler
// integration with tau = 0.02 s, termination when |x| > 2.4 or |theta| > 12 degrees, reward 1 on
// every step including the last, and a 500-step time limit that is truncation, not termination.
// The state is double precision (gym keeps it in float64); observations are float32.
#pragma once

#include <array>

#include "random/rng.hpp"

namespace rl {

class CartPole {
 public:
  static constexpr int kObsDim = 4;        // [x, x_dot, theta, theta_dot]
  static constexpr int kActions = 2;       // 0: force -10 N, 1: force +10 N
  static constexpr int kMaxSteps = 500;    // CartPole-v1's TimeLimit
  static constexpr double kGravity = 9.8, kMassCart = 1.0, kMassPole = 0.1, kLength = 0.5;  // half the pole
  static constexpr double kForceMag = 10.0, kTau = 0.02;
  static constexpr double kThetaLimit = 12.0 * 2.0 * 3.14159265358979323846 / 360.0;  // 0.20944 rad, as gym writes it
  static constexpr double kXLimit = 2.4;

  using Observation = std::array<float, kObsDim>;
  using State = std::array<double, kObsDim>;

  struct Step {
    Observation obs;
    double reward;
    bool terminated;  // the pole fell or the cart left the track: no bootstrapping
    bool truncated;   // the time limit ended the episode: bootstrap from obs
  };

  // Starts an episode: every state variable uniform in [-0.05, 0.05).
  Observation reset(Rng& rng);
  // One step. Throws std::invalid_argument for an action other than 0 or 1, and std::logic_error
  // if the episode has ended (call reset first).
  Step step(int action);

  const State& state() const { return state_; }
  int steps() const { return steps_; }
  // For checkpoints and tests: the state and the step count within the episode.
  void set_state(const State& state, int steps);

 private:
  Observation observation() const;
  State state_{};
  int steps_ = 0;
  bool done_ = true;
};

}  // namespace rl
