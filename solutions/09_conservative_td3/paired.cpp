// The paired one-sided t-test (chapter 09, eq. (9.9)): exercise 9.3. With --paired-evaluation,
// episode i of both actors starts from the same state, so the differences d_i carry the actors'
// gap without the start states' spread.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <boost/math/distributions/students_t.hpp>
#include <fmt/format.h>

#include "core/error.hpp"
#include "stats/swap_test.hpp"

namespace rl::stats {

WelchResult paired_test(const std::vector<double>& online, const std::vector<double>& target) {
  if (online.size() != target.size() || online.size() < 2)
    throw std::invalid_argument(fmt::format("paired: needs as many online as target returns, at least 2; got {} and {}",
                                            online.size(), target.size()));
  WelchResult r;
  // EXERCISE 9.3 BEGIN: the paired t-test on the per-episode differences, eq. (9.9)
  // HINT: d_i = online_i - target_i, one per start state; summarize(d) gives n, the mean d-bar and s_d (ddof 1).
  // HINT: t = d-bar / (s_d / sqrt(n)) with n - 1 degrees of freedom; p = P(T >= t), as in Welch's test (9.4).
  // HINT: s_d = 0 (the same gap on every start): no t distribution. Then t = +inf, 0 or -inf by the sign
  // HINT: of d-bar, and p = 0 if d-bar > 0, else 1, as errata 10 does for Welch.
  std::vector<double> d(online.size());
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = online[i] - target[i];
  const Summary s = summarize(d);
  r.dof = s.n - 1;
  if (s.std == 0) {
    r.statistic = s.mean > 0 ? HUGE_VAL : (s.mean < 0 ? -HUGE_VAL : 0.0);
    r.p_value = s.mean > 0 ? 0.0 : 1.0;
  } else {
    r.statistic = s.mean / (s.std / std::sqrt(s.n));
    r.p_value = boost::math::cdf(boost::math::complement(boost::math::students_t(s.n - 1), r.statistic));
  }
  // EXERCISE 9.3 END
  return r;
}

}  // namespace rl::stats
