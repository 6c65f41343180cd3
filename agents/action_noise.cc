#include "serl/agents/action_noise.h"

#include <algorithm>
#include <cmath>

#include "serl/base/enum_names.h"
#include "serl/base/validate.h"

namespace serl {

bool NoiseConfig::Validate(std::string* error) const {
  // Actions live in [−1, 1]: a σ beyond 10 only saturates them (1e308 made NaN).
  return CheckInRange(error, "sigma", sigma, 0.0, 10.0) &&
         CheckInRange(error, "decay", decay, 0.0, 1.0) &&
         CheckInRange(error, "min_scale", min_scale, 0.0, 1.0);
}

void ActionNoise::StartEpisode(Rng& rng) {
  if (episodes_ > 0) scale_ = std::max(config_.min_scale, scale_ * config_.decay);
  ++episodes_;
  DrawEpisode(rng);
}

void GaussianNoise::Sample(Rng& rng, Eigen::Ref<Eigen::VectorXd> out) const {
  for (Eigen::Index j = 0; j < out.size(); ++j)
    out[j] = scale_ * config_.sigma * StandardNormal(rng);
}

void EpisodicNoise::DrawEpisode(Rng& rng) {
  // "clipped in the range (−1, 1)": the open bounds only matter on a set of measure zero.
  for (Eigen::Index j = 0; j < rho_.size(); ++j)
    rho_[j] = std::clamp(StandardNormal(rng), -1.0, 1.0);
}

void EpisodicNoise::Sample(Rng& rng, Eigen::Ref<Eigen::VectorXd> out) const {
  for (Eigen::Index j = 0; j < out.size(); ++j)
    out[j] = scale_ * (rho_[j] + config_.sigma * StandardNormal(rng));
}

std::unique_ptr<ActionNoise> MakeActionNoise(int dim, const NoiseConfig& config) {
  switch (config.kind) {
    case NoiseKind::kGaussian:
      return std::make_unique<GaussianNoise>(dim, config);
    case NoiseKind::kEpisodic:
      return std::make_unique<EpisodicNoise>(dim, config);
    case NoiseKind::kNone:
      break;
  }
  return std::make_unique<NoNoise>(dim, config);
}

namespace {

constexpr EnumNames<NoiseKind, 3> kNoiseNames{{{NoiseKind::kGaussian, "gaussian"},
                                               {NoiseKind::kEpisodic, "episodic"},
                                               {NoiseKind::kNone, "none"}}};

}  // namespace

std::string_view ToString(NoiseKind kind) { return NameOf(kNoiseNames, kind); }
bool Parse(std::string_view name, NoiseKind* kind) { return ValueOf(kNoiseNames, name, kind); }

void ActionNoise::SaveTo(ByteWriter* w) const {
  w->PutString(ToString(config_.kind));
  w->Put<std::int64_t>(episodes_);
  w->Put<double>(scale_);
  w->PutMatrix(EpisodeState());
}

void ActionNoise::RestoreFrom(ByteReader* r) {
  const std::string kind = r->GetString("noise kind");
  if (kind != ToString(config_.kind))
    r->Fail("noise '" + kind + "' in the file, '" + std::string(ToString(config_.kind)) +
            "' in this configuration");
  const auto episodes = r->Get<std::int64_t>("episode count");
  const double scale = r->Get<double>("scale");
  const Eigen::MatrixXd state = r->GetMatrix<double>("episode state");
  if (!r->AtEnd()) r->Fail("trailing bytes");
  if (episodes < 0 || !(scale >= 0.0 && scale <= 1.0))
    r->Fail("episode count or scale out of range");
  if (state.size() != EpisodeState().size()) r->Fail("episode state of the wrong size");
  if (!state.allFinite()) r->Fail("non-finite episode state");
  episodes_ = episodes;
  scale_ = scale;
  RestoreEpisodeState(state.reshaped());
}

}  // namespace serl
