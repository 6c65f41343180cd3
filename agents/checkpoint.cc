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

template std::string PolicyFileBytes(const Mlp<float>&, const std::string&);
template std::string PolicyFileBytes(const Mlp<double>&, const std::string&);

}  // namespace serl
