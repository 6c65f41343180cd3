// The fuzz harnesses without libFuzzer (any compiler): every file of the corpus directories
// given, then N mutants of them, through LLVMFuzzerTestOneInput. The mutations are libFuzzer's
// simplest (bit flips, byte and range erasures, insertions, truncations, splices of two inputs)
// and a dictionary of values that broke serl before (1e308, -1, nan, inf, 2^31-1, duplicated
// keys, "../"), drawn from a fixed seed: a CTest run is bounded and repeatable. For campaigns
// build with the fuzz preset, which links libFuzzer, ASan and UBSan instead.
// Usage: HARNESS [-runs=N] [-seed=S] DIR...
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "serl/io/atomic_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

const char* const kDictionary[] = {
    "1e308", "-1e308", "1e-300", "-1",         "0",
    "nan",   "inf",    "-inf",   "2147483647", "18446744073709551615",
    "1e300", "\n",     ":",      ",",          "[",
    "]",     "{",      "}",      "- ",         "../",
    "/",     "\"",     "#",      "  ",         "\r\n",
    "\t",    "0x7f",   "true",   "~",          "&a",
    "*a"};

std::string Mutant(const std::vector<std::string>& inputs, std::mt19937_64& rng) {
  auto pick = [&rng](std::size_t n) { return static_cast<std::size_t>(rng() % (n ? n : 1)); };
  std::string s = inputs[pick(inputs.size())];
  const int edits = 1 + static_cast<int>(pick(4));
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = pick(s.size() + 1);
    switch (pick(7)) {
      case 0:
        if (!s.empty()) s[pick(s.size())] ^= static_cast<char>(1u << pick(8));
        break;
      case 1:
        if (!s.empty()) s.erase(pick(s.size()), 1 + pick(16));
        break;
      case 2:
        s.insert(at, kDictionary[pick(std::size(kDictionary))]);
        break;
      case 3:
        s.resize(pick(s.size() + 1));
        break;
      case 4: {  // a line of the input again (duplicate keys, sections and rows)
        const std::size_t begin = s.rfind('\n', at == 0 ? 0 : at - 1);
        const std::size_t line = begin == std::string::npos ? 0 : begin + 1;
        const std::size_t end = s.find('\n', line);
        if (end != std::string::npos) s.insert(line, s.substr(line, end - line + 1));
        break;
      }
      case 5: {  // a splice of another input's tail
        const std::string& other = inputs[pick(inputs.size())];
        s = s.substr(0, at) + other.substr(pick(other.size() + 1));
        break;
      }
      default:
        if (!s.empty()) s[pick(s.size())] = static_cast<char>(rng());
        break;
    }
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  long runs = 1000;
  std::uint64_t seed = 1;
  std::vector<std::string> inputs;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg.rfind("-runs=", 0) == 0) {
      runs = std::atol(arg.c_str() + 6);
    } else if (arg.rfind("-seed=", 0) == 0) {
      seed = std::strtoull(arg.c_str() + 6, nullptr, 10);
    } else {
      for (const auto& entry : std::filesystem::directory_iterator(arg))
        if (entry.is_regular_file()) inputs.push_back(serl::ReadFile(entry.path().string()));
    }
  }
  if (inputs.empty()) {
    std::fprintf(stderr, "replay_driver: no corpus files\n");
    return 2;
  }
  auto run = [](const std::string& s) {
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
  };
  for (const std::string& input : inputs) run(input);
  std::mt19937_64 rng(seed);
  for (long k = 0; k < runs; ++k) run(Mutant(inputs, rng));
  std::printf("%zu corpus inputs and %ld mutants, no finding\n", inputs.size(), runs);
  return 0;
}
