// The MuJoCo task layer against docs/reference/tasks.md: sizes, masses, observation layout,
// termination thresholds, truncation, the Ant contact forces, determinism, state save/restore,
// bad actions, bad models, and the batched evaluator.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <mujoco/mujoco.h>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "rl/evaluation.hpp"
#include "tasks/mujoco_task.hpp"

namespace {

rl::TaskOptions at_rest() {
  rl::TaskOptions o;
  o.reset_noise = false;
  return o;
}

std::unique_ptr<rl::MujocoTask> reset_task(const std::string& name, rl::TaskOptions options = at_rest()) {
  auto task = rl::make_task(name, options);
  rl::Rng rng(1);
  task->reset(rng);
  return task;
}

rl::StepResult zero_step(rl::MujocoTask& task) {
  const std::vector<double> zero(task.act_dim(), 0.0);
  return task.step(std::span<const double>(zero));
}

// Puts the task at (qpos, qvel) and takes one zero-action step.
rl::StepResult step_from(const std::string& name, std::vector<double> qpos, std::vector<double> qvel = {}) {
  auto task = reset_task(name);
  const mjModel* m = task->model();
  if (qvel.empty()) qvel.assign(m->nv, 0.0);
  task->set_qpos_qvel(qpos, qvel);
  return zero_step(*task);
}

std::vector<double> qpos0(const std::string& name) {
  auto task = rl::make_task(name);
  const mjModel* m = task->model();
  return {m->qpos0, m->qpos0 + m->nq};
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST_SUITE("tasks") {
  // Sizes, bounds, timing and masses: docs/reference/tasks.md 1.1 and 1.4 (the masses MuJoCo 2.2.2
  // compiles from the Gym v0.21 models' geometry).
  TEST_CASE("sizes, time steps and masses match the v2 models") {
    struct Expected {
      const char* name;
      int nq, nv, nu, obs;
      double low, high, timestep;
      int frame_skip;
      bool rk4;
      double total_mass;
      std::map<std::string, double> masses;
    };
    const std::vector<Expected> expected = {
        {"Hopper",
         6,
         6,
         3,
         11,
         -1,
         1,
         0.002,
         4,
         true,
         15.820,
         {{"torso", 3.665191}, {"thigh", 4.057891}, {"leg", 2.781357}, {"foot", 5.315575}}},
        {"Walker2d",
         9,
         9,
         6,
         17,
         -1,
         1,
         0.002,
         4,
         true,
         23.677,
         {{"torso", 3.665191}, {"thigh", 4.057891}, {"leg", 2.781357}, {"foot", 3.166725}, {"foot_left", 3.166725}}},
        {"HalfCheetah",
         9,
         9,
         6,
         17,
         -1,
         1,
         0.01,
         5,
         false,
         14.000,
         {{"torso", 6.250209},
          {"bthigh", 1.543515},
          {"bshin", 1.587448},
          {"bfoot", 1.095397},
          {"fthigh", 1.438075},
          {"fshin", 1.200837},
          {"ffoot", 0.884519}}},
        {"Ant",
         15,
         14,
         8,
         111,
         -1,
         1,
         0.01,
         5,
         true,
         0.910880,
         {{"torso", 0.327249}, {"aux_1", 0.039158}, {"front_left_foot", 0.067592}}},
        {"InvertedPendulum", 2, 2, 1, 4, -3, 3, 0.02, 2, true, 15.491, {{"cart", 10.471976}, {"pole", 5.018592}}},
        {"InvertedDoublePendulum",
         3,
         3,
         1,
         11,
         -1,
         1,
         0.01,
         5,
         true,
         18.869,
         {{"cart", 10.471976}, {"pole", 4.198739}, {"pole2", 4.198739}}},
    };
    for (const auto& e : expected) {
      CAPTURE(e.name);
      auto task = rl::make_task(e.name);
      const mjModel* m = task->model();
      CHECK(m->nq == e.nq);
      CHECK(m->nv == e.nv);
      CHECK(m->nu == e.nu);
      CHECK(task->obs_dim() == e.obs);
      CHECK(task->observation_names().size() == static_cast<std::size_t>(e.obs));
      CHECK(task->act_dim() == e.nu);
      for (int i = 0; i < e.nu; ++i) {
        CHECK(task->act_low()[i] == e.low);
        CHECK(task->act_high()[i] == e.high);
      }
      CHECK(task->timestep() == e.timestep);
      CHECK(task->frame_skip() == e.frame_skip);
      CHECK(task->dt() == doctest::Approx(e.timestep * e.frame_skip).epsilon(1e-12));
      CHECK((m->opt.integrator == mjINT_RK4) == e.rk4);
      CHECK(task->max_episode_steps() == 1000);
      CHECK(mj_getTotalmass(m) == doctest::Approx(e.total_mass).epsilon(1e-4));
      for (const auto& [body, mass] : e.masses) {
        CAPTURE(body);
        const int id = mj_name2id(m, mjOBJ_BODY, body.c_str());
        REQUIRE(id > 0);
        CHECK(m->body_mass[id] == doctest::Approx(mass).epsilon(1e-4));
      }
    }
  }

  TEST_CASE("inertias of the Hopper and the HalfCheetah torso match the reference") {
    // docs/reference/tasks.md 1.4 (Hopper and HalfCheetah, "compiled" inertias).
    auto hopper = rl::make_task("Hopper");
    const mjModel* m = hopper->model();
    const int foot = mj_name2id(m, mjOBJ_BODY, "foot");
    CHECK(m->body_inertia[3 * foot] == doctest::Approx(0.10352).epsilon(1e-4));
    CHECK(m->body_inertia[3 * foot + 2] == doctest::Approx(0.0092423).epsilon(1e-4));
    auto cheetah = rl::make_task("HalfCheetah");
    const mjModel* c = cheetah->model();
    const int torso = mj_name2id(c, mjOBJ_BODY, "torso");
    CHECK(c->body_ipos[3 * torso] == doctest::Approx(0.1524).epsilon(1e-3));
    CHECK(c->body_inertia[3 * torso] == doctest::Approx(0.89712).epsilon(1e-4));
    CHECK(c->body_inertia[3 * torso + 2] == doctest::Approx(0.017961).epsilon(1e-4));
  }

  TEST_CASE("observation layout after a reset without noise") {
    auto hopper = reset_task("Hopper");
    CHECK(hopper->observation()[0] == 1.25);  // rootz is absolute: ref 1.25
    for (int i = 1; i < 11; ++i) CHECK(hopper->observation()[i] == 0.0);
    auto walker = reset_task("Walker2d");
    CHECK(walker->observation()[0] == 1.25);
    auto cheetah = reset_task("HalfCheetah");
    CHECK(cheetah->observation()[0] == 0.0);  // rootz is relative to the torso's start at 0.7
    auto ant = reset_task("Ant");
    CHECK(ant->observation()[0] == 0.75);  // torso height
    CHECK(ant->observation()[1] == 1.0);   // quaternion w
    auto ip = reset_task("InvertedPendulum");
    for (double o : ip->observation()) CHECK(o == 0.0);
    auto idp = reset_task("InvertedDoublePendulum");
    CHECK(idp->observation()[1] == 0.0);  // sin of both hinges
    CHECK(idp->observation()[3] == 1.0);  // cos of both hinges
    CHECK(idp->observation()[4] == 1.0);
  }

  TEST_CASE("reset noise: the v2 ranges, and a fresh draw per episode") {
    auto task = rl::make_task("Hopper");
    rl::Rng rng(3);
    task->reset(rng);
    const auto first = task->observation();
    for (int i = 0; i < 5; ++i) CHECK(std::abs(first[i] - (i == 0 ? 1.25 : 0.0)) <= 0.005);
    task->reset(rng);
    CHECK(!same_bits(first, task->observation()));
  }

  TEST_CASE("the zero action at rest") {
    auto hopper = reset_task("Hopper");
    const rl::StepResult r = zero_step(*hopper);
    CHECK_FALSE(r.terminated);
    CHECK(r.terms.control == 0.0);
    CHECK(r.terms.healthy == 1.0);
    CHECK(std::abs(r.terms.forward) < 1e-2);
    CHECK(r.reward == r.terms.sum());
    auto cheetah = reset_task("HalfCheetah");
    const rl::StepResult c = zero_step(*cheetah);
    CHECK(c.terms.control == 0.0);
    CHECK(c.terms.healthy == 0.0);
  }

  TEST_CASE("control costs use the action as given") {
    auto hopper = reset_task("Hopper");
    const std::vector<double> a = {2.0, -1.0, 0.5};  // outside [-1, 1]: MuJoCo clamps ctrl, the cost does not
    const rl::StepResult r = hopper->step(std::span<const double>(a));
    CHECK(r.terms.control == doctest::Approx(-1e-3 * 5.25));
    auto ant = reset_task("Ant");
    const std::vector<double> b(8, 0.5);
    CHECK(ant->step(std::span<const double>(b)).terms.control == doctest::Approx(-0.5 * 2.0));
    auto cheetah = reset_task("HalfCheetah");
    const std::vector<double> c(6, 1.0);
    CHECK(cheetah->step(std::span<const double>(c)).terms.control == doctest::Approx(-0.1 * 6.0));
  }

  TEST_CASE("termination thresholds, driven past by setting the state") {
    auto hopper = qpos0("Hopper");
    {
      auto q = hopper;
      CHECK_FALSE(step_from("Hopper", q).terminated);
      q[1] = 0.65;  // height below 0.7
      CHECK(step_from("Hopper", q).terminated);
      q = hopper;
      q[2] = 0.25;  // torso angle beyond 0.2
      CHECK(step_from("Hopper", q).terminated);
      q[2] = -0.25;
      CHECK(step_from("Hopper", q).terminated);
      q[2] = 0.15;
      CHECK_FALSE(step_from("Hopper", q).terminated);
      q = hopper;
      q[0] = 500;  // rootx is not checked: s[2:] starts at qpos[2]
      CHECK_FALSE(step_from("Hopper", q).terminated);
      std::vector<double> v(6, 0.0);
      v[0] = 150;  // every velocity is: s[2:] = (qpos[2:6], qvel[0:6]), each |.| < 100
      CHECK(step_from("Hopper", hopper, v).terminated);
      v[0] = 90;
      CHECK_FALSE(step_from("Hopper", hopper, v).terminated);
    }
    auto walker = qpos0("Walker2d");
    {
      auto q = walker;
      CHECK_FALSE(step_from("Walker2d", q).terminated);
      q[1] = 0.75;
      CHECK(step_from("Walker2d", q).terminated);
      q[1] = 2.1;
      CHECK(step_from("Walker2d", q).terminated);
      q = walker;
      q[2] = 1.1;
      CHECK(step_from("Walker2d", q).terminated);
      q[2] = -1.1;
      CHECK(step_from("Walker2d", q).terminated);
      q[2] = 0.9;
      CHECK_FALSE(step_from("Walker2d", q).terminated);
    }
    auto ant = qpos0("Ant");
    {
      auto q = ant;
      CHECK_FALSE(step_from("Ant", q).terminated);
      q[2] = 1.1;  // torso above 1.0
      CHECK(step_from("Ant", q).terminated);
      q[2] = 0.9;
      CHECK_FALSE(step_from("Ant", q).terminated);
    }
    {
      // Below 0.2 the torso sphere (radius 0.25) is 5 cm into the floor, and the contact pushes it
      // straight back out within a step. So drop the Ant through a floor that does not collide.
      std::string xml = rl::read_file(rl::task_model_dir() + "/ant.xml");
      const std::string floor = "conaffinity=\"1\"";
      REQUIRE(xml.find(floor) != std::string::npos);
      xml.replace(xml.find(floor), floor.size(), "conaffinity=\"0\"");
      const auto path = std::filesystem::temp_directory_path() / "rl_ant_no_floor.xml";
      std::ofstream(path) << xml;
      rl::TaskOptions no_floor = at_rest();
      no_floor.model_path = path.string();
      auto falling = reset_task("Ant", no_floor);
      std::filesystem::remove(path);
      double z_before = falling->data()->qpos[2];
      rl::StepResult r;
      while (!(r = zero_step(*falling)).terminated) {
        REQUIRE(falling->data()->qpos[2] >= 0.2);
        z_before = falling->data()->qpos[2];
      }
      CHECK(z_before >= 0.2);
      CHECK(falling->data()->qpos[2] < 0.2);
    }
    {
      std::vector<double> q = {0.0, 0.21};
      CHECK(step_from("InvertedPendulum", q).terminated);
      q[1] = -0.21;
      CHECK(step_from("InvertedPendulum", q).terminated);
      q[1] = 0.19;
      CHECK_FALSE(step_from("InvertedPendulum", q).terminated);
    }
    {
      // Tip height y = 0.6 cos(a1) + 0.6 cos(a1 + a2): upright 1.2, ends at y <= 1.
      std::vector<double> q = {0.0, 0.9, 0.0};  // y = 1.2 cos(0.9) = 0.75
      CHECK(step_from("InvertedDoublePendulum", q).terminated);
      q[1] = 0.3;  // y = 1.2 cos(0.3) = 1.146
      CHECK_FALSE(step_from("InvertedDoublePendulum", q).terminated);
    }
  }

  TEST_CASE("the time limit truncates; a termination on the last step stays a termination") {
    auto cheetah = reset_task("HalfCheetah");
    rl::StepResult r;
    for (int t = 1; t <= 1000; ++t) {
      r = zero_step(*cheetah);
      if (t < 1000) REQUIRE_FALSE((r.truncated || r.terminated));
    }
    CHECK(r.truncated);
    CHECK_FALSE(r.terminated);
    CHECK(cheetah->done());
    CHECK_THROWS_AS(zero_step(*cheetah), std::logic_error);

    auto hopper = reset_task("Hopper");
    rl::TaskState s = hopper->state();
    s.steps = 999;
    s.qpos[1] = 0.6;  // fallen, on step 1000
    hopper->set_state(s);
    r = zero_step(*hopper);
    CHECK(r.terminated);
    CHECK_FALSE(r.truncated);
  }

  TEST_CASE("Ant's contact forces: mj_rnePostConstraint by default, zeros as an option") {
    // docs/reference/tasks.md 1.4 (Ant): from qpos0 with ctrl = 0, after 200 mj_step calls
    // (40 steps of frame skip 5) z = 0.549 and sum(cfrc_ext^2) = 33.6, measured with MuJoCo 2.2.2.
    auto ant = reset_task("Ant");
    for (int t = 0; t < 40; ++t) zero_step(*ant);
    const mjData* d = ant->data();
    const mjModel* m = ant->model();
    double sum_sq = 0;
    for (int i = 0; i < 6 * m->nbody; ++i) sum_sq += d->cfrc_ext[i] * d->cfrc_ext[i];
    CHECK(d->qpos[2] == doctest::Approx(0.549).epsilon(2e-3));
    CHECK(sum_sq == doctest::Approx(33.6).epsilon(2e-3));
    double contact_obs = 0;
    for (int i = 27; i < 111; ++i) contact_obs += std::abs(ant->observation()[i]);
    CHECK(contact_obs > 0);

    rl::TaskOptions zeros = at_rest();
    zeros.contact_forces = false;
    auto literal = reset_task("Ant", zeros);
    rl::StepResult r;
    for (int t = 0; t < 40; ++t) r = zero_step(*literal);
    CHECK(r.terms.contact == 0.0);
    for (int i = 27; i < 111; ++i) CHECK(literal->observation()[i] == 0.0);
  }

  TEST_CASE("Ant at rest: each lower leg carries a quarter of the weight") {
    // docs/reference/tasks.md section 0: for Ant at rest only the 4 ankle bodies have nonzero
    // cfrc_ext rows, and their force z is the total weight 8.9357 N / 4 = 2.2338 N.
    auto ant = reset_task("Ant");
    for (int t = 0; t < 40; ++t) zero_step(*ant);
    const mjModel* m = ant->model();
    for (const char* foot : {"front_left_foot", "front_right_foot", "back_foot", "right_back_foot"}) {
      const int b = mj_name2id(m, mjOBJ_BODY, foot);
      CHECK(ant->data()->cfrc_ext[6 * b + 5] == doctest::Approx(2.2338).epsilon(1e-3));
    }
  }

  TEST_CASE("same seed, same bits; clones and saved states continue bit for bit") {
    for (const auto& name : rl::task_names()) {
      CAPTURE(name);
      auto run = [&](rl::MujocoTask& task, rl::Rng& actions, int steps) {
        std::vector<double> a(task.act_dim());
        std::vector<double> rewards;
        for (int t = 0; t < steps && !task.done(); ++t) {
          for (auto& x : a) x = 0.3 * actions.uniform(-1, 1);
          rewards.push_back(task.step(std::span<const double>(a)).reward);
        }
        return rewards;
      };
      auto one = rl::make_task(name), two = rl::make_task(name);
      rl::Rng r1(5), r2(5), a1(6), a2(6);
      one->reset(r1);
      two->reset(r2);
      CHECK(same_bits(run(*one, a1, 30), run(*two, a2, 30)));
      CHECK(same_bits(one->observation(), two->observation()));
      if (one->done()) continue;
      // Save, continue; restore into a fresh task (and a clone), continue the same way.
      const rl::TaskState saved = one->state();
      auto clone = one->clone();
      rl::Rng a_saved = a1;
      const auto rest = run(*one, a1, 30);
      auto fresh = rl::make_task(name);
      fresh->set_state(saved);
      rl::Rng a3 = a_saved, a4 = a_saved;
      CHECK(same_bits(run(*fresh, a3, 30), rest));
      CHECK(same_bits(fresh->observation(), one->observation()));
      CHECK(same_bits(run(*clone, a4, 30), rest));
    }
  }

  TEST_CASE("bad actions are refused with a clear message") {
    auto hopper = reset_task("Hopper");
    const std::vector<double> short_action = {0.0, 0.0};
    CHECK_THROWS_WITH_AS(hopper->step(std::span<const double>(short_action)),
                         "Hopper: the action has 2 entries, expected 3", std::invalid_argument);
    const std::vector<double> nan_action = {0.0, std::nan(""), 0.0};
    CHECK_THROWS_WITH_AS(hopper->step(std::span<const double>(nan_action)),
                         "Hopper: action entry 1 is nan; actions must be finite", std::invalid_argument);
    const std::vector<float> inf_action = {0.0f, 0.0f, INFINITY};
    CHECK_THROWS_AS(hopper->step(std::span<const float>(inf_action)), std::invalid_argument);
    CHECK_FALSE(hopper->done());  // a refused action changes nothing
    CHECK(hopper->steps() == 0);
  }

  TEST_CASE("an exploding simulation ends the episode and is reported") {
    auto ip = reset_task("InvertedPendulum");
    std::vector<double> q = {0.0, 0.0}, v = {1e12, 0.0};  // MuJoCo refuses the huge velocity
    ip->set_qpos_qvel(q, v);
    const rl::StepResult r = zero_step(*ip);
    CHECK(r.unstable);
    CHECK(r.terminated);
    CHECK(r.reward == 0.0);
    auto hopper = reset_task("Hopper");
    std::vector<double> hv(6, 0.0);
    hv[0] = 1e12;  // a forward "velocity" MuJoCo refuses: no giant forward reward either
    hopper->set_qpos_qvel(qpos0("Hopper"), hv);
    const rl::StepResult h = zero_step(*hopper);
    CHECK(h.unstable);
    CHECK(h.reward == 0.0);
    CHECK(h.terms.forward == 0.0);
  }

  TEST_CASE("missing and broken models fail with the path and MuJoCo's message") {
    rl::TaskOptions missing;
    missing.model_path = "/nonexistent/hopper.xml";
    CHECK_THROWS_WITH_AS(rl::make_task("Hopper", missing),
                         doctest::Contains("cannot load the model /nonexistent/hopper.xml"), std::runtime_error);
    const auto broken = std::filesystem::temp_directory_path() / "rl_broken_model.xml";
    std::ofstream(broken) << "<mujoco><worldbody><body><geom type=\"capsule\" size=\"x\"/></body></worldbody></mujoco>";
    rl::TaskOptions bad;
    bad.model_path = broken.string();
    CHECK_THROWS_WITH_AS(rl::make_task("Hopper", bad), doctest::Contains(broken.string().c_str()), std::runtime_error);
    std::filesystem::remove(broken);
    CHECK_THROWS_AS(rl::make_task("Humanoid"), rl::UsageError);
  }

  TEST_CASE("batched evaluation: the same episodes whatever the thread count, and as one at a time") {
    auto task = rl::make_task("Hopper");
    // A fixed linear policy, computed column by column, so a single-episode loop can redo it.
    Eigen::MatrixXf w = Eigen::MatrixXf::Zero(3, 11);
    w(0, 1) = 1.0f;
    w(1, 6) = -0.3f;
    w(2, 2) = 0.5f;
    auto policy = [&](Eigen::Map<const Eigen::MatrixXf> obs, Eigen::Map<Eigen::MatrixXf> act) {
      for (Eigen::Index j = 0; j < obs.cols(); ++j) act.col(j) = (w * obs.col(j)).array().tanh().matrix();
    };
    std::vector<std::vector<rl::EpisodeResult>> by_threads;
    for (int threads : {1, 2, 3}) {
      rl::BatchEvaluator eval(*task, 7, threads);
      rl::Rng rng(11);
      by_threads.push_back(eval.run(policy, rng));
    }
    for (std::size_t k = 1; k < by_threads.size(); ++k)
      for (std::size_t i = 0; i < 7; ++i) {
        CHECK(std::memcmp(&by_threads[k][i].ret, &by_threads[0][i].ret, sizeof(double)) == 0);
        CHECK(by_threads[k][i].length == by_threads[0][i].length);
      }
    // One at a time: episode i is reset from the i-th number of the caller's stream.
    rl::Rng rng(11);
    bool lengths_differ = false;
    for (std::size_t i = 0; i < 7; ++i) {
      rl::Rng episode_rng(rng.next_u64());
      task->reset(episode_rng);
      double ret = 0;
      int length = 0;
      Eigen::MatrixXf obs(11, 1), act(3, 1);
      while (!task->done()) {
        for (int r = 0; r < 11; ++r) obs(r, 0) = static_cast<float>(task->observation()[r]);
        policy(Eigen::Map<const Eigen::MatrixXf>(obs.data(), 11, 1), Eigen::Map<Eigen::MatrixXf>(act.data(), 3, 1));
        ret += task->step(std::span<const float>(act.data(), 3)).reward;
        ++length;
      }
      CHECK(ret == by_threads[0][i].ret);
      CHECK(length == by_threads[0][i].length);
      lengths_differ = lengths_differ || length != by_threads[0][0].length;
    }
    CHECK(lengths_differ);  // the copies really ran different episodes, ending at different steps
  }

  TEST_CASE("batched evaluation: a transition sink sees every step, in a fixed order") {
    auto task = rl::make_task("InvertedPendulum");
    rl::BatchEvaluator eval(*task, 4, 2);
    auto zero = [](Eigen::Map<const Eigen::MatrixXf>, Eigen::Map<Eigen::MatrixXf> act) { act.setZero(); };
    int seen = 0, ends = 0;
    const rl::TransitionSink sink = [&](const std::vector<double>& o, std::span<const float> a, double r,
                                        const std::vector<double>& o2, bool terminated, bool truncated) {
      CHECK(o.size() == 4);
      CHECK(o2.size() == 4);
      CHECK(a.size() == 1);
      CHECK(r == 1.0);
      ++seen;
      ends += terminated || truncated;
    };
    rl::Rng rng(3);
    const auto results = eval.run(zero, rng, &sink);
    int total = 0;
    for (const auto& e : results) total += e.length;
    CHECK(seen == total);
    CHECK(ends == 4);
  }
}
