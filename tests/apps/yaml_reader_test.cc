#include "serl/apps/yaml_reader.h"

#include <catch2/catch.hpp>

#include "serl/apps/config_error.h"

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
                    "c.yaml:3: sub.n: expected an integer, got '2.5'");
  CHECK_THROWS_WITH(sub.Finish(), "c.yaml:4: sub.typo: unknown key");
  CHECK_THROWS_WITH(YamlReader::FromString("- 1\n- 2\n", "list.yaml"),
                    Catch::Contains("list.yaml") && Catch::Contains("mapping"));
}

}  // namespace
}  // namespace serl
