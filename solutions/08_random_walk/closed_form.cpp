// The closed form of the bounded random walk's stationary distribution (chapter 08, eq. (8.2)).
#include <cmath>
#include <stdexcept>

#include "08_random_walk/random_walk.hpp"
#include "core/error.hpp"

namespace ch08 {

std::vector<double> stationary_closed_form(double q, int bins) {
  if (!(q >= 0 && q <= 1) || bins < 1) throw std::invalid_argument("stationary_closed_form: q in [0, 1], bins >= 1");
  std::vector<double> p(bins, 0.0);
  // EXERCISE 8.1 BEGIN: the stationary distribution in closed form, eq. (8.2)
  // HINT: detailed balance: P(k + 1) (1 - q) = P(k) q, so P(k) is proportional to r^k, r = q / (1 - q).
  // HINT: normalise by the geometric sum (1 - r^(K+1)) / (1 - r); r = 1 (q = 1/2) is uniform.
  // HINT: for r > 1, r^k overflows when K is large: write P(k) with s = 1/r and the exponent K - k
  // HINT: instead, P(k) = s^(K-k) (1 - s) / (1 - s^(K+1)). q = 1 and q = 0 put all mass at one end.
  const int K = bins - 1;
  if (q == 1.0) {
    p[K] = 1.0;
  } else if (q == 0.0) {
    p[0] = 1.0;
  } else if (q == 0.5) {
    for (auto& x : p) x = 1.0 / bins;
  } else if (q < 0.5) {
    const double r = q / (1 - q);  // < 1: the powers shrink with k
    const double norm = (1 - r) / (1 - std::pow(r, K + 1));
    for (int k = 0; k <= K; ++k) p[k] = std::pow(r, k) * norm;
  } else {
    const double s = (1 - q) / q;  // < 1: the powers shrink towards the bottom bin
    const double norm = (1 - s) / (1 - std::pow(s, K + 1));
    for (int k = 0; k <= K; ++k) p[k] = std::pow(s, K - k) * norm;
  }
  // EXERCISE 8.1 END
  return p;
}

}  // namespace ch08
