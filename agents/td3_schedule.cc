// TD3's update scheduled on the two lanes of a LanePool: the arithmetic of ReferenceUpdate
// (td3.cc), bit for bit (tests/agents/td3_test.cc), with the passes placed for speed.
#include "serl/agents/td3.h"

namespace serl {

template <typename S>
Td3UpdateStats Td3<S>::Update(const TransitionBatch<S>& batch, UpdatePhases* phases) {
  auto lap = [phases](UpdatePhases::Phase phase) {
    if (phases) phases->Lap(phase);
  };
  Td3UpdateStats stats;
  // The VM's cores may have moved since the pool last looked (LanePool, SharedLines).
  if (updates_ > 0 && updates_ % kSharedLinesRemeasure == 0) lanes_->MeasureSharedLines();
  ComputeTargets(batch);
  ++updates_;
  const bool actor_update = updates_ % config_.policy_delay == 0;
  if (actor_update && OverlapsActorStep(batch.size())) {
    // The actor step's passes run whole, beside critic 2's work: π(s) and critic 2's loss on
    // lane 1 while lane 0 updates critic 1 (the actor loss reads the updated critic), then
    // critic 1 on [s; π(s)] back to dQ1/da on lane 0 while lane 1 finishes critic 2. At small
    // batches a pass split by samples scales poorly (each lane packs every weight matrix), and here
    // critic 1 is read on its own lane only, so its next Adam step does not wait for the other
    // core's copies. Phases: critic 1's Adam step and π(s) count as kCritic, critic 2's weight
    // gradients and Adam step as kActor.
    DrawSpatialNoise(batch.size());
    SetCriticInputs(batch);
    PrepareActorLoss(batch);
    lanes_->Run([&](int lane) {
      if (lane == 0) {
        CriticLossLane(0, batch, targets_, /*with_weight_gradients=*/true);
        StepCritic(0, true);
      } else {
        actor_.ForwardSamples(actor_.LaneSamples(Mlp<S>::kAllSamples));
        CriticLossLane(1, batch, targets_, /*with_weight_gradients=*/false);
      }
    });
    stats.critic_loss = FinishCriticLoss(batch.size());
    lap(UpdatePhases::kCritic);
    lanes_->Run([&](int lane) {
      if (lane == 0) {
        CriticInputGradient(batch, critic1_.LaneSamples(Mlp<S>::kAllSamples));
      } else {
        critic2_.AccumulateParameterGradients(Mlp<S>::kAllSamples);
        StepCritic(1, true);
      }
    });
    // dL/dθ_π with whole products too: the δ of the actor's first hidden layer on one lane
    // beside the upper layers' weight gradients on the other.
    const double caps_loss = CapsLoss();
    SetActorOutputGradient(actor_.LaneSamples(Mlp<S>::kAllSamples));
    actor_.BackpropagateUpper();
    lanes_->Run([&](int lane) { actor_.BackpropagateLowerLane(lane); });
    stats.actor_loss = caps_loss - MeanActorQ();
  } else {
    stats.critic_loss = CriticLoss(batch, targets_);
    lap(UpdatePhases::kCritic);
    // The critics' targets follow after an actor update (Algorithm 1); the actor loss reads the
    // online critics only, so the averaging is done here, in the same pass as the Adam step.
    lanes_->Run([&](int k) { StepCritic(k, actor_update); });
    lap(UpdatePhases::kOptimizer);
    if (!actor_update) return stats;
    DrawSpatialNoise(batch.size());
    stats.actor_loss = ActorLoss(batch);
  }
  stats.actor_q = last_actor_q_;
  lap(UpdatePhases::kActor);
  actor_adam_.BeginStep();
  const PolyakTarget<S> target{&actor_target_.parameters(), config_.tau};
  lanes_->Run([&](int lane) {
    // Both lanes have read the actor in this step and its target in the last targets.
    EvictShared(actor_, lane);
    EvictShared(actor_target_, lane);
    actor_adam_.StepLane(actor_.parameters(), actor_.mutable_gradients(), lane, &target);
  });
  lap(UpdatePhases::kOptimizer);
  stats.actor_updated = true;
  return stats;
}

template Td3UpdateStats Td3<float>::Update(const TransitionBatch<float>&, UpdatePhases*);
template Td3UpdateStats Td3<double>::Update(const TransitionBatch<double>&, UpdatePhases*);

}  // namespace serl
