// The checkpoint sections of PPO and SSRL (checkpoint.h).
#include "checkpoint_parts.h"
#include "serl/agents/checkpoint.h"

namespace serl {
namespace {

// Reads a matrix and checks its shape against `expected`.
template <typename T, typename Expected>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> GetShaped(ByteReader& r, const Expected& expected,
                                                           const std::string& what) {
  auto m = r.GetMatrix<T>(what);
  if (m.rows() != expected.rows() || m.cols() != expected.cols())
    r.Fail(what + ": " + std::to_string(m.rows()) + "x" + std::to_string(m.cols()) +
           " in the file, " + std::to_string(expected.rows()) + "x" +
           std::to_string(expected.cols()) + " in this configuration");
  if constexpr (std::is_floating_point_v<T>) {
    if (!m.allFinite()) r.Fail(what + ": non-finite values");
  }
  return m;
}

}  // namespace

template <typename S>
void SavePpo(Ppo<S>& agent, Sections* sections) {
  ByteWriter w;
  PutAgentHead<S>(w, agent.obs_dim(), agent.act_dim());
  w.PutString(RngText(agent.rng()));
  PutMlp(w, agent.actor());
  PutMlp(w, agent.value());
  w.PutMatrix(agent.log_std());
  for (Adam<S>* adam :
       {&agent.actor_optimizer(), &agent.log_std_optimizer(), &agent.value_optimizer()})
    PutAdam(w, *adam);
  w.Put<double>(agent.normalizer().count());
  w.PutMatrix(agent.normalizer().mean());
  w.PutMatrix(agent.normalizer().var());
  const typename Ppo<S>::Rollout& ro = agent.rollout();
  w.Put<std::int32_t>(agent.rollout_size());
  w.PutMatrix(ro.observations);
  w.PutMatrix(ro.actions);
  w.PutMatrix(ro.offsets);
  for (const Eigen::VectorXd* v : {&ro.log_probs, &ro.values, &ro.rewards, &ro.bootstrap_values})
    w.PutMatrix(*v);
  w.PutMatrix(ro.terminated);
  w.PutMatrix(ro.ended);
  (*sections)["ppo"] = w.bytes();
}

template <typename S>
void RestorePpo(const Sections& sections, const std::string& name, Ppo<S>* agent) {
  ByteReader r(SectionOf(sections, name, "ppo"), name + ": section 'ppo'");
  CheckAgentHead<S>(r, agent->obs_dim(), agent->act_dim());
  const Rng rng = ParseRng(r, "shuffling generator");
  const auto actor = GetMlpParameters(r, agent->actor(), "actor");
  const auto value = GetMlpParameters(r, agent->value(), "value network");
  const auto log_std = GetShaped<S>(r, agent->log_std(), "log std");
  Adam<S>* adams[] = {&agent->actor_optimizer(), &agent->log_std_optimizer(),
                      &agent->value_optimizer()};
  std::vector<AdamState<S>> optimizers;
  for (Adam<S>* adam : adams) optimizers.push_back(GetAdam(r, *adam, "optimizer"));
  ObservationNormalizer& norm = agent->normalizer();
  const double count = r.Get<double>("normalizer count");
  if (!(count > 0.0)) r.Fail("normalizer count must be positive");
  const auto mean = GetShaped<double>(r, norm.mean(), "normalizer mean");
  const auto var = GetShaped<double>(r, norm.var(), "normalizer variance");
  if ((var.array() < 0.0).any()) r.Fail("normalizer variance must not be negative");
  typename Ppo<S>::Rollout& ro = agent->rollout();
  const auto size = r.Get<std::int32_t>("rollout size");
  if (size < 0 || size >= agent->config().rollout_steps)
    r.Fail("rollout size " + std::to_string(size) + " outside [0, rollout_steps)");
  typename Ppo<S>::Rollout read;
  read.observations = GetShaped<S>(r, ro.observations, "rollout observations");
  read.actions = GetShaped<S>(r, ro.actions, "rollout actions");
  read.offsets = GetShaped<S>(r, ro.offsets, "rollout offsets");
  for (auto [into, from] : {std::pair{&read.log_probs, &ro.log_probs},
                            {&read.values, &ro.values},
                            {&read.rewards, &ro.rewards},
                            {&read.bootstrap_values, &ro.bootstrap_values}})
    *into = GetShaped<double>(r, *from, "rollout values");
  read.terminated = GetShaped<std::uint8_t>(r, ro.terminated, "rollout flags");
  read.ended = GetShaped<std::uint8_t>(r, ro.ended, "rollout flags");
  if (!r.AtEnd()) r.Fail("trailing bytes");
  // Everything read and checked: now change the agent.
  agent->rng() = rng;
  agent->actor().parameters() = actor;
  agent->value().parameters() = value;
  agent->log_std() = log_std;
  for (int a = 0; a < 3; ++a) optimizers[a].ApplyTo(adams[a]);
  norm.count() = count;
  norm.mean() = mean;
  norm.var() = var;
  ro = std::move(read);
  agent->mutable_rollout_size() = size;
}

template <typename S>
void SaveSsrl(Ssrl<S>& agent, Sections* sections) {
  ByteWriter w;
  PutAgentHead<S>(w, agent.obs_dim(), agent.act_dim());
  w.PutString(RngText(agent.rng()));
  PutMlp(w, agent.policy());
  PutAdam(w, agent.optimizer());
  ReturnSortedBuffer<S>& buffer = agent.buffer();
  w.Put<std::int32_t>(buffer.size());
  w.PutMatrix(buffer.observations());
  w.PutMatrix(buffer.actions());
  w.PutMatrix(buffer.returns());
  (*sections)["ssrl"] = w.bytes();
}

template <typename S>
void RestoreSsrl(const Sections& sections, const std::string& name, Ssrl<S>* agent) {
  ByteReader r(SectionOf(sections, name, "ssrl"), name + ": section 'ssrl'");
  CheckAgentHead<S>(r, agent->obs_dim(), agent->act_dim());
  const Rng rng = ParseRng(r, "sampling generator");
  const auto policy = GetMlpParameters(r, agent->policy(), "policy");
  const AdamState<S> optimizer = GetAdam(r, agent->optimizer(), "optimizer");
  ReturnSortedBuffer<S>& buffer = agent->buffer();
  const auto size = r.Get<std::int32_t>("buffer size");
  if (size < 0 || size > buffer.capacity())
    r.Fail("buffer size " + std::to_string(size) + " outside [0, " +
           std::to_string(buffer.capacity()) + "]");
  const auto observations = GetShaped<S>(r, buffer.observations(), "buffer observations");
  const auto actions = GetShaped<S>(r, buffer.actions(), "buffer actions");
  const auto returns = GetShaped<double>(r, buffer.returns(), "buffer returns");
  for (int k = 1; k < size; ++k)
    if (returns(k, 0) > returns(k - 1, 0)) r.Fail("buffer returns are not sorted");
  if (!r.AtEnd()) r.Fail("trailing bytes");
  agent->rng() = rng;
  agent->policy().parameters() = policy;
  optimizer.ApplyTo(&agent->optimizer());
  buffer.observations() = observations;
  buffer.actions() = actions;
  buffer.returns() = returns;
  buffer.mutable_size() = size;
}

template void SavePpo(Ppo<float>&, Sections*);
template void SavePpo(Ppo<double>&, Sections*);
template void RestorePpo(const Sections&, const std::string&, Ppo<float>*);
template void RestorePpo(const Sections&, const std::string&, Ppo<double>*);
template void SaveSsrl(Ssrl<float>&, Sections*);
template void SaveSsrl(Ssrl<double>&, Sections*);
template void RestoreSsrl(const Sections&, const std::string&, Ssrl<float>*);
template void RestoreSsrl(const Sections&, const std::string&, Ssrl<double>*);

}  // namespace serl
