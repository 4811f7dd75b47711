// Welch's one-sided t-test (chapter 09, eqs. (9.2)-(9.4); errata 1-2 and 10): exercise 9.1.
#include <cmath>
#include <limits>

#include <boost/math/distributions/students_t.hpp>

#include "core/error.hpp"
#include "stats/swap_test.hpp"

namespace rl::stats {

WelchResult welch_test(const Summary& x, const Summary& y, double shift) {
  WelchResult r;
  // EXERCISE 9.1 BEGIN: Welch's t statistic, degrees of freedom and one-sided p-value, eqs. (9.2)-(9.4)
  // HINT: a = s_x^2 / n_x, b = s_y^2 / n_y; t = (mean_x - shift - mean_y) / sqrt(a + b) (a SUM: the
  // HINT: paper prints a minus, errata 1); dof = (a + b)^2 / (a^2 / (n_x - 1) + b^2 / (n_y - 1)).
  // HINT: p = P(T >= t) = cdf(complement(students_t(dof), t)) from Boost.Math.
  // HINT: both variances 0 (errata 10): no t distribution; set dof = NaN, statistic = +inf, 0 or
  // HINT: -inf by the sign of the difference, and p = 0 if the difference is > 0, else 1.
  const double a = x.std * x.std / x.n, b = y.std * y.std / y.n;
  const double diff = x.mean - shift - y.mean;
  if (a + b == 0) {
    r.dof = std::numeric_limits<double>::quiet_NaN();
    r.statistic = diff > 0 ? std::numeric_limits<double>::infinity()
                           : (diff < 0 ? -std::numeric_limits<double>::infinity() : 0.0);
    r.p_value = diff > 0 ? 0.0 : 1.0;
    return r;
  }
  r.statistic = diff / std::sqrt(a + b);
  r.dof = (a + b) * (a + b) / (a * a / (x.n - 1) + b * b / (y.n - 1));
  const boost::math::students_t t(r.dof);
  r.p_value = boost::math::cdf(boost::math::complement(t, r.statistic));
  // EXERCISE 9.1 END
  return r;
}

}  // namespace rl::stats
