// Checkpoints: the sections of a TD3 learner (agent, replay, noise, generator) restored into
// one of fixed shapes; an accepted one must hold finite parameters.
#include "checkpoint_shapes.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace serl;
  return fuzz::Expect([&] {
    fuzz::CheckpointLearner learner;
    learner.Restore(UnpackSections(fuzz::Bytes(data, size), "CKPT", "fuzz.ckpt"), "fuzz.ckpt");
    if (!learner.td3.actor().parameters().allFinite()) std::abort();
  });
}
