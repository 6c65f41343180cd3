#include "serl/agents/replay_buffer.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "serl/agents/n_step_returns.h"
#include "support/allocation_counter.h"

namespace serl {
namespace {

ReplayConfig Prioritized(std::int64_t capacity) {
  ReplayConfig c;
  c.capacity = capacity;
  c.prioritized = true;
  return c;
}

// Adds transition k: observation (k, −k), action (k), reward k.
void AddNumbered(ReplayBuffer<double>& buffer, int k, bool terminated = false,
                 bool truncated = false) {
  Eigen::Vector2d obs(k, -k), next(k + 1, -k - 1);
  Eigen::Matrix<double, 1, 1> act(k);
  buffer.Add(obs, act, static_cast<double>(k), next, terminated, truncated);
}

TEST_CASE("Sum tree totals and finds prefixes, also after updates and overwrites",
          "[agents][replay]") {
  SumTree tree(5);
  const double values[] = {1.0, 0.0, 2.0, 3.0, 0.5};
  for (int i = 0; i < 5; ++i) tree.Set(i, values[i]);
  CHECK(tree.Total() == 6.5);
  CHECK(tree.Min() == 0.0);
  CHECK(tree.Find(0.0) == 0);
  CHECK(tree.Find(0.999) == 0);
  CHECK(tree.Find(1.0) == 2);  // leaf 1 holds no mass
  CHECK(tree.Find(2.999) == 2);
  CHECK(tree.Find(3.0) == 3);
  CHECK(tree.Find(6.49) == 4);
  CHECK(tree.Find(7.0) == 4);  // beyond the total: the last leaf with mass
  tree.Set(3, 0.25);
  CHECK(tree.Total() == Approx(3.75));
  tree.Set(1, 4.0);
  CHECK(tree.Total() == Approx(7.75));
  CHECK(tree.Min() == 0.25);
}

TEST_CASE("PER samples in proportion to priority^alpha", "[agents][replay]") {
  ReplayBuffer<double> buffer(2, 1, Prioritized(8), 5);
  for (int k = 0; k < 8; ++k) AddNumbered(buffer, k);
  // Priorities |δ| + ε for δ = 0.5 · (k + 1).
  std::vector<std::int64_t> all(8);
  Eigen::VectorXd td(8);
  for (int k = 0; k < 8; ++k) {
    all[k] = k;
    td[k] = 0.5 * (k + 1);
  }
  buffer.UpdatePriorities(all, td);
  double z = 0.0;
  for (int k = 0; k < 8; ++k) z += std::pow(td[k] + 1e-6, 0.5);

  TransitionBatch<double> batch;
  std::vector<int> counts(8, 0);
  const int draws = 20000, batch_size = 16;
  for (int d = 0; d < draws; ++d) {
    buffer.Sample(batch_size, &batch);
    for (std::int64_t i : batch.indices) ++counts[i];
  }
  const double n = static_cast<double>(draws) * batch_size;
  for (int k = 0; k < 8; ++k) {
    const double p = std::pow(td[k] + 1e-6, 0.5) / z;
    CHECK(buffer.Probability(k) == Approx(p).epsilon(1e-12));
    // Stratified draws vary less than independent ones; 5 binomial σ bounds either.
    CHECK(std::abs(counts[k] / n - p) < 5.0 * std::sqrt(p * (1 - p) / n));
  }
}

TEST_CASE("PER importance weights are (N P(i))^-beta over their buffer maximum, beta anneals",
          "[agents][replay]") {
  ReplayConfig config = Prioritized(4);
  config.beta = 0.4;
  config.beta_anneal_samples = 10;
  ReplayBuffer<double> buffer(2, 1, config, 6);
  for (int k = 0; k < 4; ++k) AddNumbered(buffer, k);
  buffer.UpdatePriorities({0, 1, 2, 3}, (Eigen::VectorXd(4) << 1.0, 4.0, 9.0, 16.0).finished());
  TransitionBatch<double> batch;
  for (int s = 0; s <= 12; ++s) {
    const double beta = std::min(1.0, 0.4 + 0.6 * s / 10.0);
    CHECK(buffer.beta() == Approx(beta));
    buffer.Sample(8, &batch);
    const double p_min = buffer.Probability(0);  // the smallest priority
    for (int k = 0; k < 8; ++k) {
      const std::int64_t i = batch.indices[k];
      const double w = std::pow(4 * buffer.Probability(i), -beta) / std::pow(4 * p_min, -beta);
      REQUIRE(batch.weight[k] == Approx(w).epsilon(1e-12));
      REQUIRE(batch.weight[k] <= 1.0);
    }
  }
}

TEST_CASE("PER gives new transitions the largest priority and overwrites the oldest",
          "[agents][replay]") {
  ReplayBuffer<double> buffer(2, 1, Prioritized(3), 7);
  for (int k = 0; k < 3; ++k) AddNumbered(buffer, k);
  buffer.UpdatePriorities({0, 1, 2}, (Eigen::VectorXd(3) << 0.1, 3.0, 0.2).finished());
  AddNumbered(buffer, 3);  // overwrites slot 0 at max priority 3 + ε
  CHECK(buffer.size() == 3);
  const double p_new = std::pow(3.0 + 1e-6, 0.5);
  const double total = 2 * p_new + std::pow(0.2 + 1e-6, 0.5);
  CHECK(buffer.Probability(0) == Approx(p_new / total).epsilon(1e-12));
  CHECK(buffer.Probability(2) == Approx(std::pow(0.2 + 1e-6, 0.5) / total).epsilon(1e-12));
  TransitionBatch<double> batch;
  bool saw_new = false;
  for (int d = 0; d < 50; ++d) {
    buffer.Sample(3, &batch);
    for (int k = 0; k < 3; ++k) {
      if (batch.indices[k] == 0) {
        saw_new = true;
        CHECK(batch.reward[k] == 3.0);  // the overwriting transition, not the first one
        CHECK(batch.observation(0, k) == 3.0);
        CHECK(batch.next_observation(1, k) == -4.0);
      }
    }
  }
  CHECK(saw_new);
}

TEST_CASE("Uniform replay samples every stored transition alike", "[agents][replay]") {
  ReplayConfig config;
  config.prioritized = false;
  config.capacity = 10;
  ReplayBuffer<double> buffer(2, 1, config, 8);
  for (int k = 0; k < 6; ++k) AddNumbered(buffer, k, k == 2, k == 4);
  TransitionBatch<double> batch;
  std::vector<int> counts(6, 0);
  const int draws = 6000;
  for (int d = 0; d < draws; ++d) {
    buffer.Sample(10, &batch);
    for (int k = 0; k < 10; ++k) {
      ++counts[batch.indices[k]];
      REQUIRE(batch.weight[k] == 1.0);
      REQUIRE(batch.terminated[k] == (batch.indices[k] == 2 ? 1.0 : 0.0));
    }
  }
  const double n = draws * 10.0, p = 1.0 / 6;
  for (int c : counts) CHECK(std::abs(c / n - p) < 5.0 * std::sqrt(p * (1 - p) / n));
}

TEST_CASE("Replay add and sample do not allocate", "[agents][replay]") {
  ReplayBuffer<float> buffer(14, 12, Prioritized(1000), 9);
  const Eigen::VectorXf obs = Eigen::VectorXf::Ones(14), act = Eigen::VectorXf::Ones(12);
  TransitionBatch<float> batch;
  buffer.Add(obs, act, 1.0f, obs, false, false);
  buffer.Sample(32, &batch);
  testing::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) {
    buffer.Add(obs, act, 1.0f, obs, false, false);
    buffer.Sample(32, &batch);
    buffer.UpdatePriorities(batch.indices, batch.reward);
  }
  CHECK(counter.count() == 0);
}

TEST_CASE("Replay config validation names the bad key", "[agents][replay]") {
  ReplayConfig config;
  std::string error;
  CHECK(config.Validate(&error));
  config.alpha = 1.5;
  CHECK_FALSE(config.Validate(&error));
  CHECK(error.find("alpha") == 0);
}

}  // namespace
}  // namespace serl

namespace serl {
namespace {

// The stored transitions in insertion order (a uniform buffer that never wrapped), read back
// through a full checkpoint state.
ReplayBuffer<double>::State Stored(const ReplayBuffer<double>& buffer) { return buffer.Save(); }

TEST_CASE("n-step returns: discounted sums, cut at termination, bootstrapped at truncation",
          "[agents][replay][n_step]") {
  ReplayConfig uniform;
  uniform.prioritized = false;
  uniform.capacity = 100;
  ReplayBuffer<double> buffer(2, 1, uniform, 1);
  NStepReturns<double> n_step(2, 1, 3, 0.5);
  // Episode 1: rewards 1, 2, 4, 8, terminated at its 4th step (observation k, next k + 1).
  auto step = [&](int k, double reward, bool terminated, bool truncated) {
    const Eigen::Vector2d obs(k, 0), next(k + 1, 0);
    const Eigen::Matrix<double, 1, 1> act(k);
    n_step.Add(obs, act, reward, next, terminated, truncated, &buffer);
  };
  step(0, 1, false, false);
  step(1, 2, false, false);
  CHECK(buffer.size() == 0);  // waiting for the third step
  CHECK(n_step.pending() == 2);
  step(2, 4, false, false);
  step(3, 8, true, false);
  CHECK(n_step.pending() == 0);
  // Episode 2: rewards 1, 1, cut by the time limit at its 2nd step.
  step(10, 1, false, false);
  step(11, 1, false, true);
  const auto s = Stored(buffer);
  REQUIRE(s.size == 6);
  // By hand: R_t = Σ_k 0.5^k r_{t+k} over at most 3 steps; next = s_{t+m}.
  const double returns[] = {
      1 + 0.5 * 2 + 0.25 * 4, 2 + 0.5 * 4 + 0.25 * 8, 4 + 0.5 * 8, 8, 1 + 0.5 * 1, 1};
  const int next[] = {3, 4, 4, 4, 12, 12};
  const int horizons[] = {3, 3, 2, 1, 2, 1};
  const int observed[] = {0, 1, 2, 3, 10, 11};
  const bool terminated[] = {false, true, true, true, false, false};
  const bool truncated[] = {false, false, false, false, true, true};
  for (int i = 0; i < 6; ++i) {
    INFO("transition " << i);
    CHECK(s.observations(0, i) == observed[i]);
    CHECK(s.rewards[i] == Approx(returns[i]).epsilon(1e-15));
    CHECK(s.next_observations(0, i) == next[i]);
    CHECK(s.horizons[i] == horizons[i]);
    CHECK(static_cast<bool>(s.terminated[i]) == terminated[i]);
    CHECK(static_cast<bool>(s.truncated[i]) == truncated[i]);
  }
  // A sample hands each transition's horizon to the learner.
  TransitionBatch<double> batch;
  buffer.Sample(64, &batch);
  for (int k = 0; k < batch.size(); ++k) CHECK(batch.horizon[k] == horizons[batch.indices[k]]);
}

TEST_CASE("One-step returns pass every step on unchanged", "[agents][replay][n_step]") {
  ReplayConfig uniform;
  uniform.prioritized = false;
  ReplayBuffer<double> a(2, 1, uniform, 1), b(2, 1, uniform, 1);
  NStepReturns<double> one(2, 1, 1, 0.9);
  for (int k = 0; k < 7; ++k) {
    const Eigen::Vector2d obs(k, -k), next(k + 1, -k - 1);
    const Eigen::Matrix<double, 1, 1> act(k);
    one.Add(obs, act, -0.3 * k, next, k == 4, k == 6, &a);
    b.Add(obs, act, -0.3 * k, next, k == 4, k == 6);
    CHECK(one.pending() == 0);
  }
  const auto x = a.Save(), y = b.Save();
  CHECK(x.observations == y.observations);
  CHECK(x.rewards == y.rewards);
  CHECK(x.next_observations == y.next_observations);
  CHECK(x.terminated == y.terminated);
  CHECK(x.horizons == y.horizons);
}

}  // namespace
}  // namespace serl
