#include "serl/io/yaml_reader.h"

#include <catch2/catch.hpp>

#include "serl/io/config_error.h"
#include "serl/io/train_config.h"

namespace serl {
namespace {

using Presence = YamlReader::Presence;

TEST_CASE("YamlReader keeps defaults for absent optional keys", "[apps][config]") {
  YamlReader yaml = YamlReader::FromString("a: 2.5\nflag: true\nsub:\n  n: 3\n", "c.yaml");
  double a = 0, b = 7;
  bool flag = false;
  int n = 0;
  yaml.Read("a", &a, Presence::kOptional);
  yaml.Read("b", &b, Presence::kOptional);
  yaml.Read("flag", &flag, Presence::kRequired);
  YamlReader sub = yaml.Map("sub");
  sub.Read("n", &n, Presence::kRequired);
  sub.Finish();
  yaml.Finish();
  CHECK(a == 2.5);
  CHECK(b == 7);
  CHECK(flag);
  CHECK(n == 3);
}

TEST_CASE("YamlReader rejects wrong types and leftovers with file, line and key",
          "[apps][config]") {
  YamlReader yaml = YamlReader::FromString("a: 1\nsub:\n  n: 2.5\n  typo: 1\n", "c.yaml");
  double a = 0;
  yaml.Read("a", &a, Presence::kRequired);
  YamlReader sub = yaml.Map("sub");
  int n = 0;
  CHECK_THROWS_WITH(sub.Read("n", &n, Presence::kRequired),
                    "c.yaml:3: sub.n: expected an integer in [-2147483648, 2147483647], got '2.5'");
  CHECK_THROWS_WITH(sub.Finish(), "c.yaml:4: sub.typo: unknown key");
  CHECK_THROWS_WITH(YamlReader::FromString("- 1\n- 2\n", "list.yaml"),
                    Catch::Contains("list.yaml") && Catch::Contains("mapping"));
}

TEST_CASE("YamlReader rejects a key or a section given twice, naming the repetition",
          "[apps][config]") {
  CHECK_THROWS_WITH(YamlReader::FromString("a: 1\nb: 2\na: 3\n", "c.yaml"),
                    "c.yaml:3: a: appears twice in the same mapping");
  CHECK_THROWS_WITH(YamlReader::FromString(
                        "td3:\n  gamma: 0.9\nnoise:\n  sigma: 1\ntd3:\n  tau: 0.5\n", "c.yaml"),
                    "c.yaml:5: td3: appears twice in the same mapping");
  CHECK_THROWS_WITH(YamlReader::FromString("sub:\n  n: 1\n  n: 2\n", "c.yaml"),
                    "c.yaml:3: sub.n: appears twice in the same mapping");
  CHECK_NOTHROW(YamlReader::FromString("a: {n: 1}\nb: {n: 1}\n", "c.yaml"));  // other maps
}

TEST_CASE("YamlReader refuses keys that are not names (found by fuzz_train_config)",
          "[apps][config]") {
  CHECK_THROWS_WITH(YamlReader::FromString("a: 1\n? [x, y]\n: 2\n", "c.yaml"),
                    "c.yaml:2: a key must be a plain name, not a list");
  CHECK_THROWS_WITH(YamlReader::FromString("td3:\n  ? {a: 1}\n  : 2\n", "c.yaml"),
                    "c.yaml:2: td3: a key must be a plain name, not a mapping");
  TrainConfig config;
  CHECK_THROWS_AS(ApplyTrainConfigText("td3:\n  actor_lr: 0.1\n? critic_lr\n", "c.yaml", &config),
                  ConfigError);
}

TEST_CASE("YamlReader says what a wrong value was: empty, a mapping, a list, or cut short",
          "[apps][config]") {
  YamlReader yaml = YamlReader::FromString(
      "empty:\nmap: {x: 1}\nlist: [1, 2]\nlong: " + std::string(5000, '7') + "x\n", "c.yaml");
  double value = 0;
  CHECK_THROWS_WITH(yaml.Read("empty", &value, Presence::kRequired),
                    "c.yaml:1: empty: expected a number, got an empty value");
  CHECK_THROWS_WITH(yaml.Read("map", &value, Presence::kRequired),
                    "c.yaml:2: map: expected a number, got a mapping");
  CHECK_THROWS_WITH(yaml.Read("list", &value, Presence::kRequired),
                    "c.yaml:3: list: expected a number, got a list");
  try {
    yaml.Read("long", &value, Presence::kRequired);
    FAIL("no error");
  } catch (const ConfigError& e) {
    CHECK(std::string(e.what()).size() < 200);
    CHECK_THAT(e.what(), Catch::EndsWith("...'"));
  }
}

}  // namespace

TEST_CASE("YAML nested deeper than any serl file is refused naming file, line and limit", "[io]") {
  const std::string flow = "a: 1\nb: " + std::string(3000, '[') + std::string(3000, ']') + "\n";
  CHECK_THROWS_WITH(YamlReader::FromString(flow, "deep.yaml"),
                    Catch::Contains("deep.yaml:2: nested more than 64 levels deep"));
  std::string block;
  for (int k = 0; k < 100; ++k) block += std::string(2 * k, ' ') + "k" + std::to_string(k) + ":\n";
  CHECK_THROWS_WITH(YamlReader::FromString(block, "block.yaml"),
                    Catch::Contains("block.yaml:65: nested more than 64"));
  std::string dashes = "a:\n  ";
  for (int k = 0; k < 70; ++k) dashes += "- ";
  CHECK_THROWS_WITH(YamlReader::FromString(dashes + "1\n", "dashes.yaml"),
                    Catch::Contains("dashes.yaml:2: nested more than 64"));
  // The deepest shipped files pass (a config nests three levels).
  CHECK_NOTHROW(YamlReader::FromString("env:\n  ideal:\n    slow_down_distance_m: 0.2\n", "ok"));
  CHECK_NOTHROW(YamlReader::FromString("a: [[1, 2], {b: '[[[['}]  # [[[[\n", "quoted"));
}

}  // namespace serl
