#include "serl/agents/td3.h"

#include <catch2/catch.hpp>

#include "serl/agents/action_noise.h"
#include "support/allocation_counter.h"
#include "support/double_integrator.h"
#include "support/gradient_check.h"

namespace serl {
namespace {

using testing::DoubleIntegrator;
using testing::Evaluate;
using testing::NumericalGradient;
using testing::RelativeError;

Td3Config Small() {
  Td3Config c;
  c.actor_hidden = {16, 8};
  c.critic_hidden = {16, 8};
  return c;
}

TransitionBatch<double> RandomBatch(int obs, int act, int batch, Rng& rng) {
  TransitionBatch<double> b;
  b.Resize(obs, act, batch);
  auto fill = [&rng](auto& m, double lo, double hi) {
    for (Eigen::Index k = 0; k < m.size(); ++k) m.data()[k] = lo + (hi - lo) * Uniform01(rng);
  };
  fill(b.observation, -1, 1);
  fill(b.action, -1, 1);
  fill(b.reward, -2, 0);
  fill(b.next_observation, -1, 1);
  fill(b.weight, 0.2, 1);
  for (int k = 0; k < batch; ++k) b.terminated[k] = k % 3 == 0 ? 1.0 : 0.0;
  b.horizon.setOnes();
  return b;
}

// Every network and every optimizer moment of two TD3s, bit for bit.
void CheckSameBits(Td3<float>& a, Td3<float>& b) {
  auto same = [](const Eigen::VectorXf& x, const Eigen::VectorXf& y) {
    return (x.array() == y.array()).all();
  };
  auto same_adam = [&](Adam<float>& x, Adam<float>& y) {
    return same(x.first_moment(), y.first_moment()) && same(x.second_moment(), y.second_moment());
  };
  CHECK(same(a.actor().parameters(), b.actor().parameters()));
  CHECK(same(a.actor_target().parameters(), b.actor_target().parameters()));
  CHECK(same_adam(a.actor_optimizer(), b.actor_optimizer()));
  for (int k = 0; k < 2; ++k) {
    CHECK(same(a.critic(k).parameters(), b.critic(k).parameters()));
    CHECK(same(a.critic_target(k).parameters(), b.critic_target(k).parameters()));
    CHECK(same_adam(a.critic_optimizer(k), b.critic_optimizer(k)));
  }
}

TEST_CASE("TD3 critic loss gradient agrees with finite differences", "[agents][td3]") {
  Rng rng(1);
  Td3Config config = Small();
  config.critic_layer_norm = GENERATE(false, true);
  Td3<double> td3(4, 3, config, 2);
  const TransitionBatch<double> batch = RandomBatch(4, 3, 9, rng);
  const Eigen::VectorXd y = td3.ComputeTargets(batch);  // held fixed, as a stop-gradient
  for (int k = 0; k < 2; ++k) {
    td3.critic(0).ZeroGradients();  // the loss adds to the gradients
    td3.critic(1).ZeroGradients();
    td3.CriticLoss(batch, y);
    const Eigen::VectorXd analytic = td3.critic(k).gradients();
    const Eigen::VectorXd numeric =
        NumericalGradient(td3.critic(k).parameters(), [&] { return td3.CriticLoss(batch, y); });
    CHECK(RelativeError(analytic, numeric) < 1e-5);
  }
}

TEST_CASE("TD3 actor loss gradient agrees with finite differences", "[agents][td3]") {
  Rng rng(3);
  Td3Config config = Small();
  config.critic_layer_norm = GENERATE(false, true);  // dQ/da through a normalized critic
  Td3<double> td3(4, 3, config, 4);
  const TransitionBatch<double> batch = RandomBatch(4, 3, 9, rng);
  td3.ActorLoss(batch);
  const Eigen::VectorXd analytic = td3.actor().gradients();
  const Eigen::VectorXd numeric =
      NumericalGradient(td3.actor().parameters(), [&] { return td3.ActorLoss(batch); });
  CHECK(RelativeError(analytic, numeric) < 1e-5);
}

TEST_CASE("TD3 actor loss with the CAPS terms agrees with finite differences", "[agents][td3]") {
  Rng rng(3);
  Td3Config config = Small();
  config.caps.temporal_weight = GENERATE(0.0, 0.7);
  config.caps.spatial_weight = GENERATE(0.0, 2.0);
  config.caps.spatial_sigma = 0.3;
  Td3<double> td3(4, 3, config, 4);
  const TransitionBatch<double> batch = RandomBatch(4, 3, 9, rng);
  td3.DrawSpatialNoise(batch.size());  // held fixed over the finite differences
  const double loss = td3.ActorLoss(batch);
  const Eigen::VectorXd analytic = td3.actor().gradients();
  const Eigen::VectorXd numeric =
      NumericalGradient(td3.actor().parameters(), [&] { return td3.ActorLoss(batch); });
  CHECK(RelativeError(analytic, numeric) < 1e-5);
  // The terms by hand: −mean Q1 plus the weighted mean squared action gaps (the spatial
  // neighbours are s + ε, ε drawn with σ_s, so they are not s).
  const Eigen::MatrixXd a = td3.actor().Forward(batch.observation);
  const Eigen::MatrixXd a_next = td3.actor().Forward(batch.next_observation);
  Eigen::MatrixXd critic_input(7, 9);
  critic_input << batch.observation, a;
  const double q = td3.critic(0).Forward(critic_input).mean();
  const double temporal = (a - a_next).colwise().squaredNorm().mean();
  CHECK(td3.last_actor_q() == Approx(q).epsilon(1e-12));
  if (config.caps.spatial_weight == 0.0)
    CHECK(loss == Approx(-q + config.caps.temporal_weight * temporal).epsilon(1e-12));
  else
    CHECK(loss > -q + config.caps.temporal_weight * temporal);
}

TEST_CASE("TD3 target: termination stops the bootstrap, truncation does not", "[agents][td3]") {
  Td3Config config = Small();
  config.target_noise = 0.0;  // a' = π'(s') exactly
  Td3<double> td3(4, 3, config, 5);
  Rng rng(6);
  TransitionBatch<double> batch = RandomBatch(4, 3, 2, rng);
  batch.next_observation.col(1) = batch.next_observation.col(0);
  batch.terminated << 1.0, 0.0;  // column 0 terminated; column 1 e.g. a time-limit truncation
  const Eigen::VectorXd y = td3.ComputeTargets(batch);
  CHECK(y[0] == batch.reward[0]);
  // The clipped double-Q value at (s', π'(s')), computed here by hand.
  Eigen::MatrixXd input(7, 1);
  input << batch.next_observation.col(1), td3.actor_target().Forward(batch.next_observation.col(1));
  const double q1 = td3.critic_target(0).Forward(input)(0, 0);
  const double q2 = td3.critic_target(1).Forward(input)(0, 0);
  CHECK(y[1] == Approx(batch.reward[1] + 0.95 * std::min(q1, q2)).epsilon(1e-12));
}

TEST_CASE("TD3 target of an n-step transition bootstraps with gamma^n", "[agents][td3]") {
  Td3Config config = Small();
  config.target_noise = 0.0;
  config.gamma = 0.9;
  Td3<double> td3(4, 3, config, 5);
  Rng rng(6);
  TransitionBatch<double> batch = RandomBatch(4, 3, 3, rng);
  for (int k = 1; k < 3; ++k) batch.next_observation.col(k) = batch.next_observation.col(0);
  batch.terminated.setZero();
  batch.horizon << 1, 3, 7;
  const Eigen::VectorXd y = td3.ComputeTargets(batch);
  const Eigen::VectorXd q = (y - batch.reward).array() / Eigen::Array3d(0.9, 0.729, 0.4782969);
  CHECK(q[1] == Approx(q[0]).epsilon(1e-12));
  CHECK(q[2] == Approx(q[0]).epsilon(1e-12));
}

TEST_CASE("TD3 target smoothing noise is clipped and the action stays in bounds", "[agents][td3]") {
  Td3Config config = Small();
  config.target_noise = 10.0;  // huge: every draw hits the clip
  config.target_noise_clip = 0.5;
  config.gamma = 1.0;
  Td3<double> td3(4, 3, config, 7);
  Rng rng(8);
  TransitionBatch<double> batch = RandomBatch(4, 3, 1, rng);
  batch.terminated.setZero();
  // With the noise at ±0.5 and the action clipped to [-1, 1], y can only take the values of
  // the 2³ corner combinations; check that it is one of them.
  const Eigen::VectorXd base = td3.actor_target().Forward(batch.next_observation.col(0));
  const double y = td3.ComputeTargets(batch)[0];
  bool matched = false;
  for (int corner = 0; corner < 8; ++corner) {
    Eigen::MatrixXd input(7, 1);
    input.topRows(4) = batch.next_observation.col(0);
    for (int j = 0; j < 3; ++j)
      input(4 + j, 0) = std::clamp(base[j] + ((corner >> j) & 1 ? 0.5 : -0.5), -1.0, 1.0);
    const double q = std::min(td3.critic_target(0).Forward(input)(0, 0),
                              td3.critic_target(1).Forward(input)(0, 0));
    matched = matched || std::abs(batch.reward[0] + q - y) < 1e-12;
  }
  CHECK(matched);
}

TEST_CASE("TD3 updates the actor and the targets every policy_delay critic updates",
          "[agents][td3]") {
  Td3Config config = Small();
  config.policy_delay = 3;
  Td3<double> td3(4, 3, config, 9);
  Rng rng(10);
  const TransitionBatch<double> batch = RandomBatch(4, 3, 8, rng);
  const Eigen::VectorXd actor0 = td3.actor().parameters();
  const Eigen::VectorXd target0 = td3.critic_target(0).parameters();
  CHECK_FALSE(td3.Update(batch).actor_updated);
  CHECK_FALSE(td3.Update(batch).actor_updated);
  CHECK(td3.actor().parameters() == actor0);
  CHECK(td3.critic_target(0).parameters() == target0);
  const Eigen::VectorXd critic = td3.critic(0).parameters();
  CHECK(td3.Update(batch).actor_updated);
  CHECK(td3.actor().parameters() != actor0);
  // Polyak with τ = 0.1 after the third critic step.
  const Eigen::VectorXd expected = 0.1 * td3.critic(0).parameters() + 0.9 * target0;
  CHECK((td3.critic_target(0).parameters() - expected).cwiseAbs().maxCoeff() < 1e-15);
  CHECK(td3.critic(0).parameters() != critic);
  CHECK(td3.td_errors().size() == 8);
}

// Update on one TD3, and the steps of the TD3 paper's Algorithm 1 one after the other through
// the public pieces on another: at batch 32 Update runs the actor step beside critic 2's work
// (whole passes), at batch 256 it splits the passes by samples; both must be the same bits.
TEST_CASE("TD3's scheduled update is the reference update, bit for bit (paper sizes)",
          "[agents][td3][lanes]") {
  // Both branches of the schedule: the actor step overlapped with critic 2 (batch 32) and
  // split by samples (256), on one and two threads.
  const int batch_size = GENERATE(32, 256);
  const int threads = GENERATE(1, 2);
  Td3Config config;
  config.critic_layer_norm = GENERATE(false, true);  // and with it the CAPS terms
  config.caps.temporal_weight = config.caps.spatial_weight = config.critic_layer_norm ? 0.5 : 0.0;
  Td3<float> scheduled(22, 12, config, 21, threads), reference(22, 12, config, 21, 1);
  Rng rng(22);
  TransitionBatch<float> batch;
  batch.Resize(22, 12, batch_size);
  for (int update = 1; update <= 4; ++update) {
    for (auto* m : {&batch.observation, &batch.action, &batch.next_observation})
      for (float& x : m->reshaped()) x = static_cast<float>(2 * Uniform01(rng) - 1);
    for (Eigen::Index k = 0; k < batch_size; ++k) {
      batch.reward[k] = static_cast<float>(-Uniform01(rng));
      batch.weight[k] = static_cast<float>(0.5 + 0.5 * Uniform01(rng));
      batch.terminated[k] = k % 5 == 0 ? 1.0f : 0.0f;
    }
    batch.horizon.setOnes();
    const Td3UpdateStats a = scheduled.Update(batch);
    const Td3UpdateStats b = reference.ReferenceUpdate(batch);
    REQUIRE(a.actor_updated == (update % config.policy_delay == 0));
    REQUIRE(a.actor_updated == b.actor_updated);
    REQUIRE(a.critic_loss == b.critic_loss);
    REQUIRE(a.actor_loss == b.actor_loss);
    REQUIRE(a.actor_q == b.actor_q);
    REQUIRE((scheduled.td_errors().array() == reference.td_errors().array()).all());
  }
  CheckSameBits(scheduled, reference);
  CHECK(scheduled.critic(1).gradients().norm() == 0.0f);  // the optimizer cleared what it read
}

TEST_CASE("TD3's reference update is Algorithm 1's steps in order", "[agents][td3]") {
  Rng rng(5);
  Td3Config config = Small();
  Td3<double> updated(4, 3, config, 9), stepped(4, 3, config, 9);
  for (int update = 1; update <= 2 * config.policy_delay; ++update) {
    const TransitionBatch<double> batch = RandomBatch(4, 3, 16, rng);
    const Td3UpdateStats stats = updated.ReferenceUpdate(batch);
    const bool actor_update = update % config.policy_delay == 0;
    REQUIRE(stats.actor_updated == actor_update);
    // Targets, both critics' losses and Adam steps (their targets after an actor update) ...
    const double critic_loss = stepped.CriticLoss(batch, stepped.ComputeTargets(batch));
    for (int k = 0; k < 2; ++k) {
      stepped.critic_optimizer(k).Step(stepped.critic(k).parameters(),
                                       stepped.critic(k).gradients());
      if (actor_update)
        PolyakUpdate(stepped.critic(k).parameters(), config.tau,
                     stepped.critic_target(k).parameters());
      stepped.critic(k).ZeroGradients();
    }
    CHECK(stats.critic_loss == critic_loss);
    if (!actor_update) continue;
    // ... then the actor's loss on the updated critic 1, its Adam step and its target.
    stepped.DrawSpatialNoise(16);
    const double actor_loss = stepped.ActorLoss(batch);
    stepped.actor_optimizer().Step(stepped.actor().parameters(), stepped.actor().gradients());
    PolyakUpdate(stepped.actor().parameters(), config.tau, stepped.actor_target().parameters());
    stepped.actor().ZeroGradients();
    CHECK(stats.actor_loss == actor_loss);
  }
  // Adam's fused step with the Polyak average is the two in turn, to the bit.
  CHECK(updated.actor().parameters() == stepped.actor().parameters());
  CHECK(updated.actor_target().parameters() == stepped.actor_target().parameters());
  for (int k = 0; k < 2; ++k) {
    CHECK(updated.critic(k).parameters() == stepped.critic(k).parameters());
    CHECK(updated.critic_target(k).parameters() == stepped.critic_target(k).parameters());
  }
}

TEST_CASE("TD3 update does not allocate after its first call (paper sizes)", "[agents][td3]") {
  Td3Config config;
  config.critic_layer_norm = GENERATE(false, true);  // and with it the CAPS terms
  config.caps.temporal_weight = config.caps.spatial_weight = config.critic_layer_norm ? 0.5 : 0.0;
  Td3<float> td3(14, 12, config, 11);
  ReplayBuffer<float> replay(14, 12, ReplayConfig{}, 12);
  const Eigen::VectorXf obs = Eigen::VectorXf::Constant(14, 0.1f), act = Eigen::VectorXf::Zero(12);
  for (int k = 0; k < 64; ++k) replay.Add(obs, act, -1.0f, obs, k % 7 == 0, false);
  TransitionBatch<float> batch;
  replay.Sample(32, &batch);
  td3.Update(batch);
  td3.Update(batch);
  testing::AllocationCounter counter;
  for (int k = 0; k < 4; ++k) {
    replay.Sample(32, &batch);
    td3.Update(batch);
    replay.UpdatePriorities(batch.indices, td3.td_errors());
    td3.Act(obs);
  }
  CHECK(counter.count() == 0);
}

TEST_CASE("TD3 updates on two threads are the bits of one thread (paper sizes)",
          "[agents][td3][lanes]") {
  const int batch = GENERATE(32, 5);
  Td3Config config;
  config.critic_layer_norm = GENERATE(false, true);  // and with it the CAPS terms
  config.caps.temporal_weight = config.caps.spatial_weight = config.critic_layer_norm ? 0.5 : 0.0;
  // Evicting the lines both lanes read (what the pool measures to be faster on some machines)
  // only moves data between caches and memory.
  const SharedLines shared_lines = GENERATE(SharedLines::kEvict, SharedLines::kKeep);
  Td3<float> one(22, 12, config, 11, 1), two(22, 12, config, 11, 2, shared_lines);
  REQUIRE(two.threads() == 2);
  REQUIRE(two.evicts_shared_lines() == (shared_lines == SharedLines::kEvict));
  ReplayBuffer<float> replay(22, 12, ReplayConfig{}, 12);
  Rng rng(13);
  Eigen::VectorXf obs(22), act(12), next(22);
  for (int k = 0; k < 500; ++k) {
    for (float& x : obs) x = static_cast<float>(2 * Uniform01(rng) - 1);
    for (float& x : act) x = static_cast<float>(2 * Uniform01(rng) - 1);
    for (float& x : next) x = static_cast<float>(2 * Uniform01(rng) - 1);
    replay.Add(obs, act, static_cast<float>(-Uniform01(rng)), next, k % 9 == 0, false);
  }
  TransitionBatch<float> sample;
  for (int k = 0; k < 12; ++k) {
    replay.Sample(batch, &sample);
    const Td3UpdateStats a = one.Update(sample), b = two.Update(sample);
    REQUIRE(a.critic_loss == b.critic_loss);
    REQUIRE(a.actor_loss == b.actor_loss);
    REQUIRE((one.td_errors().array() == two.td_errors().array()).all());
    replay.UpdatePriorities(sample.indices, one.td_errors());
  }
  CheckSameBits(one, two);
  CHECK(one.actor().gradients().norm() == 0.0f);  // the optimizer cleared what it read
}

TEST_CASE("TD3 learns to park a double integrator, which random actions cannot",
          "[agents][td3][learning]") {
  Td3Config config;
  config.actor_hidden = {64, 64};
  config.critic_hidden = {64, 64};
  config.actor_optimizer.learning_rate = 1e-3;
  config.critic_optimizer.learning_rate = 1e-3;
  config.gamma = 0.95;
  config.tau = 0.005;
  config.batch_size = 64;
  Td3<double> td3(4, 2, config, 21);
  ReplayConfig replay_config;
  replay_config.prioritized = false;
  ReplayBuffer<double> replay(4, 2, replay_config, 22);
  NoiseConfig noise_config;
  noise_config.kind = NoiseKind::kGaussian;
  noise_config.sigma = 0.3;
  noise_config.decay = 1.0;
  GaussianNoise noise(2, noise_config);
  Rng rng(23);
  DoubleIntegrator env;
  TransitionBatch<double> batch;
  Eigen::VectorXd eps(2);
  const int episodes = 150, warmup_steps = 1000;
  int steps = 0;
  for (int e = 0; e < episodes; ++e) {
    env.Reset(rng);
    noise.StartEpisode(rng);
    for (int t = 0; t < DoubleIntegrator::kHorizon; ++t) {
      const Eigen::Vector4d s = env.Observe();
      Eigen::Vector2d a;
      if (steps < warmup_steps) {
        a = {2 * Uniform01(rng) - 1, 2 * Uniform01(rng) - 1};
      } else {
        noise.Sample(rng, eps);
        a = (td3.Act(s) + eps).cwiseMax(-1).cwiseMin(1);
      }
      const double r = env.Step(a);
      // The horizon is a time limit: truncated, not terminated, so it still bootstraps.
      replay.Add(s, a, r, env.Observe(), false, env.t == DoubleIntegrator::kHorizon);
      if (++steps >= warmup_steps / 4) {
        replay.Sample(config.batch_size, &batch);
        td3.Update(batch);
      }
    }
  }
  const double learned =
      Evaluate([&](const Eigen::Vector4d& s, Rng&) -> Eigen::Vector2d { return td3.Act(s); });
  const double random = testing::RandomPolicyDistance();
  INFO("final distance: learned " << learned << ", random " << random);
  CHECK(random > 0.5);
  CHECK(learned < 0.1);
}

}  // namespace
}  // namespace serl

namespace serl {

TEST_CASE("actor_zero_last_layer starts the actor at zero actions", "[agents][td3]") {
  Td3Config config;
  config.actor_hidden = {16};
  config.critic_hidden = {16};
  const Eigen::VectorXf state = Eigen::VectorXf::Random(3);
  Td3<float> usual(3, 2, config, 1);
  CHECK(usual.Act(state).cwiseAbs().maxCoeff() > 0.0f);
  config.actor_zero_last_layer = true;
  Td3<float> zero(3, 2, config, 1);
  CHECK(zero.Act(state).cwiseAbs().maxCoeff() == 0.0f);
}

}  // namespace serl
