#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "serl/base/config_visitor.h"
#include "serl/io/yaml_reader.h"

namespace serl {

// Reads the keys a Visit function names from YAML; unknown keys are errors. With kOptional
// (config files) absent keys keep the struct's value, so a file overrides key by key; with
// kRequired (robot files) every key must be there.
class YamlConfigReader final : public ConfigVisitor {
 public:
  explicit YamlConfigReader(YamlReader reader,
                            YamlReader::Presence presence = YamlReader::Presence::kOptional);

  void Field(std::string_view key, double* value) override;
  void Field(std::string_view key, int* value) override;
  void Field(std::string_view key, std::int64_t* value) override;
  void Field(std::string_view key, bool* value) override;
  void Field(std::string_view key, std::string* value) override;
  void Field(std::string_view key, std::vector<int>* value) override;
  void Section(std::string_view key, const std::function<void()>& body) override;
  [[noreturn]] void Fail(std::string_view key, const std::string& message) override;

  // Rejects unknown keys of the top-level mapping (sections check theirs as they close).
  void Finish();
  // Fails at a Validate() error "<dotted key>: <message>", pointing at that key's line.
  [[noreturn]] void FailValidation(const std::string& error);

 private:
  YamlReader& current() { return stack_.back(); }
  std::vector<YamlReader> stack_;
  YamlReader::Presence presence_;
};

// Reads `reader` into *value through `visit(visitor, value)` (keys as `presence` says), rejects
// unknown keys, then fails at the key a value->Validate() error names.
template <typename T, typename Visit>
void ReadValidated(YamlReader reader, YamlReader::Presence presence, Visit&& visit, T* value) {
  YamlConfigReader visitor(std::move(reader), presence);
  visit(visitor, value);
  visitor.Finish();
  std::string error;
  if (!value->Validate(&error)) visitor.FailValidation(error);
}

// `text` as a double-quoted YAML scalar with escapes, so that any text round-trips.
std::string YamlQuoted(std::string_view text);

// Prints the keys a Visit function names as YAML, nested by sections.
class YamlConfigWriter final : public ConfigVisitor {
 public:
  void Field(std::string_view key, double* value) override;
  void Field(std::string_view key, int* value) override;
  void Field(std::string_view key, std::int64_t* value) override;
  void Field(std::string_view key, bool* value) override;
  void Field(std::string_view key, std::string* value) override;
  void Field(std::string_view key, std::vector<int>* value) override;
  void Section(std::string_view key, const std::function<void()>& body) override;
  [[noreturn]] void Fail(std::string_view key, const std::string& message) override;

  std::string text() const { return out_.str(); }

 private:
  std::ostream& Key(std::string_view key);
  std::ostringstream out_;
  int depth_{0};
};

// The YAML text of `value` through `visit(writer, value)` (which takes a mutable pointer, since
// the same Visit function reads).
template <typename T, typename Visit>
std::string ConfigText(Visit&& visit, const T& value) {
  T copy = value;
  YamlConfigWriter writer;
  visit(writer, &copy);
  return writer.text();
}

}  // namespace serl
