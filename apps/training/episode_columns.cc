#include "serl/training/episode_columns.h"

#include <functional>
#include <iomanip>
#include <sstream>
#include <string_view>
#include <vector>

#include "serl/kinematics/wheel.h"

namespace serl {
namespace {

using ColumnWriter = std::function<void(std::ostream&, const EpisodeRecord&)>;

struct Column {
  std::string name;
  ColumnWriter write;
};

std::vector<Column> EpisodeColumns() {
  return {
      {"episode", [](std::ostream& o, const EpisodeRecord& r) { o << r.episode; }},
      {"env_steps", [](std::ostream& o, const EpisodeRecord& r) { o << r.env_steps; }},
      {"level", [](std::ostream& o, const EpisodeRecord& r) { o << r.level; }},
      {"goal_x", [](std::ostream& o, const EpisodeRecord& r) { o << r.result.goal.x_m; }},
      {"goal_y", [](std::ostream& o, const EpisodeRecord& r) { o << r.result.goal.y_m; }},
      {"goal_theta", [](std::ostream& o, const EpisodeRecord& r) { o << r.result.goal.theta_rad; }},
      {"initial_lin",
       [](std::ostream& o, const EpisodeRecord& r) { o << r.result.distances.initial_linear_m; }},
      {"initial_ang", [](std::ostream& o,
                         const EpisodeRecord& r) { o << r.result.distances.initial_angular_rad; }},
      {"final_lin",
       [](std::ostream& o, const EpisodeRecord& r) { o << r.result.distances.final_linear_m; }},
      {"final_ang",
       [](std::ostream& o, const EpisodeRecord& r) { o << r.result.distances.final_angular_rad; }},
      {"label", [](std::ostream& o, const EpisodeRecord& r) { o << ToString(r.result.label); }},
      {"return", [](std::ostream& o, const EpisodeRecord& r) { o << r.result.episode_return; }},
      {"steps", [](std::ostream& o, const EpisodeRecord& r) { o << r.result.steps; }},
      {"truncation",
       [](std::ostream& o, const EpisodeRecord& r) { o << ToString(r.result.truncation); }},
      {"noise_scale", [](std::ostream& o, const EpisodeRecord& r) { o << r.noise_scale; }},
      {"learner_loss", [](std::ostream& o, const EpisodeRecord& r) { o << r.learned.loss; }},
      {"learner_statistic",
       [](std::ostream& o, const EpisodeRecord& r) { o << r.learned.statistic; }},
  };
}

// What a randomized episode drew (docs/file-formats.md "Domain randomization").
std::vector<Column> PlantColumns() {
  std::vector<Column> columns;
  for (std::size_t i = 0; i < kNumWheels; ++i)
    columns.push_back(
        {std::string(kWheelNames[i]) + "_radius_scale",
         [i](std::ostream& o, const EpisodeRecord& r) { o << r.plant->radius_scale[i]; }});
  for (std::size_t i = 0; i < kNumWheels; ++i)
    columns.push_back(
        {std::string(kWheelNames[i]) + "_steer_offset_rad",
         [i](std::ostream& o, const EpisodeRecord& r) { o << r.plant->steer_offset_rad[i]; }});
  const std::pair<const char*, double PlantOptions::*> scalars[] = {
      {"friction_scale", &PlantOptions::friction_scale},
      {"pose_noise_m", &PlantOptions::pose_noise_m},
      {"pose_noise_rad", &PlantOptions::pose_noise_rad},
      {"steer_noise_rad", &PlantOptions::steer_noise_rad},
      {"spin_noise_radps", &PlantOptions::spin_noise_radps}};
  for (const auto& [name, field] : scalars)
    columns.push_back(
        {name, [field](std::ostream& o, const EpisodeRecord& r) { o << r.plant->*field; }});
  columns.push_back({"dead_motor", [](std::ostream& o, const EpisodeRecord& r) {
                       if (r.dead_wheel < 0)
                         o << "none";
                       else
                         o << kWheelNames[static_cast<std::size_t>(r.dead_wheel)];
                     }});
  return columns;
}

const std::vector<Column>& Columns(bool randomized) {
  static const std::vector<Column> plain = EpisodeColumns();
  static const std::vector<Column> with_plant = [] {
    std::vector<Column> all = EpisodeColumns();
    for (Column& c : PlantColumns()) all.push_back(std::move(c));
    return all;
  }();
  return randomized ? with_plant : plain;
}

}  // namespace

std::string EpisodesCsvHeader(bool randomized) {
  std::string header;
  for (const Column& c : Columns(randomized))
    header.append(header.empty() ? "" : ",").append(c.name);
  return header;
}

std::string EpisodesCsvRow(const EpisodeRecord& record) {
  std::ostringstream row;
  row << std::setprecision(7);
  bool first = true;
  for (const Column& c : Columns(record.plant != nullptr)) {
    if (!first) row << ',';
    first = false;
    c.write(row, record);
  }
  return row.str();
}

}  // namespace serl
