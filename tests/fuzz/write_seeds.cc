// Writes the seed corpus of the fuzz harnesses that data/ has no small file for: a valid
// checkpoint of fuzz_checkpoint's shapes (after a few updates, so that every section holds
// data) and a small policy file (data/policies/ours.policy is 0.6 MB, beyond libFuzzer's input
// sizes). Usage: write_seeds DIR (DIR/checkpoint/seed.ckpt, DIR/policy/seed.policy).
#include <cstdio>
#include <filesystem>

#include "checkpoint_shapes.h"
#include "serl/io/atomic_file.h"

int main(int argc, char** argv) {
  using namespace serl;
  if (argc != 2) {
    std::fprintf(stderr, "usage: write_seeds DIR\n");
    return 2;
  }
  fuzz::CheckpointLearner learner;
  TransitionBatch<float> batch;
  for (int k = 0; k < 40; ++k) {
    const Eigen::Vector4f s = Eigen::Vector4f::Constant(0.1f * static_cast<float>(k % 7) - 0.3f);
    learner.replay.Add(s, Eigen::Vector3f::Constant(0.2f), -1.0f, s, k % 9 == 0, false, 1 + k % 3);
    learner.replay.Sample(8, &batch);
    learner.td3.Update(batch);
  }
  const std::filesystem::path root(argv[1]);
  std::filesystem::create_directories(root / "checkpoint");
  std::filesystem::create_directories(root / "policy");
  WriteFileAtomically((root / "checkpoint" / "seed.ckpt").string(),
                      PackSections("CKPT", learner.Save()));
  WriteFileAtomically((root / "policy" / "seed.policy").string(),
                      PolicyFileBytes(learner.td3.actor(), "serl_policy:\n  preset: \"fuzz\"\n"));
  return 0;
}
