#pragma once
// Pieces of the checkpoint sections shared by the parts that save and restore themselves
// (checkpoint.h; private to serl::agents).
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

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

// Reads a matrix and checks its shape against `expected` (and, for floats, that it is finite).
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

}  // namespace serl
