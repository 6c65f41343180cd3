#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "serl/agents/adam.h"
#include "serl/agents/binary_format.h"
#include "serl/agents/caps.h"
#include "serl/agents/lane_pool.h"
#include "serl/agents/mlp.h"
#include "serl/agents/random.h"
#include "serl/agents/replay_buffer.h"

namespace serl {

// TD3 (Fujimoto et al. 2018). Defaults: paper Table I where it speaks, the TD3 paper elsewhere.
struct Td3Config {
  std::vector<int> actor_hidden{512, 256};  // paper §IV: two hidden layers, 512 and 256
  std::vector<int> critic_hidden{512, 256};
  AdamConfig actor_optimizer{};   // lr 1e-4 (Table I)
  AdamConfig critic_optimizer{};  // lr 1e-4 (Table I)
  double gamma{0.95};             // Table I
  double tau{0.1};                // Table I: Polyak rate of the targets
  int batch_size{32};             // Table I
  // Critic updates per actor (and target) update. Table I's "actor update rate 125" may mean
  // this (policy_delay = 125) or the period of training in environment steps; the training
  // loop has the other key. TD3's own default is 2.
  int policy_delay{2};
  // n-step returns (Sutton & Barto §7.1): the training loop stores Σ_{k<n} γ^k r_{t+k} with
  // s_{t+n}, and the target bootstraps with γⁿ. 1: TD3's one-step target.
  int n_step{1};
  double target_noise{0.2};       // σ of target policy smoothing (TD3 paper)
  double target_noise_clip{0.5};  // its clip (TD3 paper)
  // Layer normalization in the critics' hidden layers (as DroQ, Hiraoka et al. 2021): what keeps
  // a critic stable when it is updated several times per environment step.
  bool critic_layer_norm{false};
  // The actor's last layer starts at zero, so that its first actions are 0: for residual RL,
  // where 0 means "exactly the base controller" (Johannink et al. 2019).
  bool actor_zero_last_layer{false};
  // CAPS in the actor loss, s' the replay's next observation. Off: the paper's actor loss.
  CapsConfig caps{};

  bool Validate(std::string* error) const;
};

// Where an update's time goes, for the training benchmark: a phase ends at each Lap.
class UpdatePhases {
 public:
  virtual ~UpdatePhases() = default;
  enum Phase { kCritic, kActor, kOptimizer };
  virtual void Lap(Phase phase) = 0;
};

struct Td3UpdateStats {
  double critic_loss{0.0};
  double actor_loss{0.0};  // of the last actor update
  double actor_q{0.0};     // its mean Q1(s, π(s))
  bool actor_updated{false};
};

// Twin critics, clipped double-Q target, target policy smoothing, delayed actor and target
// updates, importance weights in the critic loss, TD errors handed back for priorities.
// Actions are in [-1, 1] (tanh actor). Update() allocates nothing after its first call.
//
// Every step of an update runs as the two lanes of a LanePool (the twin critics side by side;
// a pass of the actor, the target actor or critic 1 alone on each half of the batch's samples,
// or at small batches the actor step's passes whole beside critic 2's work; the optimizers'
// vectors in two halves), on `threads` threads. The result does not depend on `threads`, and
// is bit for bit the one-thread, whole-batch computation.
template <typename S>
class Td3 {
 public:
  using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;

  // shared_lines: see LanePool (tests and benchmarks may choose; training lets the pool measure,
  // at the start and every kSharedLinesRemeasure updates).
  Td3(int obs_dim, int act_dim, const Td3Config& config, std::uint64_t seed, int threads = 1,
      SharedLines shared_lines = SharedLines::kMeasure);

  // The actor's deterministic action for a batch of observations (obs_dim × B).
  template <typename Derived>
  typename Mlp<S>::Columns Act(const Eigen::MatrixBase<Derived>& observations) {
    return actor_.Forward(observations);
  }

  // One TD3 step on `batch`, Algorithm 1 of the TD3 paper in its order (td3.cc): what an
  // update computes, written to be read.
  Td3UpdateStats ReferenceUpdate(const TransitionBatch<S>& batch);
  // The same step, bit for bit, scheduled on the two lanes (td3_schedule.cc): what training
  // runs. `phases`, if given, hears where each phase ends.
  Td3UpdateStats Update(const TransitionBatch<S>& batch, UpdatePhases* phases = nullptr);
  // |δ| of the last Update's batch, mean over the twin critics: the new priorities.
  const Vector& td_errors() const { return td_errors_; }

  // The pieces of Update, public so that tests can check them against finite differences.
  // y = r + γⁿ (1 − terminated) min_k Q'_k(s', clip(π'(s') + clip(ε, −c, c), −1, 1)), n the
  // column's horizon.
  const Vector& ComputeTargets(const TransitionBatch<S>& batch);
  // L = (1/B) Σ_i w_i [(Q1_i − y_i)² + (Q2_i − y_i)²]; adds dL/dθ to both critics'
  // gradients (zero after every Update).
  double CriticLoss(const TransitionBatch<S>& batch, const Vector& targets);
  // L = −(1/B) Σ_i Q1(s_i, π(s_i)) + λ_T (1/B) Σ_i ‖π(s_i) − π(s'_i)‖²
  //     + λ_S (1/B) Σ_i ‖π(s_i) − π(s_i + ε_i)‖²   (CAPS terms when their weights are set; ε the
  // last DrawSpatialNoise's); adds dL/dθ to the actor's gradients (zero after every Update);
  // the critics' stay as they are. The actor runs once on [s, s', s + ε] side by side.
  double ActorLoss(const TransitionBatch<S>& batch);
  // ε ~ N(0, σ_s²) for each observation value of a batch of `batch`, for the next ActorLoss.
  void DrawSpatialNoise(Eigen::Index batch);
  // Mean Q1(s, π(s)) of the last ActorLoss.
  double last_actor_q() const { return last_actor_q_; }

  const Td3Config& config() const { return config_; }
  int obs_dim() const { return obs_dim_; }
  int act_dim() const { return act_dim_; }
  int threads() const { return lanes_->threads(); }
  bool evicts_shared_lines() const { return lanes_->evicts_shared_lines(); }
  std::int64_t updates() const { return updates_; }

  Mlp<S>& actor() { return actor_; }
  Mlp<S>& actor_target() { return actor_target_; }
  Mlp<S>& critic(int k) { return k == 0 ? critic1_ : critic2_; }
  Mlp<S>& critic_target(int k) { return k == 0 ? critic1_target_ : critic2_target_; }
  Adam<S>& actor_optimizer() { return actor_adam_; }
  Adam<S>& critic_optimizer(int k) { return k == 0 ? critic1_adam_ : critic2_adam_; }

  // Its checkpoint section (checkpoint.h): the update count, the target-noise generator, the
  // networks (each online one, then its target) and the optimizers.
  static constexpr char kSection[] = "td3";
  void SaveTo(ByteWriter* w) const;
  void RestoreFrom(ByteReader* r);

 private:
  // Runs piece(samples) on each lane's samples of `net`'s current batch, both lanes at once;
  // a pass of fewer multiply-adds than kLaneMacs, or any pass on one thread, runs whole on the
  // caller: starting vector work on the other core costs a few microseconds (measured on AMD
  // EPYC: a 512×22 product at batch 32 took 8 µs on one core, 12 µs split over two), and two
  // lanes in turn would pack each weight matrix twice.
  static constexpr double kLaneMacs = 1e6;
  // Updates between two of the pool's looks at whether evicting shared lines pays (each under a
  // millisecond, ~1 s of updates apart at batch 32).
  static constexpr std::int64_t kSharedLinesRemeasure = 2000;
  bool SplitsSamples(const Mlp<S>& net) const {
    return lanes_->threads() > 1 &&
           net.MultiplyAddsPerSample() * static_cast<double>(net.batch()) >= kLaneMacs;
  }
  // Whether RunOnSamples gives the lanes the same samples of both networks' current batches.
  bool SplitsAlike(const Mlp<S>& a, const Mlp<S>& b) const {
    if (SplitsSamples(a) != SplitsSamples(b)) return false;
    return !SplitsSamples(a) || a.LaneSamples(0).end == b.LaneSamples(0).end;
  }
  template <typename Piece>
  void RunOnSamples(const Mlp<S>& net, Piece&& piece) {
    if (SplitsSamples(net)) {
      lanes_->Run([&](int lane) { piece(net.LaneSamples(lane)); });
    } else {
      piece(net.LaneSamples(Mlp<S>::kAllSamples));
    }
  }

  // Actor updates at batches whose actor pass is under kOverlapMacs multiply-adds run the
  // actor step's passes whole, beside critic 2's work (Update); larger ones split each pass by
  // samples (ActorLoss). Measured on AMD EPYC (2 cores, paper sizes): the overlap is faster at
  // batch 32 and 64, even at 128, 3% slower at 256.
  static constexpr double kOverlapMacs = 1.5e7;
  bool OverlapsActorStep(Eigen::Index batch) const {
    return actor_.MultiplyAddsPerSample() * static_cast<double>(batch) < kOverlapMacs;
  }

  // The pieces of CriticLoss: [s; a] into the critics' input; critic k's loss, its backward
  // pass into its gradients and half its |δ| (lane k); the sum of both lanes' losses.
  void SetCriticInputs(const TransitionBatch<S>& batch);
  // Without `with_weight_gradients` the backward pass stops at the δ of critic k's layers
  // (AccumulateParameterGradients adds the rest).
  void CriticLossLane(int k, const TransitionBatch<S>& batch, const Vector& targets,
                      bool with_weight_gradients);
  double FinishCriticLoss(Eigen::Index batch);
  // Critic k's Adam step, with its target's Polyak averaging when `with_targets`.
  void StepCritic(int k, bool with_targets);
  // The pieces of ActorLoss: the actor's input (and CAPS's) and critic 1's batch; critic 1's
  // input [s; π(s)] and dQ1/da for `samples`; dL/dπ (dQ1/da, or the CAPS terms') into the
  // actor's output δ, and with it the actor's backward pass, for `samples`; the CAPS terms'
  // value (0 without them); mean Q1 (last_actor_q); the actor's parameter gradients and
  // −mean Q1.
  void PrepareActorLoss(const TransitionBatch<S>& batch);
  void CriticInputGradient(const TransitionBatch<S>& batch, LaneRange samples);
  void SetActorOutputGradient(LaneRange samples);
  void BackpropagateActor(LaneRange samples);
  double CapsLoss();
  double MeanActorQ();
  double FinishActorLoss();

  // Lane `lane`'s part (as the optimizer splits it) of `net`'s parameters out of the caches,
  // when both lanes have read them in its last pass (split by samples) and the pool finds that
  // faster than letting a lane write them shared.
  void EvictShared(const Mlp<S>& net, int lane);

  Td3Config config_;
  int obs_dim_;
  int act_dim_;
  Rng rng_;  // target policy smoothing noise
  Mlp<S> actor_, actor_target_, critic1_, critic2_, critic1_target_, critic2_target_;
  Adam<S> actor_adam_, critic1_adam_, critic2_adam_;
  std::int64_t updates_{0};
  std::unique_ptr<LanePool> lanes_;
  // Workspaces.
  Matrix critic_input_;  // [s; a], (obs + act) × B
  Matrix next_action_;
  Eigen::Matrix<double, 2, Eigen::Dynamic> smoothing_uniforms_;  // per action entry of a batch
  Vector targets_;
  Vector discounts_;  // γⁿ per column
  std::array<S, ReplayBuffer<S>::kMaxHorizon + 1> gamma_powers_{};
  Vector td_errors_;
  std::array<Matrix, 2> grad_q_;   // 1 × B per critic
  std::array<Vector, 2> half_td_;  // |δ_k| / 2 per critic
  std::array<double, 2> critic_loss_{};
  Matrix actor_grad_q_;  // 1 × B
  CapsTerms<S> caps_;
  double last_actor_q_{0.0};
};

extern template class Td3<float>;
extern template class Td3<double>;

}  // namespace serl
