// Sweep files: groups, presets, seeds and the run directories they name (never outside --out).
#include "fuzz_support.h"
#include "serl/experiments/sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace serl;
  return fuzz::Expect([&] {
    const std::filesystem::path out = "/nonexistent/serl_fuzz_sweep_out";
    for (const SweepRun& run :
         LoadSweepFile(fuzz::AsFile(fuzz::Bytes(data, size), "sweep.yaml"), out)) {
      const std::string dir = run.dir.lexically_normal().string();
      if (dir.rfind(out.string() + "/", 0) != 0) {
        std::fprintf(stderr, "fuzz: run directory %s outside --out\n", dir.c_str());
        std::abort();
      }
    }
  });
}
