// rl::stats::summarize: the sample mean and standard deviation (ddof 1) every chapter prints.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "stats/summary.hpp"

TEST_SUITE("stats") {
  TEST_CASE("summarize: worked by hand, and the edge cases n = 0 and n = 1") {
    const std::vector<double> x = {1, 2, 3, 4};
    const rl::stats::Summary s = rl::stats::summarize(x);
    CHECK(s.n == 4);
    CHECK(s.mean == 2.5);
    CHECK(s.std == doctest::Approx(std::sqrt(5.0 / 3.0)).epsilon(1e-15));  // (2.25+0.25+0.25+2.25) / 3
    const rl::stats::Summary one = rl::stats::summarize(std::vector<double>{7.5});
    CHECK(one.n == 1);
    CHECK(one.mean == 7.5);
    CHECK(one.std == 0.0);
    const rl::stats::Summary none = rl::stats::summarize(std::vector<double>{});
    CHECK(none.n == 0);
    CHECK(none.mean == 0.0);
    CHECK(none.std == 0.0);
  }

  TEST_CASE("summarize: no cancellation when the spread is tiny next to the mean") {
    // sum(x^2) - n mean^2 loses every digit here (1e18 against a spread of 1); two passes do not.
    const std::vector<double> x = {1e9 + 1, 1e9 + 2, 1e9 + 3, 1e9 + 4};
    const rl::stats::Summary s = rl::stats::summarize(x);
    CHECK(s.mean == 1e9 + 2.5);
    CHECK(s.std == doctest::Approx(std::sqrt(5.0 / 3.0)).epsilon(1e-12));
  }
}
