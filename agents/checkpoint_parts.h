#pragma once
// Pieces of the checkpoint sections shared by the agents' Save/Restore functions (private to
// serl::agents).
#include <sstream>
#include <string>
#include <vector>

#include "serl/agents/adam.h"
#include "serl/agents/binary_format.h"
#include "serl/agents/mlp.h"
#include "serl/agents/random.h"

namespace serl {

template <typename S>
void PutMlp(ByteWriter& w, const Mlp<S>& net) {
  w.Put<std::uint32_t>(static_cast<std::uint32_t>(net.sizes().size()));
  for (int n : net.sizes()) w.Put<std::int32_t>(n);
  w.Put<std::uint8_t>(net.output_activation() == OutputActivation::kTanh ? 1 : 0);
  w.PutMatrix(net.parameters());
}

// Reads a network's parameters after checking its shape against `expected` (sizes, output).
template <typename S>
Eigen::Matrix<S, Eigen::Dynamic, 1> GetMlpParameters(ByteReader& r, const Mlp<S>& expected,
                                                     const std::string& what) {
  const auto layers = r.Get<std::uint32_t>(what + " layer count");
  if (layers > 64) r.Fail(what + ": implausible layer count " + std::to_string(layers));
  std::vector<int> sizes(layers);
  for (int& n : sizes) n = r.Get<std::int32_t>(what + " layer size");
  const bool tanh = r.Get<std::uint8_t>(what + " output") == 1;
  if (sizes != expected.sizes() ||
      tanh != (expected.output_activation() == OutputActivation::kTanh)) {
    r.Fail(what + " has layers " + ShapeText(sizes) + (tanh ? " (tanh)" : " (linear)") +
           " in the file, " + ShapeText(expected.sizes()) +
           (expected.output_activation() == OutputActivation::kTanh ? " (tanh)" : " (linear)") +
           " in this configuration");
  }
  Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> p = r.GetMatrix<S>(what + " parameters");
  if (p.cols() != 1 || p.rows() != expected.parameter_count())
    r.Fail(what + ": parameter vector of the wrong length");
  if (!p.allFinite()) r.Fail(what + ": non-finite parameters");
  return p;
}

template <typename S>
void CheckScalar(ByteReader& r) {
  const auto bytes = r.Get<std::uint8_t>("scalar size");
  if (bytes != sizeof(S))
    r.Fail("stored in " + std::to_string(8 * bytes) + "-bit floats, expected " +
           std::to_string(8 * sizeof(S)));
}

// The head of an agent's section: its scalar size and observation and action sizes.
template <typename S>
void PutAgentHead(ByteWriter& w, int obs_dim, int act_dim) {
  w.Put<std::uint8_t>(sizeof(S));
  w.Put<std::int32_t>(obs_dim);
  w.Put<std::int32_t>(act_dim);
}

// Reads the head and checks it against the receiving agent's sizes.
template <typename S>
void CheckAgentHead(ByteReader& r, int obs_dim, int act_dim) {
  CheckScalar<S>(r);
  const auto obs = r.Get<std::int32_t>("observation size");
  const auto act = r.Get<std::int32_t>("action size");
  if (obs != obs_dim || act != act_dim)
    r.Fail("observation/action sizes " + std::to_string(obs) + "/" + std::to_string(act) +
           " in the file, " + std::to_string(obs_dim) + "/" + std::to_string(act_dim) +
           " in this configuration");
}

inline Rng ParseRng(ByteReader& r, const std::string& what) {
  std::istringstream in(r.GetString(what));
  Rng rng;
  if (!(in >> rng)) r.Fail(what + ": unreadable generator state");
  return rng;
}

inline std::string RngText(const Rng& rng) {
  std::ostringstream out;
  out << rng;
  return out.str();
}

template <typename S>
void PutAdam(ByteWriter& w, Adam<S>& adam) {
  w.Put<std::int64_t>(adam.steps());
  w.PutMatrix(adam.first_moment());
  w.PutMatrix(adam.second_moment());
}

// An optimizer's state, read and checked, applied only once the whole section is.
template <typename S>
struct AdamState {
  std::int64_t steps{0};
  Eigen::Matrix<S, Eigen::Dynamic, 1> first, second;
  void ApplyTo(Adam<S>* adam) const {
    adam->mutable_steps() = steps;
    adam->first_moment() = first;
    adam->second_moment() = second;
  }
};

template <typename S>
AdamState<S> GetAdam(ByteReader& r, Adam<S>& expected, const std::string& what) {
  AdamState<S> state;
  state.steps = r.Get<std::int64_t>(what + " steps");
  if (state.steps < 0) r.Fail(what + ": negative step count");
  for (auto* moment : {&state.first, &state.second}) {
    Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> v = r.GetMatrix<S>(what + " moments");
    if (v.cols() != 1 || v.rows() != expected.first_moment().size())
      r.Fail(what + ": moments of the wrong length");
    // A NaN moment would turn every parameter it touches into NaN at the next step.
    if (!v.allFinite()) r.Fail(what + ": non-finite moments");
    if ((v.array() < S(0)).any() && moment == &state.second)
      r.Fail(what + ": negative second moments");
    *moment = v;
  }
  return state;
}

}  // namespace serl
