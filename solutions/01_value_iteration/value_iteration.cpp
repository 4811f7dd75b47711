// Chapter 01 solutions: the one-step look-ahead, the Bellman optimality backup and the Value
// Iteration loop (Algorithm 1). Exercises 1.1-1.3; exercises/01_value_iteration/ is generated
// from this file by tools/exgen.
#include "01_value_iteration/value_iteration.hpp"

#include "core/error.hpp"  // rl::exercise_not_implemented, used by the generated exercise stubs

namespace ch01 {

Matrix one_step_lookahead(const rl::Mdp& mdp, const Vector& v, double gamma) {
  Matrix q(mdp.n_states, mdp.n_actions);  // (S x A)
  // EXERCISE 1.1 BEGIN: the one-step look-ahead q(s, a), eq. (1.1)
  // HINT: loop over states s and actions a; mdp.at(s, a) lists the outcomes {next, prob, reward}.
  // HINT: the reward is inside the expectation: sum over outcomes of prob * (reward + gamma * v(next)).
  for (int s = 0; s < mdp.n_states; ++s) {
    for (int a = 0; a < mdp.n_actions; ++a) {
      double total = 0.0;
      for (const rl::Outcome& o : mdp.at(s, a)) total += o.prob * (o.reward + gamma * v(o.next));
      q(s, a) = total;
    }
  }
  // EXERCISE 1.1 END
  return q;
}

Vector bellman_optimality_backup(const rl::Mdp& mdp, const Vector& v, double gamma) {
  // EXERCISE 1.2 BEGIN: the Bellman optimality backup (T v)(s) = max_a q(s, a), eq. (1.2)
  // HINT: build q with one_step_lookahead, then take the largest entry of each row.
  return one_step_lookahead(mdp, v, gamma).rowwise().maxCoeff();
  // EXERCISE 1.2 END
}

Policy greedy_policy(const Matrix& q, double tie_tolerance) {
  Policy policy(q.rows(), 0);
  for (Eigen::Index s = 0; s < q.rows(); ++s) {
    const double best = q.row(s).maxCoeff();
    Eigen::Index a = 0;
    while (q(s, a) < best - tie_tolerance) ++a;  // the lowest index within tolerance of the best
    policy[s] = static_cast<int>(a);
  }
  return policy;
}

ValueIterationResult value_iteration(const rl::Mdp& mdp, double gamma, double epsilon, const Vector& v0,
                                     int max_iterations, const IterationCallback& on_iteration) {
  ValueIterationResult result;
  Vector v = v0;
  if (on_iteration) on_iteration(0, v);
  // EXERCISE 1.3 BEGIN: the Value Iteration loop with the stopping rule, Algorithm 1 and eq. (1.3)
  // HINT: for k = 1, 2, ...: v_k = T v_{k-1}; record delta = ||v_k - v_{k-1}||_inf in result.deltas;
  // HINT: call on_iteration(k, v_k) if it is set; stop when delta <= epsilon (converged) or k == max_iterations.
  // HINT: Eigen: (a - b).lpNorm<Eigen::Infinity>() is the sup norm.
  for (int k = 1; k <= max_iterations; ++k) {
    Vector next = bellman_optimality_backup(mdp, v, gamma);
    const double delta = (next - v).lpNorm<Eigen::Infinity>();
    v = std::move(next);
    result.deltas.push_back(delta);
    if (on_iteration) on_iteration(k, v);
    if (delta <= epsilon) {
      result.converged = true;
      break;
    }
  }
  // EXERCISE 1.3 END
  result.iterations = static_cast<int>(result.deltas.size());
  result.policy = greedy_policy(one_step_lookahead(mdp, v, gamma));
  result.v = std::move(v);
  return result;
}

}  // namespace ch01
