// Chapter 09's exercises: 9.1 Welch's one-sided t-test (against the reference values of
// docs/reference/algorithms.md 5.1, computed there with scipy 1.10), 9.2 the conservative update
// (swap, keep or escape), checked bit for bit, and 9.3 the paired t-test (9.9), worked by hand.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>

#include "09_conservative_td3/conservative.hpp"
#include "nn/params.hpp"
#include "stats/swap_test.hpp"

namespace {
rl::stats::Summary summary(std::vector<double> x) { return rl::stats::summarize(x); }
const std::vector<double> kX = {3000, 3100, 2900, 3050, 2950, 3020, 2980, 3010, 3070, 2930};
const std::vector<double> kY = {2800, 2900, 2850, 2950, 2700, 3000, 2750, 2880, 2920, 2810};

bool same_bits(const rl::nn::Mlp& a, const rl::nn::Mlp& b) {
  return a.parameters().size() == b.parameters().size() &&
         std::memcmp(a.parameters().data(), b.parameters().data(),
                     sizeof(float) * static_cast<std::size_t>(a.parameters().size())) == 0;
}
}  // namespace

TEST_SUITE("ch09") {
  TEST_CASE("9.1 Welch's test on the worked example (ddof 1, real-valued degrees of freedom)") {
    const auto x = summary(kX), y = summary(kY);
    CHECK(x.std == doctest::Approx(62.973).epsilon(1e-4));
    CHECK(y.std == doctest::Approx(92.520).epsilon(1e-4));
    const rl::stats::WelchResult r = rl::stats::welch_test(x, y);
    CHECK(r.statistic == doctest::Approx(4.0970).epsilon(1e-4));
    CHECK(r.dof == doctest::Approx(15.865).epsilon(1e-4));
    CHECK(r.p_value == doctest::Approx(4.28e-4).epsilon(3e-3));
    // Swapped roles: the same t with the opposite sign, p close to 1.
    const rl::stats::WelchResult back = rl::stats::welch_test(y, x);
    CHECK(back.statistic == doctest::Approx(-4.0970).epsilon(1e-4));
    CHECK(back.p_value == doctest::Approx(1 - 4.28e-4).epsilon(1e-5));
  }

  TEST_CASE("9.1 Welch's p-value against Student's t spot values") {
    // Equal variances and sizes give dof = 2(n - 1): n = 10 -> 18; CDF_t(1.0; 18) = 0.834718.
    rl::stats::Summary a{10, 1.0, 0.0}, b{10, 0.0, 0.0};
    a.std = b.std = std::sqrt(5.0);  // s^2/n = 0.5 each, so t = 1 / sqrt(1) = 1
    const auto r = rl::stats::welch_test(a, b);
    CHECK(r.statistic == doctest::Approx(1.0));
    CHECK(r.dof == doctest::Approx(18.0));
    CHECK(r.p_value == doctest::Approx(1 - 0.834718).epsilon(1e-5));
    // One side without variance: dof = n - 1 of the other; CDF_t(2.0; 9) = 0.961724.
    rl::stats::Summary c{10, 2.0, std::sqrt(10.0)}, d{10, 0.0, 0.0};
    const auto s = rl::stats::welch_test(c, d);
    CHECK(s.statistic == doctest::Approx(2.0));
    CHECK(s.dof == doctest::Approx(9.0));
    CHECK(s.p_value == doctest::Approx(1 - 0.961724).epsilon(1e-5));
  }

  TEST_CASE("9.1 zero variance on both sides: swap only on a strictly greater mean (errata 10)") {
    const rl::stats::Summary thousand{10, 1000, 0}, less{10, 990, 0};
    const auto win = rl::stats::welch_test(thousand, less);
    CHECK(win.p_value == 0.0);
    CHECK(std::isnan(win.dof));
    CHECK(win.statistic > 0);
    const auto tie = rl::stats::welch_test(thousand, thousand);
    CHECK(tie.p_value == 1.0);
    CHECK(tie.statistic == 0.0);
    const auto loss = rl::stats::welch_test(less, thousand);
    CHECK(loss.p_value == 1.0);
  }

  TEST_CASE("9.1 the shift tests an improvement by at least a margin") {
    const auto x = summary(kX), y = summary(kY);
    CHECK(rl::stats::welch_test(x, y, 145.0).statistic == doctest::Approx(0.0).epsilon(1e-9).scale(1));
    CHECK(rl::stats::welch_test(x, y, 200.0).p_value > 0.5);
  }

  TEST_CASE("9.2 a swap copies the online actor into the target, bit for bit") {
    rl::Rng rng(1);
    rl::nn::Mlp actor({3, 8, 2}), target({3, 8, 2});
    actor.init_pytorch(rng);
    target.init_pytorch(rng);
    const rl::nn::Mlp online_before(actor);
    std::int64_t last = 0;
    CHECK(ch09::conservative_step(true, 5000, last, 20000, 0.01, actor, target, rng) == ch09::Outcome::kSwap);
    CHECK(same_bits(target, actor));
    CHECK(same_bits(actor, online_before));  // the online actor is not touched
    CHECK(last == 5000);
  }

  TEST_CASE("9.2 without a swap both actors stay as they are, until the escape threshold") {
    rl::Rng rng(2);
    rl::nn::Mlp actor({3, 8, 2}), target({3, 8, 2});
    actor.init_pytorch(rng);
    target.init_pytorch(rng);
    const rl::nn::Mlp a0(actor), t0(target);
    std::int64_t last = 1000;
    // 19,999 steps after the last change: keep.
    CHECK(ch09::conservative_step(false, 20999, last, 20000, 0.01, actor, target, rng) == ch09::Outcome::kKeep);
    CHECK(same_bits(actor, a0));
    CHECK(same_bits(target, t0));
    CHECK(last == 1000);
    // Exactly 20,000: the escape fires. Online <- target + N(0, 0.01^2); the target is untouched.
    CHECK(ch09::conservative_step(false, 21000, last, 20000, 0.01, actor, target, rng) == ch09::Outcome::kEscape);
    CHECK(same_bits(target, t0));
    CHECK(last == 21000);
    const Eigen::VectorXf u = actor.parameters() - target.parameters();
    CHECK(u.cwiseAbs().maxCoeff() > 0);
    const double sd = std::sqrt(static_cast<double>(u.squaredNorm()) / static_cast<double>(u.size()));
    CHECK(sd == doctest::Approx(0.01).epsilon(0.2));
    // max_steps_without_swap = 0: never.
    std::int64_t never = 0;
    CHECK(ch09::conservative_step(false, 1000000, never, 0, 0.01, actor, target, rng) == ch09::Outcome::kKeep);
  }
  // Not an exercise: the remedy --no-escape-on-tie of chapter 10 restarts the escape's clock only on
  // a tie without spread, the lock of chapter 09 (both actors 1000 on every episode).
  TEST_CASE("9.3 the paired test on three start states, by hand") {
    // d = (3-1, 5-2, 4-3) = (2, 3, 1): mean 2, s_d = 1 (ddof 1), t = 2 / (1 / sqrt 3) = 3.4641 with
    // 2 degrees of freedom. For 2 degrees of freedom P(T >= t) = (1 - t / sqrt(t^2 + 2)) / 2 = 0.037090.
    const rl::stats::WelchResult r = rl::stats::paired_test({3, 5, 4}, {1, 2, 3});
    CHECK_MESSAGE(r.statistic == doctest::Approx(3.4641016).epsilon(1e-7), "t = mean(d) / (s_d / sqrt(n)) = 2 sqrt(3)");
    CHECK_MESSAGE(r.dof == 2, "n - 1 = 2 degrees of freedom: one sample of differences, not Welch's two");
    CHECK_MESSAGE(r.p_value == doctest::Approx(0.0370900).epsilon(1e-6), "p = P(T_2 >= 3.4641) = 0.037090");
  }

  TEST_CASE("9.3 the same gap on every start state: no spread, the sign decides") {
    const rl::stats::WelchResult up = rl::stats::paired_test({11, 21, 31}, {10, 20, 30});
    CHECK_MESSAGE(std::isinf(up.statistic), "s_d = 0 and d-bar = 1 > 0: t = +inf");
    CHECK_MESSAGE(up.statistic > 0, "s_d = 0 and d-bar = 1 > 0: t = +inf");
    CHECK_MESSAGE(up.p_value == 0.0, "s_d = 0 and d-bar > 0: p = 0, a sure improvement");
    const rl::stats::WelchResult same = rl::stats::paired_test({5, 7}, {5, 7});
    CHECK_MESSAGE(same.statistic == 0.0, "d = 0 everywhere: t = 0");
    CHECK_MESSAGE(same.p_value == 1.0, "d = 0 everywhere: p = 1, never a swap");
    const rl::stats::WelchResult down = rl::stats::paired_test({9, 19}, {10, 20});
    CHECK_MESSAGE((std::isinf(down.statistic) && down.statistic < 0), "s_d = 0 and d-bar < 0: t = -inf");
    CHECK_MESSAGE(down.p_value == 1.0, "s_d = 0 and d-bar < 0: p = 1");
  }

  TEST_CASE("9.3 pairing removes the start states' spread that Welch's test sees") {
    // The online actor is 10 better on every start, but the starts themselves range over 2000:
    // Welch's test cannot tell (p near 0.5); the paired test on the differences can.
    const std::vector<double> target = {1000, 3000, 1500, 2500, 2000, 1200, 2800, 1800};
    std::vector<double> online = target;
    for (std::size_t i = 0; i < online.size(); ++i) online[i] += 10 + (i % 2 == 0 ? 1.0 : -1.0);
    const auto welch = rl::stats::welch_test(summary(online), summary(target));
    const auto paired = rl::stats::paired_test(online, target);
    CHECK_MESSAGE(welch.p_value > 0.4, "Welch compares two spreads of about 700: a gap of 10 is invisible");
    CHECK_MESSAGE(paired.p_value < 1e-6, "the differences are 11, 9, 11, 9, ...: mean 10, s_d about 1, p tiny");
    CHECK_MESSAGE(paired.dof == 7, "8 pairs: 7 degrees of freedom");
  }

  TEST_CASE("the tie rule: only equal means with zero spread on both sides are a flat tie") {
    rl::stats::Decision d;
    d.online = {10, 1000, 0};
    d.target = {10, 1000, 0};
    CHECK_MESSAGE(ch09::flat_tie(d), "1000 on every episode of both actors is the lock of chapter 09");
    d.online = {10, 1000, 0.5};
    CHECK_MESSAGE(!ch09::flat_tie(d), "a spread on one side is not a flat tie: the test may still be informative");
    d.online = {10, 999, 0};
    CHECK_MESSAGE(!ch09::flat_tie(d), "different means are not a tie");
    d.online = {0, 0, 0};
    d.target = {0, 0, 0};
    CHECK_MESSAGE(!ch09::flat_tie(d), "no episodes: nothing was tested");
  }
}
