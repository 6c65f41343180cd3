#include "serl/agents/checkpoint.h"

#include <cmath>

#include "checkpoint_parts.h"

namespace serl {

const std::string& SectionOf(const Sections& sections, const std::string& name,
                             const std::string& tag) {
  const auto it = sections.find(tag);
  if (it == sections.end()) throw CheckpointError(name + ": has no '" + tag + "' section");
  return it->second;
}

template <typename S>
void SaveTd3(Td3<S>& agent, Sections* sections) {
  ByteWriter w;
  PutAgentHead<S>(w, agent.obs_dim(), agent.act_dim());
  w.Put<std::int64_t>(agent.updates());
  w.PutString(RngText(agent.rng()));
  PutMlp(w, agent.actor());
  PutMlp(w, agent.actor_target());
  for (int k = 0; k < 2; ++k) {
    PutMlp(w, agent.critic(k));
    PutMlp(w, agent.critic_target(k));
  }
  for (Adam<S>* adam :
       {&agent.actor_optimizer(), &agent.critic_optimizer(0), &agent.critic_optimizer(1)})
    PutAdam(w, *adam);
  (*sections)["td3"] = w.bytes();
}

template <typename S>
void RestoreTd3(const Sections& sections, const std::string& name, Td3<S>* agent) {
  ByteReader r(SectionOf(sections, name, "td3"), name + ": section 'td3'");
  CheckAgentHead<S>(r, agent->obs_dim(), agent->act_dim());
  const auto updates = r.Get<std::int64_t>("update count");
  const Rng rng = ParseRng(r, "target-noise generator");
  using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;
  std::vector<Vector> params;
  params.push_back(GetMlpParameters(r, agent->actor(), "actor"));
  params.push_back(GetMlpParameters(r, agent->actor_target(), "actor target"));
  for (int k = 0; k < 2; ++k) {
    params.push_back(GetMlpParameters(r, agent->critic(k), "critic " + std::to_string(k + 1)));
    params.push_back(
        GetMlpParameters(r, agent->critic_target(k), "critic target " + std::to_string(k + 1)));
  }
  Adam<S>* adams[] = {&agent->actor_optimizer(), &agent->critic_optimizer(0),
                      &agent->critic_optimizer(1)};
  std::vector<AdamState<S>> optimizers;
  for (Adam<S>* adam : adams) optimizers.push_back(GetAdam(r, *adam, "optimizer"));
  if (!r.AtEnd()) r.Fail("trailing bytes");
  // Everything read and checked: now change the agent.
  agent->mutable_updates() = updates;
  agent->rng() = rng;
  agent->actor().parameters() = params[0];
  agent->actor_target().parameters() = params[1];
  for (int k = 0; k < 2; ++k) {
    agent->critic(k).parameters() = params[2 + 2 * k];
    agent->critic_target(k).parameters() = params[3 + 2 * k];
  }
  for (int a = 0; a < 3; ++a) optimizers[a].ApplyTo(adams[a]);
}

template <typename S>
void SaveReplay(const ReplayBuffer<S>& replay, Sections* sections) {
  const typename ReplayBuffer<S>::State s = replay.Save();
  ByteWriter w;
  w.Put<std::uint8_t>(sizeof(S));
  w.Put<std::int64_t>(s.next);
  w.Put<std::int64_t>(s.size);
  w.Put<double>(s.max_priority);
  w.Put<std::int64_t>(s.samples);
  w.PutString(s.rng);
  w.PutMatrix(s.observations);
  w.PutMatrix(s.actions);
  w.PutMatrix(s.rewards);
  w.PutMatrix(s.next_observations);
  const auto flags = [](const std::vector<std::uint8_t>& v) {
    return Eigen::Map<const Eigen::Matrix<std::uint8_t, Eigen::Dynamic, 1>>(v.data(), v.size());
  };
  w.PutMatrix(flags(s.terminated));
  w.PutMatrix(flags(s.truncated));
  w.PutMatrix(Eigen::Map<const Eigen::VectorXd>(s.tree_leaves.data(), s.tree_leaves.size()));
  w.PutMatrix(flags(s.horizons));
  (*sections)["replay"] = w.bytes();
}

template <typename S>
void RestoreReplay(const Sections& sections, const std::string& name, ReplayBuffer<S>* replay) {
  ByteReader r(SectionOf(sections, name, "replay"), name + ": section 'replay'");
  CheckScalar<S>(r);
  typename ReplayBuffer<S>::State s;
  s.next = r.Get<std::int64_t>("next index");
  s.size = r.Get<std::int64_t>("size");
  s.max_priority = r.Get<double>("max priority");
  s.samples = r.Get<std::int64_t>("sample count");
  s.rng = r.GetString("sampling generator");
  s.observations = r.GetMatrix<S>("observations");
  s.actions = r.GetMatrix<S>("actions");
  s.rewards = r.GetMatrix<S>("rewards");
  s.next_observations = r.GetMatrix<S>("next observations");
  const auto terminated = r.GetMatrix<std::uint8_t>("terminated flags");
  const auto truncated = r.GetMatrix<std::uint8_t>("truncated flags");
  const auto leaves = r.GetMatrix<double>("priorities");
  // Checkpoints from before n-step returns end here: every transition one step.
  if (r.AtEnd()) {
    s.horizons.assign(static_cast<std::size_t>(terminated.size()), 1);
  } else {
    const auto horizons = r.GetMatrix<std::uint8_t>("horizons");
    s.horizons.assign(horizons.data(), horizons.data() + horizons.size());
  }
  if (!r.AtEnd()) r.Fail("trailing bytes");
  s.terminated.assign(terminated.data(), terminated.data() + terminated.size());
  s.truncated.assign(truncated.data(), truncated.data() + truncated.size());
  s.tree_leaves.assign(leaves.data(), leaves.data() + leaves.size());
  std::string error;
  if (!replay->Restore(s, &error)) r.Fail(error);
}

void SaveNoise(const ActionNoise& noise, Sections* sections) {
  ByteWriter w;
  w.PutString(ToString(noise.config().kind));
  w.Put<std::int64_t>(noise.episodes());
  w.Put<double>(noise.scale());
  w.PutMatrix(noise.EpisodeState());
  (*sections)["noise"] = w.bytes();
}

void RestoreNoise(const Sections& sections, const std::string& name, ActionNoise* noise) {
  ByteReader r(SectionOf(sections, name, "noise"), name + ": section 'noise'");
  const std::string kind = r.GetString("noise kind");
  if (kind != ToString(noise->config().kind))
    r.Fail("noise '" + kind + "' in the file, '" + std::string(ToString(noise->config().kind)) +
           "' in this configuration");
  const auto episodes = r.Get<std::int64_t>("episode count");
  const double scale = r.Get<double>("scale");
  const Eigen::MatrixXd state = r.GetMatrix<double>("episode state");
  if (!r.AtEnd()) r.Fail("trailing bytes");
  if (episodes < 0 || !(scale >= 0.0 && scale <= 1.0))
    r.Fail("episode count or scale out of range");
  if (state.size() != noise->EpisodeState().size()) r.Fail("episode state of the wrong size");
  noise->Restore(episodes, scale);
  noise->RestoreEpisodeState(state.reshaped());
}

void SaveRng(const std::string& tag, const Rng& rng, Sections* sections) {
  ByteWriter w;
  w.PutString(RngText(rng));
  (*sections)[tag] = w.bytes();
}

void RestoreRng(const Sections& sections, const std::string& name, const std::string& tag,
                Rng* rng) {
  ByteReader r(SectionOf(sections, name, tag), name + ": section '" + tag + "'");
  *rng = ParseRng(r, "generator");
}

template <typename S>
std::string PolicyFileBytes(const Mlp<S>& actor, const std::string& provenance) {
  Mlp<float> as_float(actor.sizes(), actor.output_activation());
  as_float.parameters() = actor.parameters().template cast<float>();
  ByteWriter w;
  PutMlp(w, as_float);
  Sections sections{{"actor", w.bytes()}, {"provenance", provenance}};
  return PackSections("PLCY", sections);
}

Policy ParsePolicyFile(std::string_view bytes, const std::string& name) {
  const Sections sections = UnpackSections(bytes, "PLCY", name);
  ByteReader r(SectionOf(sections, name, "actor"), name + ": section 'actor'");
  const auto layers = r.Get<std::uint32_t>("layer count");
  if (layers < 2 || layers > 64) r.Fail("implausible layer count " + std::to_string(layers));
  std::vector<int> sizes(layers);
  for (int& n : sizes) {
    n = r.Get<std::int32_t>("layer size");
    if (n <= 0 || n > (1 << 16)) r.Fail("implausible layer size " + std::to_string(n));
  }
  const auto output = r.Get<std::uint8_t>("output");
  if (output > 1) r.Fail("unknown output activation flag " + std::to_string(output));
  const bool tanh = output == 1;
  // The parameters the sizes declare must fit in the section before anything is allocated:
  // a 57-byte file declaring 22-65536-65536-12 would ask for 17 GB.
  std::uint64_t parameters = 0;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l)
    parameters +=
        static_cast<std::uint64_t>(sizes[l] + 1) * static_cast<std::uint64_t>(sizes[l + 1]);
  const std::size_t section_bytes = SectionOf(sections, name, "actor").size();
  if (parameters * sizeof(float) > section_bytes)
    r.Fail("declares " + std::to_string(parameters) + " parameters, but the section holds " +
           std::to_string(section_bytes) + " bytes");
  Policy policy{Mlp<float>(sizes, tanh ? OutputActivation::kTanh : OutputActivation::kLinear),
                SectionOf(sections, name, "provenance")};
  // Re-read from the start so that the shared shape check applies.
  ByteReader again(SectionOf(sections, name, "actor"), name + ": section 'actor'");
  policy.actor.parameters() = GetMlpParameters(again, policy.actor, "actor");
  if (!again.AtEnd()) again.Fail("trailing bytes after the actor's parameters");
  // Finite weights can still overflow float32 in a layer's sum: such an actor would send NaN to
  // the motors, so it is refused here, on observations across the observation's clip range.
  Eigen::MatrixXf samples(sizes.front(), 5);
  samples.col(0).setZero();
  samples.col(1).setConstant(1.0f);
  samples.col(2).setConstant(-1.0f);
  samples.col(3).setConstant(5.0f);
  samples.col(4).setConstant(-5.0f);
  if (!policy.actor.Forward(samples).allFinite())
    r.Fail(
        "the actor's actions are not finite on sample observations (all 0, ±1, ±5): a weight "
        "overflows float32");
  return policy;
}

template void SaveTd3(Td3<float>&, Sections*);
template void SaveTd3(Td3<double>&, Sections*);
template void RestoreTd3(const Sections&, const std::string&, Td3<float>*);
template void RestoreTd3(const Sections&, const std::string&, Td3<double>*);
template void SaveReplay(const ReplayBuffer<float>&, Sections*);
template void SaveReplay(const ReplayBuffer<double>&, Sections*);
template void RestoreReplay(const Sections&, const std::string&, ReplayBuffer<float>*);
template void RestoreReplay(const Sections&, const std::string&, ReplayBuffer<double>*);
template std::string PolicyFileBytes(const Mlp<float>&, const std::string&);
template std::string PolicyFileBytes(const Mlp<double>&, const std::string&);

}  // namespace serl
