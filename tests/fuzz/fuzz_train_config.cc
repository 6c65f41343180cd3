// Training configs: applied key by key over the ours preset, then validated whole.
#include "fuzz_support.h"
#include "serl/io/train_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace serl;
  static const TrainConfig ours = LoadPreset("ours");
  return fuzz::Expect([&] {
    TrainConfig config = ours;
    ApplyTrainConfigText(std::string(fuzz::Bytes(data, size)), "config.yaml", &config);
  });
}
