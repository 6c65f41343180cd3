#include "serl/agents/ppo.h"

#include <catch2/catch.hpp>
#include <chrono>
#include <numeric>

#include "support/allocation_counter.h"
#include "support/double_integrator.h"
#include "support/gradient_check.h"

namespace serl {
namespace {

using testing::NumericalGradient;
using testing::RelativeError;

PpoConfig Small(int rollout) {
  PpoConfig c;
  c.actor_hidden = {8, 8};
  c.value_hidden = {8};
  c.rollout_steps = rollout;
  c.minibatch_size = 4;
  c.entropy_coef = 0.01;
  return c;
}

// A rollout of random observations and rewards, episodes of `length` steps, the last of
// each terminated or (every other one) truncated.
void FillRollout(Ppo<double>& ppo, int length, Rng& rng, double offset = 0.0) {
  Eigen::VectorXd obs(ppo.obs_dim()), next(ppo.obs_dim()),
      shift = Eigen::VectorXd::Constant(ppo.act_dim(), offset), action(ppo.act_dim());
  for (int t = 0; !ppo.RolloutFull(); ++t) {
    for (Eigen::Index k = 0; k < obs.size(); ++k) obs[k] = 3.0 * StandardNormal(rng) + 1.0;
    for (Eigen::Index k = 0; k < next.size(); ++k) next[k] = StandardNormal(rng);
    ppo.Explore(obs, shift, rng, action);
    const bool end = (t + 1) % length == 0;
    const bool terminated = end && ((t + 1) / length) % 2 == 1;
    ppo.Record(-Uniform01(rng), terminated, end && !terminated, next);
  }
}

// The actor's, log σ's and the value network's parameters as one vector, and back.
Eigen::VectorXd AllParameters(Ppo<double>& p) {
  Eigen::VectorXd x(p.actor().parameter_count() + p.act_dim() + p.value().parameter_count());
  x << p.actor().parameters(), p.log_std(), p.value().parameters();
  return x;
}
void SetAllParameters(Ppo<double>& p, const Eigen::VectorXd& x) {
  const Eigen::Index a = p.actor().parameter_count(), s = p.act_dim();
  p.actor().parameters() = x.head(a);
  p.log_std() = x.segment(a, s);
  p.value().parameters() = x.tail(p.value().parameter_count());
}

// The relative error between MinibatchLoss's gradients (all parameters) and central
// differences of the loss; the parameters are left where they were.
double LossGradientError(Ppo<double>& ppo, const std::vector<Eigen::Index>& columns) {
  ppo.MinibatchLoss(columns);
  Eigen::VectorXd analytic(AllParameters(ppo).size());
  analytic << ppo.actor().gradients(), ppo.log_std_gradient(), ppo.value().gradients();
  Eigen::VectorXd x = AllParameters(ppo);
  const Eigen::VectorXd start = x;
  const Eigen::VectorXd numeric = NumericalGradient(x, [&] {
    SetAllParameters(ppo, x);
    return ppo.MinibatchLoss(columns);
  });
  SetAllParameters(ppo, start);
  return RelativeError(analytic, numeric);
}

TEST_CASE("PPO loss gradient agrees with finite differences, also where clipping acts",
          "[agents][ppo]") {
  Rng rng(1);
  Ppo<double> ppo(3, 2, Small(12), 2);
  FillRollout(ppo, 5, rng, 0.2);
  ppo.ComputeAdvantages();
  // Move the policy away from the one that drew the samples, so that ratios leave 1 ± ε.
  ppo.actor().parameters() += 0.3 * Eigen::VectorXd::Random(ppo.actor().parameter_count());
  ppo.log_std().array() += 0.1;
  std::vector<Eigen::Index> columns(12);
  std::iota(columns.begin(), columns.end(), 0);
  ppo.MinibatchLoss(columns);
  // Both branches of the min are exercised.
  CHECK(ppo.last_clip_fraction() > 0.0);
  CHECK(ppo.last_clip_fraction() < 1.0);
  CHECK(LossGradientError(ppo, columns) < 1e-6);
}

TEST_CASE(
    "PPO's CAPS terms: gradient checks, zero for a constant policy, no successor across episodes",
    "[agents][ppo]") {
  Rng rng(4);
  PpoConfig config = Small(12);
  config.caps.temporal_weight = 0.7;
  config.caps.spatial_weight = 1.3;
  config.caps.spatial_sigma = 0.2;
  Ppo<double> ppo(3, 2, config, 2);
  FillRollout(ppo, 5, rng, 0.2);
  ppo.ComputeAdvantages();
  ppo.actor().parameters() += 0.3 * Eigen::VectorXd::Random(ppo.actor().parameter_count());
  std::vector<Eigen::Index> columns(12);
  std::iota(columns.begin(), columns.end(), 0);
  ppo.DrawCapsNoise(12);
  const Eigen::VectorXd x = AllParameters(ppo);
  const double with_caps = ppo.MinibatchLoss(columns);
  CHECK(LossGradientError(ppo, columns) < 1e-6);
  // The terms are what they add: the same loss without them is lower by a positive amount.
  Ppo<double> plain(3, 2, Small(12), 2);
  Rng same(4);
  FillRollout(plain, 5, same, 0.2);
  plain.ComputeAdvantages();
  SetAllParameters(plain, x);
  CHECK(with_caps > plain.MinibatchLoss(columns));
  // A policy whose mean ignores the observation (zero first layer) has nothing to smooth.
  ppo.actor().Weight(0).setZero();
  plain.actor().parameters() = ppo.actor().parameters();
  CHECK(ppo.MinibatchLoss(columns) == Approx(plain.MinibatchLoss(columns)).epsilon(1e-12));

  // Episodes of one step: no sample has a successor, so the temporal term adds nothing.
  PpoConfig temporal_config = Small(12);
  temporal_config.caps.temporal_weight = 5.0;
  Ppo<double> temporal(3, 2, temporal_config, 2), reference(3, 2, Small(12), 2);
  Rng r1(8), r2(8);
  FillRollout(temporal, 1, r1);
  FillRollout(reference, 1, r2);
  temporal.ComputeAdvantages();
  reference.ComputeAdvantages();
  CHECK(temporal.MinibatchLoss(columns) == reference.MinibatchLoss(columns));
}

TEST_CASE("PPO's first minibatch sees ratio 1: the offset is part of the sampling distribution",
          "[agents][ppo]") {
  Rng rng(3);
  Ppo<double> ppo(3, 2, Small(16), 4);
  FillRollout(ppo, 8, rng, 0.7);
  ppo.ComputeAdvantages();
  std::vector<Eigen::Index> columns(16);
  std::iota(columns.begin(), columns.end(), 0);
  ppo.MinibatchLoss(columns);
  const PpoUpdateStats stats = ppo.Update();  // 1st minibatch of epoch 1 had ratio ≡ 1
  CHECK(stats.approx_kl < 0.05);
  // An offset shifts the drawn actions' mean by itself.
  Ppo<double> probe(3, 2, Small(4000), 5);
  Eigen::VectorXd obs = Eigen::VectorXd::Zero(3), offset(2), a(2), sum = Eigen::VectorXd::Zero(2);
  offset << 0.5, -0.25;
  for (int k = 0; k < 4000; ++k) {
    probe.Explore(obs, offset, rng, a);
    probe.Record(0.0, false, false, obs);
    sum += a;
  }
  const Eigen::VectorXd mean_at_zero = probe.DeterministicActor().Forward(obs);
  CHECK((sum / 4000.0 - offset - mean_at_zero).cwiseAbs().maxCoeff() < 0.05);  // σ = 1: 3.2 σ/√n
}

TEST_CASE("PPO's GAE stops at terminations and bootstraps truncations and the rollout end",
          "[agents][ppo]") {
  PpoConfig config = Small(4);
  config.gamma = 0.9;
  config.gae_lambda = 0.5;
  config.normalize_observations = false;
  Ppo<double> ppo(1, 1, config, 6);
  Rng rng(7);
  Eigen::VectorXd a(1), offset = Eigen::VectorXd::Zero(1);
  auto obs = [](double v) { return Eigen::VectorXd::Constant(1, v); };
  // t0 → t1 terminated; t2 truncated (s' = 5); t3 the rollout's end (s' = 6).
  const double rewards[] = {1.0, 2.0, 3.0, 4.0};
  const bool terminated[] = {false, true, false, false}, truncated[] = {false, false, true, false};
  for (int t = 0; t < 4; ++t) {
    ppo.Explore(obs(t), offset, rng, a);
    ppo.Record(rewards[t], terminated[t], truncated[t], obs(t == 2 ? 5 : 6));
  }
  auto v = [&](double s) {
    Eigen::VectorXd x = obs(s);
    return ppo.value().Forward(x)(0, 0);
  };
  ppo.ComputeAdvantages();
  const double d1 = 2.0 - v(1);  // terminated: no bootstrap
  const double d0 = 1.0 + 0.9 * v(1) - v(0);
  const double d2 = 3.0 + 0.9 * v(5) - v(2);  // truncated: V(s')
  const double d3 = 4.0 + 0.9 * v(6) - v(3);  // the rollout ends: V(s')
  CHECK(ppo.advantages()[1] == Approx(d1).epsilon(1e-12));
  CHECK(ppo.advantages()[0] == Approx(d0 + 0.9 * 0.5 * d1).epsilon(1e-12));
  CHECK(ppo.advantages()[2] == Approx(d2).epsilon(1e-12));
  CHECK(ppo.advantages()[3] == Approx(d3).epsilon(1e-12));
  CHECK(ppo.returns()[0] == Approx(ppo.advantages()[0] + v(0)).epsilon(1e-12));
}

TEST_CASE("PPO's deterministic actor folds the observation normalization into its first layer",
          "[agents][ppo]") {
  Rng rng(8);
  Ppo<double> ppo(3, 2, Small(64), 9);
  FillRollout(ppo, 10, rng);
  const ObservationNormalizer& norm = ppo.normalizer();
  CHECK(norm.mean()[0] == Approx(1.0).margin(1.0));  // observations ~ N(1, 9)
  CHECK(norm.var()[0] == Approx(9.0).epsilon(0.5));
  Eigen::VectorXd raw(3);
  raw << 2.0, -1.0, 0.5;
  Eigen::VectorXd normalized(3);
  norm.Normalize(raw, normalized);
  const Eigen::VectorXd expected = ppo.actor().Forward(normalized);
  Mlp<double> folded = ppo.DeterministicActor();
  const Eigen::VectorXd got = folded.Forward(raw);
  CHECK((got - expected).norm() < 1e-12);
}

TEST_CASE("PPO explore, record and update do not allocate after the first rollout",
          "[agents][ppo]") {
  PpoConfig config;  // the defaults: 64x64, 2048 steps, minibatches of 64
  config.rollout_steps = 256;
  Ppo<float> ppo(22, 8, config, 10);
  Rng rng(11);
  Eigen::VectorXd obs = Eigen::VectorXd::Random(22), offset = Eigen::VectorXd::Zero(8), a(8);
  auto rollout = [&] {
    while (!ppo.RolloutFull()) {
      ppo.Explore(obs, offset, rng, a);
      ppo.Record(-1.0, false, ppo.rollout_size() % 50 == 49, obs);
    }
    ppo.Update();
  };
  rollout();
  testing::AllocationCounter counter;
  rollout();
  CHECK(counter.count() == 0);
}

TEST_CASE("PPO learns to park a double integrator, which random actions cannot",
          "[agents][ppo][learning]") {
  using testing::DoubleIntegrator;
  const auto start = std::chrono::steady_clock::now();
  PpoConfig config;
  config.rollout_steps = 2000;
  Ppo<double> ppo(4, 2, config, 31);
  Rng rng(32);
  DoubleIntegrator env;
  Eigen::VectorXd obs(4), next(4), offset = Eigen::VectorXd::Zero(2), a(2);
  const int episodes = 2500;
  for (int e = 0; e < episodes; ++e) {
    env.Reset(rng);
    for (int t = 0; t < DoubleIntegrator::kHorizon; ++t) {
      obs = env.Observe();
      ppo.Explore(obs, offset, rng, a);
      const double r = env.Step(a);
      next = env.Observe();
      ppo.Record(r, false, env.t == DoubleIntegrator::kHorizon, next);
      if (ppo.RolloutFull()) ppo.Update();
    }
  }
  Mlp<double> actor = ppo.DeterministicActor();
  const double learned = testing::Evaluate(
      [&](const Eigen::Vector4d& s, Rng&) -> Eigen::Vector2d { return actor.Forward(s); });
  const double random = testing::RandomPolicyDistance();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  INFO("final distance: learned " << learned << ", random " << random << ", " << seconds << " s");
  CHECK(random > 0.5);
  CHECK(learned < 0.1);
}

}  // namespace
}  // namespace serl
