// Analytic controller gain files.
#include "fuzz_support.h"
#include "serl/io/gains_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace serl;
  return fuzz::Expect([&] { LoadGainsFile(fuzz::AsFile(fuzz::Bytes(data, size), "gains.yaml")); });
}
