// Goal files: every accepted goal is plausible (GoalProblem says nothing).
#include "fuzz_support.h"
#include "serl/io/goal_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace serl;
  return fuzz::Expect([&] {
    for (const Pose2& goal : ParseGoalFile(std::string(fuzz::Bytes(data, size)), "goals.csv")) {
      if (!GoalProblem(goal).empty()) {
        std::fprintf(stderr, "fuzz: accepted an implausible goal: %s\n", GoalProblem(goal).c_str());
        std::abort();
      }
    }
  });
}
