#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace serl {

// One list of a config's keys serves both reading and writing its YAML: a Visit function walks
// the struct, calling Field for each value and Section for each nested mapping, and the
// visitor either reads (YamlConfigReader) or prints (YamlConfigWriter). Keys are named once.
class ConfigVisitor {
 public:
  virtual ~ConfigVisitor() = default;
  virtual void Field(std::string_view key, double* value) = 0;
  virtual void Field(std::string_view key, int* value) = 0;
  virtual void Field(std::string_view key, std::int64_t* value) = 0;
  virtual void Field(std::string_view key, bool* value) = 0;
  virtual void Field(std::string_view key, std::string* value) = 0;
  virtual void Field(std::string_view key, std::vector<int>* value) = 0;
  virtual void Section(std::string_view key, const std::function<void()>& body) = 0;
  // Reports a value that does not parse (e.g. an unknown enum name) at `key`.
  [[noreturn]] virtual void Fail(std::string_view key, const std::string& message) = 0;
};

// An enum field spelled as text: ToString/Parse must exist for E.
template <typename E>
void EnumField(ConfigVisitor& v, std::string_view key, E* value, std::string_view choices) {
  std::string text(ToString(*value));
  v.Field(key, &text);
  if (!Parse(text, value))
    v.Fail(key, "expected one of " + std::string(choices) + ", got '" + text + "'");
}

}  // namespace serl
