#include "serl/agents/ssrl.h"

#include <algorithm>
#include <catch2/catch.hpp>

#include "support/allocation_counter.h"
#include "support/gradient_check.h"

namespace serl {
namespace {

using Matrix = Eigen::MatrixXd;

// An episode of `length` steps whose observations all carry its id (row 0) and step (row 1).
struct Episode {
  Matrix observations, actions;
  double episode_return;
};
Episode MakeEpisode(int id, int length, double episode_return) {
  Episode e{Matrix(2, length), Matrix(1, length), episode_return};
  for (int t = 0; t < length; ++t) {
    e.observations.col(t) << id, t;
    e.actions(0, t) = 0.01 * id;
  }
  return e;
}

TEST_CASE("The SSRL buffer keeps the best transitions by episode return, sorted, capped",
          "[agents][ssrl]") {
  Rng rng(1);
  const int capacity = 50;
  ReturnSortedBuffer<double> buffer(2, 1, capacity);
  std::vector<Episode> added;
  for (int id = 0; id < 40; ++id) {
    // Returns on a coarse grid, so that ties happen.
    const double r = -std::floor(10.0 * Uniform01(rng));
    added.push_back(MakeEpisode(id, 1 + static_cast<int>(UniformIndex(rng, 12)), r));
    buffer.AddEpisode(added.back().observations, added.back().actions, r);
  }
  // The expected content: every transition, best return first, ties in arrival order (an
  // episode enters after those of equal return), the first `capacity` of them.
  std::vector<std::pair<double, Eigen::Vector2d>> all;
  for (const Episode& e : added)
    for (Eigen::Index t = 0; t < e.observations.cols(); ++t)
      all.emplace_back(e.episode_return, e.observations.col(t));
  std::stable_sort(all.begin(), all.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  REQUIRE(buffer.size() == capacity);
  for (int k = 0; k < capacity; ++k) {
    INFO("transition " << k);
    CHECK(buffer.ReturnAt(k) == all[k].first);
    CHECK(Eigen::Vector2d(buffer.observations().col(k)) == all[k].second);
    CHECK(buffer.actions()(0, k) == 0.01 * all[k].second.x());
  }
  // An episode worse than a full buffer's worst changes nothing; a better one enters whole.
  const Episode bad = MakeEpisode(100, 5, -1e9);
  buffer.AddEpisode(bad.observations, bad.actions, bad.episode_return);
  CHECK(buffer.ReturnAt(capacity - 1) == all[capacity - 1].first);
  const Episode best = MakeEpisode(101, 7, 1.0);
  buffer.AddEpisode(best.observations, best.actions, best.episode_return);
  for (int k = 0; k < 7; ++k) CHECK(buffer.observations()(0, k) == 101);
  CHECK(buffer.ReturnAt(7) == all[0].first);
  CHECK(buffer.size() == capacity);
}

TEST_CASE("The SSRL buffer samples only stored transitions, uniformly, without allocating",
          "[agents][ssrl]") {
  ReturnSortedBuffer<double> buffer(2, 1, 10);
  const Episode a = MakeEpisode(1, 4, -1.0), b = MakeEpisode(2, 2, -2.0);
  buffer.AddEpisode(a.observations, a.actions, a.episode_return);
  buffer.AddEpisode(b.observations, b.actions, b.episode_return);
  Rng rng(2);
  Matrix obs, act;
  buffer.Sample(600, rng, &obs, &act);
  testing::AllocationCounter counter;
  buffer.Sample(600, rng, &obs, &act);
  buffer.AddEpisode(a.observations, a.actions, -1.5);
  CHECK(counter.count() == 0);
  int from_a = 0;
  for (int i = 0; i < 600; ++i) {
    REQUIRE((obs(0, i) == 1 || obs(0, i) == 2));
    from_a += obs(0, i) == 1;
  }
  CHECK(from_a == Approx(400).margin(45));  // 4 of the 6 transitions stored then
}

TEST_CASE("SSRL's imitation loss gradient agrees with finite differences", "[agents][ssrl]") {
  SsrlConfig config;
  config.hidden = {6, 5};
  Ssrl<double> ssrl(3, 2, config, 3);
  const Matrix s = Matrix::Random(3, 7), a = 0.8 * Matrix::Random(2, 7);
  ssrl.ImitationLoss(s, a);
  const Eigen::VectorXd analytic = ssrl.policy().gradients();
  Eigen::VectorXd& x = ssrl.policy().parameters();
  const Eigen::VectorXd numeric =
      testing::NumericalGradient(x, [&] { return ssrl.ImitationLoss(s, a); });
  CHECK(testing::RelativeError(analytic, numeric) < 1e-7);
}

TEST_CASE("SSRL imitates the actions of its best episodes", "[agents][ssrl][learning]") {
  // Good episodes act a = tanh-reachable 0.5 sin(s); bad ones act −0.5 sin(s): the policy must
  // follow the good ones, which the buffer keeps.
  SsrlConfig config;
  config.buffer_transitions = 200;
  config.updates_per_episode = 20;
  config.optimizer.learning_rate = 3e-3;
  Ssrl<double> ssrl(1, 1, config, 4);
  Rng rng(5);
  for (int e = 0; e < 200; ++e) {
    const bool good = e % 2 == 0;
    Matrix s(1, 20), a(1, 20);
    for (int t = 0; t < 20; ++t) {
      s(0, t) = 6.0 * Uniform01(rng) - 3.0;
      a(0, t) = (good ? 0.5 : -0.5) * std::sin(s(0, t));
    }
    ssrl.EndEpisode(s, a, good ? -1.0 - Uniform01(rng) : -5.0 - Uniform01(rng));
  }
  double error = 0.0;
  for (double x = -3.0; x <= 3.0; x += 0.25) {
    const Eigen::VectorXd s = Eigen::VectorXd::Constant(1, x);
    error = std::max(error, std::abs(ssrl.Act(s)(0, 0) - 0.5 * std::sin(x)));
  }
  CHECK(error < 0.1);
}

}  // namespace
}  // namespace serl
