#include "serl/io/gains_file.h"

#include "serl/io/yaml_config.h"

namespace serl {

void VisitAnalyticGains(ConfigVisitor& v, AnalyticGains* gains) {
  v.Field("position_gain_per_s", &gains->position_gain_per_s);
  v.Field("heading_gain_per_s", &gains->heading_gain_per_s);
  EnumField(v, "law", &gains->law, "proportional, screw");
}

AnalyticGains LoadGainsFile(const std::string& path) {
  AnalyticGains gains;
  ReadValidated(YamlReader::FromFile(path), YamlReader::Presence::kOptional, VisitAnalyticGains,
                &gains);
  return gains;
}

std::string GainsFileText(const AnalyticGains& gains, const std::string& comment) {
  return comment + ConfigText(VisitAnalyticGains, gains);
}

}  // namespace serl
