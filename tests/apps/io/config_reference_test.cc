// docs/config-keys.md is generated from the config's visitor and checks: it may not go stale.
#include "serl/io/config_reference.h"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace serl {

TEST_CASE("every config key has one line of meaning, and every meaning a key", "[io]") {
  CHECK(ConfigKeyMeaningsProblem() == "");
}

TEST_CASE("docs/config-keys.md is what the config visitors say", "[io]") {
  const std::string generated = ConfigKeysMarkdown();
  CHECK_THAT(generated, Catch::Contains("| `env.control_dt_s` | 0.05 | a number in [0.001, 1] |"));
  CHECK_THAT(generated, Catch::Contains("| `env.observation` | paper_steer | one of paper, "
                                        "paper_steer |"));
  const std::filesystem::path path =
      std::filesystem::path(SERL_TEST_DATA_DIR).parent_path() / "docs" / "config-keys.md";
  if (std::getenv("SERL_REGENERATE_DOCS") != nullptr) std::ofstream(path) << generated;
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  INFO("stale: rerun this test with SERL_REGENERATE_DOCS=1 to rewrite " << path.string());
  CHECK(text.str() == generated);
}

}  // namespace serl
