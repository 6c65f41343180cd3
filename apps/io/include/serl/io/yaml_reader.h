#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace serl {

// Reads one YAML mapping into typed fields, strictly: values of the wrong type, missing required
// keys and unknown keys are ConfigErrors naming file, line and the key's full dotted path.
// Usage: read fields, open sub-maps with Map(), then call Finish() to reject leftovers.
class YamlReader {
 public:
  enum class Presence { kRequired, kOptional };

  // Parses `path`; throws ConfigError if it cannot be read or is not a YAML mapping.
  static YamlReader FromFile(const std::string& path);
  static YamlReader FromString(const std::string& text, const std::string& name);

  void Read(std::string_view key, double* value, Presence presence);
  void Read(std::string_view key, int* value, Presence presence);
  void Read(std::string_view key, bool* value, Presence presence);
  void Read(std::string_view key, std::string* value, Presence presence);
  void Read(std::string_view key, std::vector<int>* value, Presence presence);
  bool Has(std::string_view key) const;
  // The keys of this mapping, in file order.
  std::vector<std::string> Keys() const;
  // The mapping under `key` (throws if missing or not a mapping).
  YamlReader Map(std::string_view key);
  // Throws ConfigError naming the first key that no Read/Map consumed.
  void Finish() const;

  // "file:line: path.key: message", with the line of `dotted_key` if it was read.
  [[noreturn]] void Fail(std::string_view dotted_key, std::string_view message) const;
  std::string Path(std::string_view key) const;
  const std::string& file() const { return *file_; }

 private:
  YamlReader(YAML::Node node, std::shared_ptr<const std::string> file, std::string prefix,
             std::shared_ptr<std::map<std::string, int>> lines);
  // The node under key, or a null node if absent and optional.
  YAML::Node Take(std::string_view key, Presence presence);
  template <typename T>
  void ReadScalar(std::string_view key, T* value, Presence presence, std::string_view expected);

  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string prefix_;  // "wheels.fl." for a sub-map
  std::set<std::string, std::less<>> consumed_;
  // Line (1-based) of every key read so far, by full dotted path, shared by all sub-readers so
  // that a later Validate() error can be pointed at its line.
  std::shared_ptr<std::map<std::string, int>> lines_;
};

}  // namespace serl
