// episodes.csv: one list of columns gives its header and its rows, and the docs name them all.
#include "serl/training/episode_columns.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

namespace serl {
namespace {

std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

std::string Docs(const char* name) {
  std::ifstream in(std::filesystem::path(SERL_TEST_DATA_DIR).parent_path() / "docs" / name);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

EpisodeRecord Record() {
  EpisodeRecord r;
  r.episode = 12;
  r.env_steps = 3456;
  r.level = 2;
  r.result.goal = {0.5, -1.25, 2.0};
  r.result.distances.initial_linear_m = 1.3462912;
  r.result.label = EpisodeLabel::kSuccess;
  r.result.episode_return = -220.488;
  r.result.steps = 60;
  r.noise_scale = 0.4705866;
  r.learned = {1.429186, -9.58367};
  return r;
}

}  // namespace

TEST_CASE("episodes.csv rows have the header's columns, in its order", "[training]") {
  PlantOptions plant;
  plant.radius_scale = {0.97, 1.0, 1.02, 1.0};
  plant.steer_offset_rad[3] = -0.025;
  plant.pose_noise_m = 0.004;
  for (const bool randomized : {false, true}) {
    INFO("randomized " << randomized);
    EpisodeRecord record = Record();
    if (randomized) {
      record.plant = &plant;
      record.dead_wheel = 2;
    }
    const std::vector<std::string> names = Fields(EpisodesCsvHeader(randomized));
    const std::vector<std::string> values = Fields(EpisodesCsvRow(record));
    REQUIRE(values.size() == names.size());
    CHECK(std::set<std::string>(names.begin(), names.end()).size() == names.size());
    auto value = [&](const std::string& name) {
      for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return values[i];
      FAIL("no column " << name);
      return std::string();
    };
    CHECK(value("episode") == "12");
    CHECK(value("env_steps") == "3456");
    CHECK(value("goal_y") == "-1.25");
    CHECK(value("initial_lin") == "1.346291");  // 7 significant digits
    CHECK(value("label") == "S");
    CHECK(value("learner_statistic") == "-9.58367");
    if (randomized) {
      CHECK(value("fl_radius_scale") == "0.97");
      CHECK(value("rl_radius_scale") == "1.02");
      CHECK(value("rr_steer_offset_rad") == "-0.025");
      CHECK(value("pose_noise_m") == "0.004");
      CHECK(value("dead_motor") == "rl");
    } else {
      CHECK(names.back() == "learner_statistic");
    }
  }
  EpisodeRecord alive = Record();
  PlantOptions nominal;
  alive.plant = &nominal;
  CHECK(Fields(EpisodesCsvRow(alive)).back() == "none");
}

TEST_CASE("docs/commands.md and docs/file-formats.md name every column of episodes.csv",
          "[training]") {
  const std::string docs = Docs("commands.md") + Docs("file-formats.md");
  for (const std::string& name : Fields(EpisodesCsvHeader(true))) {
    // Per-wheel columns are documented once, as <w>_radius_scale.
    const std::string documented =
        name.find('_') == 2 && (name.starts_with("f") || name.starts_with("r"))
            ? "<w>" + name.substr(2)
            : name;
    INFO(name);
    CHECK_THAT(docs, Catch::Contains("`" + documented + "`"));
  }
}

}  // namespace serl
