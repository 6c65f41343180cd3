#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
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

// The dotted names of the keys a Visit function names ("ideal.slow_down_distance_m"), values
// untouched: for lists of keys (docs, checks of which keys may change).
class KeyNames final : public ConfigVisitor {
 public:
  std::vector<std::string> keys;
  void Field(std::string_view key, double*) override { Add(key); }
  void Field(std::string_view key, int*) override { Add(key); }
  void Field(std::string_view key, std::int64_t*) override { Add(key); }
  void Field(std::string_view key, bool*) override { Add(key); }
  void Field(std::string_view key, std::string*) override { Add(key); }
  void Field(std::string_view key, std::vector<int>*) override { Add(key); }
  void Section(std::string_view key, const std::function<void()>& body) override {
    prefix_.push_back(std::string(key) + ".");
    body();
    prefix_.pop_back();
  }
  [[noreturn]] void Fail(std::string_view, const std::string& message) override {
    throw std::logic_error(message);  // a value read back as written cannot fail
  }

 private:
  void Add(std::string_view key) {
    std::string name;
    for (const std::string& p : prefix_) name += p;
    keys.push_back(name + std::string(key));
  }
  std::vector<std::string> prefix_;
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
