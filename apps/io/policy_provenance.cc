#include "serl/io/policy_provenance.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "serl/io/atomic_file.h"
#include "serl/io/yaml_reader.h"

namespace serl {
namespace {

constexpr char kFactsKey[] = "serl_policy:";
constexpr char kConfigKey[] = "config:";

// Every line of `text` with its dotted key path ("env.ideal.slow_down_distance_m"), read from
// the two-space indentation TrainConfigText writes.
std::vector<std::pair<std::string, std::string>> KeyedLines(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::vector<std::string> path;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const std::size_t indent = line.find_first_not_of(' ');
    const std::size_t colon = line.find(':');
    if (indent == std::string::npos || colon == std::string::npos) continue;
    path.resize(indent / 2);
    path.push_back(line.substr(indent, colon - indent));
    std::string key;
    for (const std::string& part : path) key += (key.empty() ? "" : ".") + part;
    out.emplace_back(key, line.substr(indent));
  }
  return out;
}

// The keyed lines of `after`'s config text that differ from `before`'s (sections left out).
std::vector<std::pair<std::string, std::string>> ChangedLines(const TrainConfig& before,
                                                              const TrainConfig& after) {
  std::map<std::string, std::string> old_lines;
  for (auto& [key, line] : KeyedLines(TrainConfigText(before))) old_lines[key] = std::move(line);
  std::vector<std::pair<std::string, std::string>> changed;
  for (auto& [key, line] : KeyedLines(TrainConfigText(after)))
    if (line.back() != ':' && old_lines[key] != line) changed.emplace_back(key, std::move(line));
  return changed;
}

}  // namespace

std::string PolicyProvenanceText(const ProvenanceFacts& facts, const TrainConfig& config) {
  TrainConfig determining = config;
  determining.training.threads = TrainingLoopConfig{}.threads;
  std::ostringstream out;
  out << kFactsKey << "\n";
  for (const auto& [key, value] : facts) out << "  " << key << ": " << value << "\n";
  out << kConfigKey << "\n";
  std::istringstream config_lines(TrainConfigText(determining));
  for (std::string line; std::getline(config_lines, line);) out << "  " << line << "\n";
  return out.str();
}

ProvenanceFacts PolicyProvenanceFacts(const std::string& provenance) {
  ProvenanceFacts facts;
  std::istringstream in(provenance);
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("  ", 0) != 0) {  // a top-level key opens or closes the block
      inside = line == kFactsKey;
      continue;
    }
    const std::size_t colon = line.find(": ");
    if (inside && colon != std::string::npos)
      facts.emplace_back(line.substr(2, colon - 2), line.substr(colon + 2));
  }
  return facts;
}

void ApplyEnvAfterTraining(const std::string& file, TrainConfig* config) {
  const std::string text = ReadFile(file);  // read once: checked, then applied
  const YamlReader reader = YamlReader::FromString(text, file);
  for (const std::string& key : reader.Keys())
    if (key != "env")
      reader.Fail(key, "only an env: section may change a trained policy's environment");
  const EnvConfig before = config->env;
  ApplyTrainConfigText(text, file, config);
  constexpr char kScoring[] =
      "the success tolerances define success for every controller alike "
      "(env.stop_tolerance_scale stops sooner)";
  if (config->env.success_distance_m != before.success_distance_m)
    reader.Fail("env.success_distance_m", kScoring);
  if (config->env.success_angle_rad != before.success_angle_rad)
    reader.Fail("env.success_angle_rad", kScoring);
  TrainConfig trained = *config;
  trained.env = before;
  constexpr std::string_view kEnv = "env.";
  for (const auto& [key, line] : ChangedLines(trained, *config)) {
    if (!TunableAfterTraining(std::string_view(key).substr(kEnv.size())))
      reader.Fail(key,
                  "changes what the actor was trained to read or what its action means; after "
                  "training only the stop tolerance, the pose estimate, the episode's length and "
                  "the steering smoothing (average, filter, deadbands) may change");
  }
}

std::string ChangedKeys(const TrainConfig& before, const TrainConfig& after) {
  std::string changed;
  for (const auto& [key, line] : ChangedLines(before, after))
    changed += (changed.empty() ? "" : "; ") + key + line.substr(line.find(':'));
  return changed;
}

std::string ProvenanceAfterTraining(const std::string& provenance, const TrainConfig& trained,
                                    const TrainConfig& deployed) {
  std::string changed = ChangedKeys(trained, deployed);
  std::replace(changed.begin(), changed.end(), '"', '\'');
  ProvenanceFacts facts = PolicyProvenanceFacts(provenance);
  constexpr char kKey[] = "env_after_training";
  const auto earlier = std::find_if(facts.begin(), facts.end(),
                                    [&](const auto& fact) { return fact.first == kKey; });
  if (!changed.empty()) {
    if (earlier == facts.end())
      facts.emplace_back(kKey, "\"" + changed + "\"");
    else  // changed once more after training: both, in order
      earlier->second.insert(earlier->second.size() - 1, "; " + changed);
  }
  return PolicyProvenanceText(facts, deployed);
}

}  // namespace serl
