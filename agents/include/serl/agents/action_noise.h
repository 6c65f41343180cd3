#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "serl/agents/binary_format.h"
#include "serl/agents/random.h"

namespace serl {

// kNone: no added noise (PPO explores with its own Gaussian policy).
enum class NoiseKind { kGaussian, kEpisodic, kNone };

struct NoiseConfig {
  NoiseKind kind{NoiseKind::kEpisodic};
  double sigma{0.3};      // Table I: σ
  double decay{0.99};     // Table I: noise decay, per episode
  double min_scale{0.0};  // the decayed scale never falls below this
  bool Validate(std::string* error) const;
};

// Exploration noise added to the actor's action, behind one interface (SB3's ActionNoise):
// StartEpisode() at every episode start, Sample() every step. The scale starts at 1 and is
// multiplied by `decay` at each episode start after the first (paper §III-B, "as the agent
// learns, this signal is reduced").
class ActionNoise {
 public:
  ActionNoise(int dim, const NoiseConfig& config) : config_(config), dim_(dim) {}
  virtual ~ActionNoise() = default;

  void StartEpisode(Rng& rng);
  // Writes one step's noise (already scaled) into `out` (size dim); does not allocate.
  virtual void Sample(Rng& rng, Eigen::Ref<Eigen::VectorXd> out) const = 0;
  // The noise's mean in this episode (already scaled): the episodic noise's scale·ρ, else 0.
  // PPO shifts its policy's mean by it (docs/design.md "Baselines of Fig. 3").
  virtual void Mean(Eigen::Ref<Eigen::VectorXd> out) const { out.setZero(); }

  double scale() const { return scale_; }
  int dim() const { return dim_; }
  const NoiseConfig& config() const { return config_; }
  std::int64_t episodes() const { return episodes_; }

  // Its checkpoint section (checkpoint.h): kind, episode count, scale, the episode's state.
  static constexpr char kSection[] = "noise";
  void SaveTo(ByteWriter* w) const;
  void RestoreFrom(ByteReader* r);

 protected:
  // What the current episode drew (the episodic noise's ρ; nothing for the others).
  virtual Eigen::VectorXd EpisodeState() const { return {}; }
  virtual void RestoreEpisodeState(const Eigen::VectorXd&) {}

  virtual void DrawEpisode(Rng&) {}

  NoiseConfig config_;
  int dim_;
  double scale_{1.0};
  std::int64_t episodes_{0};
};

// Baseline: zero-mean N(0, σ²) per dimension and step, times the scale.
class GaussianNoise final : public ActionNoise {
 public:
  using ActionNoise::ActionNoise;
  void Sample(Rng& rng, Eigen::Ref<Eigen::VectorXd> out) const override;
};

// Episodic noise (paper §III-B): at each episode start ρ_j ~ N(0, 1) clipped to (−1, 1); each
// step's noise is N(ρ_j, σ²) per dimension, times the scale, so the noise keeps a per-episode
// mean and coherent behaviours appear early.
class EpisodicNoise final : public ActionNoise {
 public:
  EpisodicNoise(int dim, const NoiseConfig& config)
      : ActionNoise(dim, config), rho_(Eigen::VectorXd::Zero(dim)) {}
  void Sample(Rng& rng, Eigen::Ref<Eigen::VectorXd> out) const override;
  void Mean(Eigen::Ref<Eigen::VectorXd> out) const override { out = scale_ * rho_; }
  const Eigen::VectorXd& rho() const { return rho_; }
  Eigen::VectorXd EpisodeState() const override { return rho_; }
  void RestoreEpisodeState(const Eigen::VectorXd& rho) override { rho_ = rho; }

 private:
  void DrawEpisode(Rng& rng) override;
  Eigen::VectorXd rho_;
};

// No exploration noise: Sample writes zeros (the scale still decays, for the logs).
class NoNoise final : public ActionNoise {
 public:
  using ActionNoise::ActionNoise;
  void Sample(Rng&, Eigen::Ref<Eigen::VectorXd> out) const override { out.setZero(); }
};

std::unique_ptr<ActionNoise> MakeActionNoise(int dim, const NoiseConfig& config);

std::string_view ToString(NoiseKind kind);
bool Parse(std::string_view name, NoiseKind* kind);

}  // namespace serl
