#pragma once

#include <string>

namespace serl {

// docs/config-keys.md: every key of a training config in VisitTrainConfig's order, its default,
// what it accepts (from its Validate check's message) and one line of meaning.
std::string ConfigKeysMarkdown();
// Empty when the table of meanings names exactly the config's keys; else what is missing or left
// over.
std::string ConfigKeyMeaningsProblem();

}  // namespace serl
