#include "serl/agents/checkpoint.h"

#include <boost/crc.hpp>
#include <catch2/catch.hpp>
#include <cstring>
#include <limits>

#include "serl/agents/action_noise.h"
#include "serl/agents/binary_format.h"
#include "serl/agents/ppo.h"
#include "serl/agents/replay_buffer.h"
#include "serl/agents/ssrl.h"
#include "serl/agents/td3.h"

namespace serl {
namespace {

Td3Config Small(int hidden = 16) {
  Td3Config c;
  c.actor_hidden = {hidden, 8};
  c.critic_hidden = {hidden, 8};
  return c;
}

// A small learner: agent, replay, noise and the exploration generator.
struct Learner {
  Td3<float> td3;
  ReplayBuffer<float> replay;
  EpisodicNoise noise;
  Rng explore;
  TransitionBatch<float> batch;

  explicit Learner(std::uint64_t seed, int hidden = 16)
      : td3(4, 3, Small(hidden), seed),
        replay(4, 3, ReplayConfig{}, seed + 1),
        noise(3, NoiseConfig{}),
        explore(seed + 2) {}

  // n environment-free "steps": a noisy action on a random state, stored and trained on.
  void Train(int n) {
    Eigen::VectorXd eps(3);
    for (int k = 0; k < n; ++k) {
      if (k % 10 == 0) noise.StartEpisode(explore);
      Eigen::Vector4f s;
      for (float& x : s) x = static_cast<float>(2 * Uniform01(explore) - 1);
      noise.Sample(explore, eps);
      const Eigen::Vector3f a = (td3.Act(s) + eps.cast<float>()).cwiseMax(-1).cwiseMin(1);
      replay.Add(s, a, -s.norm(), (0.9f * s).eval(), k % 13 == 0, false, 1 + k % 3);
      replay.Sample(8, &batch);
      td3.Update(batch);
      replay.UpdatePriorities(batch.indices, td3.td_errors());
    }
  }

  std::string Save() {
    Sections sections;
    SaveSection(td3, &sections);
    SaveSection(replay, &sections);
    SaveSection(noise, &sections);
    SaveRng("explore", explore, &sections);
    return PackSections("CKPT", sections);
  }

  void Load(const std::string& bytes) {
    const Sections sections = UnpackSections(bytes, "CKPT", "test.ckpt");
    RestoreSection(sections, "test.ckpt", &td3);
    RestoreSection(sections, "test.ckpt", &replay);
    RestoreSection(sections, "test.ckpt", &noise);
    RestoreRng(sections, "test.ckpt", "explore", &explore);
  }
};

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "no error";
}

TEST_CASE("A checkpoint restores bit-identical outputs and continues training identically",
          "[agents][checkpoint]") {
  Learner original(1);
  original.Train(60);
  const std::string bytes = original.Save();

  Learner resumed(99);  // other seeds: everything must come from the file
  resumed.Load(bytes);
  const Eigen::Vector4f s(0.1f, -0.2f, 0.3f, 0.4f);
  CHECK(Eigen::VectorXf(resumed.td3.Act(s)) == Eigen::VectorXf(original.td3.Act(s)));

  original.Train(40);
  resumed.Train(40);
  CHECK(resumed.td3.actor().parameters() == original.td3.actor().parameters());
  CHECK(resumed.td3.critic(1).parameters() == original.td3.critic(1).parameters());
  CHECK(resumed.td3.critic_target(0).parameters() == original.td3.critic_target(0).parameters());
  CHECK(resumed.noise.scale() == original.noise.scale());
  CHECK(resumed.replay.size() == original.replay.size());
  CHECK(resumed.Save() == original.Save());
}

TEST_CASE("A replay section from before n-step returns restores with one-step horizons",
          "[agents][checkpoint]") {
  ReplayBuffer<float> replay(2, 1, ReplayConfig{}, 1);
  for (int k = 0; k < 5; ++k)
    replay.Add(Eigen::Vector2f(k, 1), Eigen::Matrix<float, 1, 1>(k), -1.0f,
               Eigen::Vector2f(k + 1, 1), false, false, 3);
  Sections sections;
  SaveSection(replay, &sections);
  // The old layout: everything up to the priorities, without the horizons matrix after them.
  sections["replay"].resize(sections["replay"].size() - (16 + 5));
  ReplayBuffer<float> restored(2, 1, ReplayConfig{}, 2);
  RestoreSection(sections, "old.ckpt", &restored);
  CHECK(restored.size() == 5);
  const auto state = restored.Save();
  CHECK(state.horizons == std::vector<std::uint8_t>(5, 1));
  CHECK(state.observations == replay.Save().observations);
}

TEST_CASE("Truncated and corrupt checkpoints are rejected, never crash", "[agents][checkpoint]") {
  Learner learner(2);
  learner.Train(20);
  const std::string bytes = learner.Save();
  Learner target(3);
  for (std::size_t cut : {std::size_t{0}, std::size_t{3}, std::size_t{15}, std::size_t{100},
                          bytes.size() / 2, bytes.size() - 1}) {
    const std::string e = ErrorOf([&] { target.Load(bytes.substr(0, cut)); });
    INFO("cut at " << cut << ": " << e);
    CHECK_THAT(e, Catch::Contains("test.ckpt") &&
                      (Catch::Contains("truncated") || Catch::Contains("not a serl file")));
  }
  for (std::size_t at : {std::size_t{10}, bytes.size() / 3, bytes.size() - 2}) {
    std::string corrupt = bytes;
    corrupt[at] = static_cast<char>(corrupt[at] ^ 0x5a);
    const std::string e = ErrorOf([&] { target.Load(corrupt); });
    INFO("byte " << at << ": " << e);
    CHECK_THAT(e, Catch::Contains("test.ckpt") && Catch::Contains("corrupt"));
  }
  // The failed loads left the target untouched.
  Learner fresh(3);
  CHECK(target.td3.actor().parameters() == fresh.td3.actor().parameters());
}

TEST_CASE("A checkpoint with a valid CRC but a NaN Adam moment is rejected, the target untouched",
          "[agents][checkpoint]") {
  for (const int optimizer : {0, 1, 2}) {
    Learner learner(6);
    learner.Train(12);
    Adam<float>& adam = optimizer == 0 ? learner.td3.actor_optimizer()
                                       : learner.td3.critic_optimizer(optimizer - 1);
    adam.first_moment()[5] = std::numeric_limits<float>::quiet_NaN();
    const std::string bytes = learner.Save();
    Learner target(7), fresh(7);
    CHECK_THAT(ErrorOf([&] { target.Load(bytes); }),
               Catch::Contains("test.ckpt") && Catch::Contains("non-finite moments"));
    CHECK(target.td3.actor().parameters() == fresh.td3.actor().parameters());
    CHECK(target.td3.actor_optimizer().steps() == 0);
  }
}

TEST_CASE("A noise section with a NaN in its episode state is rejected, the noise untouched",
          "[agents][checkpoint]") {
  EpisodicNoise saved(3, NoiseConfig{}), target(3, NoiseConfig{});
  Rng rng(4);
  saved.StartEpisode(rng);
  Sections sections;
  SaveSection(saved, &sections);
  // The section's last 8 bytes are the last value of ρ.
  std::string& bytes = sections.at(ActionNoise::kSection);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(bytes.data() + bytes.size() - sizeof nan, &nan, sizeof nan);
  const Eigen::VectorXd before = target.rho();
  CHECK_THAT(
      ErrorOf([&] { RestoreSection(sections, "n.ckpt", &target); }),
      Catch::Contains("n.ckpt: section 'noise'") && Catch::Contains("non-finite episode state"));
  CHECK(target.rho() == before);
  CHECK(target.episodes() == 0);
}

TEST_CASE("A policy file whose layer sizes its bytes cannot hold is rejected before allocating",
          "[agents][checkpoint]") {
  ByteWriter actor;
  actor.Put<std::uint32_t>(4);
  for (std::int32_t n : {22, 65536, 65536, 12}) actor.Put<std::int32_t>(n);
  actor.Put<std::uint8_t>(1);
  const std::string bytes =
      PackSections("PLCY", {{"actor", actor.bytes()}, {"provenance", "crafted"}});
  CHECK_THAT(ErrorOf([&] { ParsePolicyFile(bytes, "crafted.policy"); }),
             Catch::Contains("crafted.policy") && Catch::Contains("declares 4297326604") &&
                 Catch::Contains("parameters, but the section holds"));
}

TEST_CASE("A checkpoint of other shapes is rejected naming the network", "[agents][checkpoint]") {
  Learner learner(4, 16);
  const std::string bytes = learner.Save();
  Learner wider(5, 32);
  const std::string e = ErrorOf([&] { wider.Load(bytes); });
  CHECK_THAT(e, Catch::Contains("test.ckpt") && Catch::Contains("actor has layers 4-16-8-3") &&
                    Catch::Contains("4-32-8-3"));
  CHECK_THAT(ErrorOf([&] { UnpackSections(bytes, "PLCY", "x.policy"); }),
             Catch::Contains("x.policy") && Catch::Contains("'CKPT' file"));
  Sections missing = UnpackSections(bytes, "CKPT", "m.ckpt");
  missing.erase("replay");
  CHECK_THAT(ErrorOf([&] { RestoreSection(missing, "m.ckpt", &wider.replay); }),
             Catch::Contains("m.ckpt: has no 'replay' section"));
}

TEST_CASE("A policy file holds the actor and its provenance", "[agents][checkpoint]") {
  Learner learner(6);
  learner.Train(10);
  const std::string bytes = PolicyFileBytes(learner.td3.actor(), "preset: test\nseed: 6\n");
  const Policy policy = ParsePolicyFile(bytes, "p.policy");
  CHECK(policy.provenance == "preset: test\nseed: 6\n");
  const Eigen::Vector4f s(0.5f, 0.1f, -0.3f, 0.0f);
  Mlp<float> actor = policy.actor;
  CHECK(Eigen::VectorXf(actor.Forward(s)) == Eigen::VectorXf(learner.td3.Act(s)));
  CHECK_THAT(ErrorOf([&] { ParsePolicyFile(bytes.substr(0, 40), "p.policy"); }),
             Catch::Contains("p.policy"));
  CHECK_THAT(ErrorOf([&] { ParsePolicyFile("garbage that is not a policy", "g.policy"); }),
             Catch::Contains("g.policy: not a serl file"));
}

}  // namespace
namespace {

// PPO and SSRL agents fed the same environment-free steps; `Step(n)` stops mid-rollout so
// that the checkpoint holds a partial rollout.
struct PolicySearchLearners {
  Ppo<float> ppo;
  Ssrl<float> ssrl;
  Rng rng;

  static PpoConfig PpoSmall() {
    PpoConfig c;
    c.actor_hidden = {8};
    c.value_hidden = {8};
    c.rollout_steps = 32;
    c.minibatch_size = 8;
    return c;
  }
  static SsrlConfig SsrlSmall() {
    SsrlConfig c;
    c.hidden = {8};
    c.buffer_transitions = 40;
    c.batch_size = 16;
    return c;
  }
  explicit PolicySearchLearners(std::uint64_t seed)
      : ppo(4, 3, PpoSmall(), seed), ssrl(4, 3, SsrlSmall(), seed + 1), rng(seed + 2) {}

  void Step(int n) {
    Eigen::VectorXd s(4), a(3), offset = Eigen::VectorXd::Constant(3, 0.1);
    Eigen::MatrixXf episode_s(4, 10), episode_a(3, 10);
    for (int k = 0; k < n; ++k) {
      for (double& x : s) x = 2 * Uniform01(rng) - 1;
      ppo.Explore(s, offset, rng, a);
      ppo.Record(-s.norm(), k % 13 == 12, false, s);
      if (ppo.RolloutFull()) ppo.Update();
      episode_s.col(k % 10) = s.cast<float>();
      episode_a.col(k % 10) = a.cast<float>().cwiseMax(-1).cwiseMin(1);
      if (k % 10 == 9) ssrl.EndEpisode(episode_s, episode_a, -Uniform01(rng));
    }
  }
  std::string Save() {
    Sections sections;
    SaveSection(ppo, &sections);
    SaveSection(ssrl, &sections);
    SaveRng("rng", rng, &sections);
    return PackSections("CKPT", sections);
  }
  void Load(const std::string& bytes) {
    const Sections sections = UnpackSections(bytes, "CKPT", "ps.ckpt");
    RestoreSection(sections, "ps.ckpt", &ppo);
    RestoreSection(sections, "ps.ckpt", &ssrl);
    RestoreRng(sections, "ps.ckpt", "rng", &rng);
  }
};

TEST_CASE("PPO and SSRL checkpoints continue training identically, mid-rollout too",
          "[agents][checkpoint]") {
  PolicySearchLearners original(1);
  original.Step(75);  // 2 updates and 11 steps of the third rollout
  REQUIRE(original.ppo.rollout_size() == 11);
  PolicySearchLearners resumed(50);
  resumed.Load(original.Save());
  original.Step(60);
  resumed.Step(60);
  CHECK(resumed.ppo.actor().parameters() == original.ppo.actor().parameters());
  CHECK(resumed.ppo.value().parameters() == original.ppo.value().parameters());
  CHECK(resumed.ssrl.policy().parameters() == original.ssrl.policy().parameters());
  CHECK(resumed.Save() == original.Save());
}

TEST_CASE("Truncated, corrupt or mismatched PPO and SSRL checkpoints are rejected",
          "[agents][checkpoint]") {
  PolicySearchLearners learners(2);
  learners.Step(45);
  const std::string bytes = learners.Save();
  PolicySearchLearners target(3);
  const std::string before = target.Save();
  for (std::size_t cut : {std::size_t{20}, bytes.size() / 2, bytes.size() - 1}) {
    const std::string e = ErrorOf([&] { target.Load(bytes.substr(0, cut)); });
    INFO("cut at " << cut << ": " << e);
    CHECK_THAT(e, Catch::Contains("ps.ckpt") &&
                      (Catch::Contains("truncated") || Catch::Contains("not a serl file")));
  }
  std::string corrupt = bytes;
  corrupt[bytes.size() / 3] = static_cast<char>(corrupt[bytes.size() / 3] ^ 0x5a);
  CHECK_THAT(ErrorOf([&] { target.Load(corrupt); }), Catch::Contains("corrupt"));
  CHECK(target.Save() == before);  // the failed loads changed nothing
  // Another rollout length: the rollout's shape no longer fits.
  PpoConfig longer = PolicySearchLearners::PpoSmall();
  longer.rollout_steps = 64;
  Ppo<float> other(4, 3, longer, 4);
  const Sections sections = UnpackSections(bytes, "CKPT", "ps.ckpt");
  CHECK_THAT(ErrorOf([&] { RestoreSection(sections, "ps.ckpt", &other); }),
             Catch::Contains("ps.ckpt: section 'ppo'") && Catch::Contains("rollout observations"));
}

}  // namespace

TEST_CASE("a CRC-valid policy file that lies is refused at load, naming what", "[agents]") {
  Mlp<float> actor({14, 8, 12}, OutputActivation::kTanh);
  const std::string good = PolicyFileBytes(actor, "p");
  REQUIRE_NOTHROW(ParsePolicyFile(good, "good.policy"));
  // One finite weight near float32's limit: the layer sums overflow to inf - inf = NaN.
  Mlp<float> huge = actor;
  huge.parameters().setConstant(3e38f);
  huge.parameters()[0] = -3e38f;
  CHECK_THROWS_WITH(ParsePolicyFile(PolicyFileBytes(huge, "p"), "huge.policy"),
                    Catch::Contains("huge.policy") && Catch::Contains("not finite"));
  // A second actor section, an unknown output flag, bytes after the parameters.
  const auto repack = [](const std::map<std::string, std::string>& s) {
    return PackSections("PLCY", s);
  };
  std::map<std::string, std::string> sections = UnpackSections(good, "PLCY", "good");
  std::string flagged = sections["actor"];
  flagged[4 + 3 * 4] = 7;  // layer count, three sizes, then the output flag
  CHECK_THROWS_WITH(ParsePolicyFile(repack({{"actor", flagged}, {"provenance", "p"}}), "f"),
                    Catch::Contains("unknown output activation flag 7"));
  CHECK_THROWS_WITH(
      ParsePolicyFile(repack({{"actor", sections["actor"] + "x"}, {"provenance", "p"}}), "t"),
      Catch::Contains("trailing bytes after the actor"));
  // The same section twice, framed and CRC'd as PackSections does.
  ByteWriter w;
  w.bytes().append("SERLPLCY");
  w.Put<std::uint32_t>(kBinaryFormatVersion);
  w.Put<std::uint32_t>(3);
  for (const auto& [tag, payload] :
       {std::pair<std::string, std::string>{"actor", sections["actor"]},
        {"actor", sections["actor"]},
        {"provenance", "p"}}) {
    w.PutString(tag);
    w.PutString(payload);
  }
  boost::crc_32_type crc;
  crc.process_bytes(w.bytes().data(), w.bytes().size());
  w.Put<std::uint32_t>(crc.checksum());
  CHECK_THROWS_WITH(ParsePolicyFile(w.bytes(), "twice.policy"),
                    Catch::Contains("section 'actor' appears twice"));
}

}  // namespace serl
