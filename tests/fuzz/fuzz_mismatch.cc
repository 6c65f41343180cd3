// Mismatch (plant) files: how the simulated robot differs from its file.
#include "fuzz_support.h"
#include "serl/io/plant_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace serl;
  return fuzz::Expect(
      [&] { LoadPlantFile(fuzz::AsFile(fuzz::Bytes(data, size), "mismatch.yaml")); });
}
