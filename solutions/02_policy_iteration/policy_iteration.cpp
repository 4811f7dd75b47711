// Chapter 02 solutions: iterative and exact policy evaluation, greedy policy improvement
// (exercises 2.1-2.3), and the Policy Iteration and Approximate Policy Iteration loops built on them.
#include "02_policy_iteration/policy_iteration.hpp"

#include <Eigen/LU>

#include "core/error.hpp"  // rl::exercise_not_implemented, used by the generated exercise stubs

namespace ch02 {

EvaluationResult evaluate_policy_iterative(const rl::Mdp& mdp, const Policy& pi, double gamma, double tolerance,
                                           int max_sweeps, const Vector& v0) {
  EvaluationResult result{v0, 0};
  // EXERCISE 2.1 BEGIN: iterative policy evaluation, Algorithm 3 lines 4-6 and eq. (2.1)
  // HINT: a sweep visits every state s once and sets v(s) = sum over the outcomes of mdp.at(s, pi[s])
  // HINT: of prob * (reward + gamma * v(next)), using the newest values (update v in place).
  // HINT: count sweeps in result.sweeps; stop after a sweep whose largest change is <= tolerance.
  Vector& v = result.v;
  while (result.sweeps < max_sweeps) {
    double largest_change = 0.0;
    for (int s = 0; s < mdp.n_states; ++s) {
      double value = 0.0;
      for (const rl::Outcome& o : mdp.at(s, pi[s]))
        value += o.prob * (o.reward + gamma * v(o.next));
      largest_change = std::max(largest_change, std::abs(value - v(s)));
      v(s) = value;
    }
    ++result.sweeps;
    if (largest_change <= tolerance) break;
  }
  // EXERCISE 2.1 END
  return result;
}

Vector evaluate_policy_exact(const rl::Mdp& mdp, const Policy& pi, double gamma) {
  // EXERCISE 2.2 BEGIN: exact policy evaluation, solve (I - gamma P_pi) v = r_pi, eq. (2.2)
  // HINT: P_pi is (S x S) with P_pi(s, next) = sum of prob over the outcomes of mdp.at(s, pi[s]) that
  // HINT: go to next; r_pi(s) = sum of prob * reward. Then Eigen: A.partialPivLu().solve(b).
  const int n = mdp.n_states;
  Matrix a = Matrix::Identity(n, n);  // I - gamma P_pi, (S x S)
  Vector r = Vector::Zero(n);         // r_pi, (S)
  for (int s = 0; s < n; ++s) {
    for (const rl::Outcome& o : mdp.at(s, pi[s])) {
      a(s, o.next) -= gamma * o.prob;
      r(s) += o.prob * o.reward;
    }
  }
  return a.partialPivLu().solve(r);
  // EXERCISE 2.2 END
}

Policy improve_policy(const rl::Mdp& mdp, const Vector& v, double gamma, const Policy& old_policy,
                      double tie_tolerance) {
  const Matrix q = ch01::one_step_lookahead(mdp, v, gamma);  // (S x A)
  Policy policy = old_policy;
  // EXERCISE 2.3 BEGIN: greedy policy improvement that keeps the old action on ties, eq. (2.3)
  // HINT: for each state, find the best q(s, a); switch to the lowest-index best action only if the old
  // HINT: action's q is below the best by more than tie_tolerance.
  for (int s = 0; s < mdp.n_states; ++s) {
    const auto i = static_cast<std::size_t>(s);
    Eigen::Index best = 0;
    q.row(s).maxCoeff(&best);
    if (q(s, old_policy[i]) < q(s, best) - tie_tolerance) policy[i] = static_cast<int>(best);
  }
  // EXERCISE 2.3 END
  return policy;
}

PolicyIterationResult policy_iteration(const rl::Mdp& mdp, double gamma, Evaluation evaluation, double tolerance,
                                       int max_iterations, const Policy& pi0) {
  PolicyIterationResult result;
  Policy pi = pi0;
  Vector v = Vector::Zero(mdp.n_states);
  for (int k = 0; k < max_iterations; ++k) {
    PolicyIterationStep step;
    step.k = k;
    if (evaluation == Evaluation::kExact) {  // policy evaluation, Algorithm 3 lines 4-6
      v = evaluate_policy_exact(mdp, pi, gamma);
    } else {
      EvaluationResult e = evaluate_policy_iterative(mdp, pi, gamma, tolerance, 1000000, v);
      v = std::move(e.v);
      step.sweeps = e.sweeps;
    }
    // Policy improvement, lines 7-8. Iterative evaluation is only accurate to gamma tol / (1 - gamma)
    // (eq. 1.4), so differences below twice that are treated as ties.
    const double tie = evaluation == Evaluation::kExact ? 1e-10 : 1e-10 + 2 * gamma * tolerance / (1 - gamma);
    const Policy next = improve_policy(mdp, v, gamma, pi, tie);
    for (std::size_t s = 0; s < pi.size(); ++s) step.policy_changes += next[s] != pi[s] ? 1 : 0;
    step.v = v;
    result.total_sweeps += step.sweeps;
    result.history.push_back(step);
    result.iterations = k + 1;
    if (step.policy_changes == 0) {  // "while not converged": the policy is stable
      result.converged = true;
      break;
    }
    pi = next;
  }
  result.v = std::move(v);
  result.policy = std::move(pi);
  return result;
}

std::vector<ApiStep> approximate_policy_iteration(const rl::Mdp& mdp, double gamma, double epsilon, int iterations,
                                                  ApiNoise noise, const Vector& v_star, rl::Rng& rng) {
  std::vector<ApiStep> steps;
  Policy pi(mdp.n_states, 0);
  for (int k = 0; k <= iterations; ++k) {
    const Vector v = evaluate_policy_exact(mdp, pi, gamma);  // the true v^{pi_k}
    steps.push_back({k, (v_star - v).lpNorm<Eigen::Infinity>()});
    if (k == iterations) break;
    Vector v_hat = v;  // the approximate evaluation: ||v_hat - v^{pi_k}||_inf <= epsilon
    for (int s = 0; s < mdp.n_states; ++s) {
      v_hat(s) += noise == ApiNoise::kUniform ? rng.uniform(-epsilon, epsilon)
                                              : (rng.uniform() < 0.5 ? -epsilon : epsilon);
    }
    pi = improve_policy(mdp, v_hat, gamma, pi);
  }
  return steps;
}

}  // namespace ch02
