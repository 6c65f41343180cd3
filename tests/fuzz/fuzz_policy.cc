// Policy files: an accepted policy's actor gives finite actions.
#include "fuzz_support.h"
#include "serl/agents/checkpoint.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace serl;
  return fuzz::Expect([&] {
    Policy policy = ParsePolicyFile(fuzz::Bytes(data, size), "fuzz.policy");
    const Eigen::VectorXf zero = Eigen::VectorXf::Zero(policy.actor.inputs());
    if (!Eigen::MatrixXf(policy.actor.Forward(zero)).allFinite()) std::abort();
  });
}
