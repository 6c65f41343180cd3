#pragma once

#include <map>
#include <string>
#include <string_view>
#include <utility>

#include "serl/agents/binary_format.h"
#include "serl/agents/mlp.h"
#include "serl/agents/random.h"

namespace serl {

// A checkpoint is a map of sections (binary_format.h), one per part of a training run, packed
// with PackSections("CKPT", ...). Each part writes and reads its own section, named by its
// kSection: `void SaveTo(ByteWriter*) const` and `void RestoreFrom(ByteReader*)`. RestoreFrom
// checks the whole section (shapes against the receiving object, sizes, values, nothing left
// over) before it changes anything, and fails through the reader: a CheckpointError naming the
// file, the section and the problem. The checkpoint only sequences the sections.
using Sections = std::map<std::string, std::string>;

// The payload of a section, or CheckpointError if the file lacks it.
const std::string& SectionOf(const Sections& sections, const std::string& name,
                             const std::string& tag);

template <typename Part>
void SaveSection(const Part& part, Sections* sections) {
  ByteWriter w;
  part.SaveTo(&w);
  (*sections)[Part::kSection] = std::move(w.bytes());
}

// Restores `part` from its section of the checkpoint file `name`.
template <typename Part>
void RestoreSection(const Sections& sections, const std::string& name, Part* part) {
  ByteReader r(SectionOf(sections, name, Part::kSection),
               name + ": section '" + Part::kSection + "'");
  part->RestoreFrom(&r);
}

// A generator's state under `tag` (a generator is not a part of its own).
void SaveRng(const std::string& tag, const Rng& rng, Sections* sections);
void RestoreRng(const Sections& sections, const std::string& name, const std::string& tag,
                Rng* rng);

// A policy file for deployment and evaluation: the actor alone (its layer sizes and
// parameters, in float) and a free-text provenance (config, seed, revision, test results).
struct Policy {
  Mlp<float> actor;
  std::string provenance;
};
template <typename S>
std::string PolicyFileBytes(const Mlp<S>& actor, const std::string& provenance);
Policy ParsePolicyFile(std::string_view bytes, const std::string& name);

}  // namespace serl
