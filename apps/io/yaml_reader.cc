#include "serl/io/yaml_reader.h"

#include <algorithm>
#include <set>
#include <string_view>
#include <vector>

#include "serl/io/atomic_file.h"
#include "serl/io/config_error.h"

namespace serl {
namespace {

int LineOf(const YAML::Node& node) { return node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }

// yaml-cpp keeps a repeated key and its lookups see the first: a second `td3:` section or a
// second `gamma:` would be ignored without a word. Rejected instead, at the repetition.
void RejectRepeatedKeys(const YAML::Node& node, const std::string& name,
                        const std::string& prefix) {
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) RejectRepeatedKeys(item, name, prefix);
    return;
  }
  if (!node.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& entry : node) {
    // YAML allows any node as a key ("? [a, b]: 1"); serl's keys are names.
    if (!entry.first.IsScalar()) {
      throw ConfigError(name + ":" + std::to_string(LineOf(entry.first)) + ": " +
                        (prefix.empty() ? std::string("a key")
                                        : prefix.substr(0, prefix.size() - 1) + ": a key") +
                        " must be a plain name, not " +
                        (entry.first.IsMap()        ? "a mapping"
                         : entry.first.IsSequence() ? "a list"
                                                    : "empty"));
    }
    const std::string key = entry.first.Scalar();
    if (!seen.insert(key).second) {
      throw ConfigError(name + ":" + std::to_string(LineOf(entry.first)) + ": " + prefix + key +
                        ": appears twice in the same mapping");
    }
    RejectRepeatedKeys(entry.second, name, prefix + key + ".");
  }
}

// The deepest nesting any serl file has is a handful of levels; yaml-cpp recurses per level and
// gives up deep down with only "bad file".
constexpr int kMaxNesting = 64;

// Refuses text nested deeper than kMaxNesting, by flow brackets ([ {) or by block structure
// (indentation, "- " items), naming the line where it first gets there.
void RejectDeepNesting(const std::string& text, const std::string& name) {
  const auto too_deep = [&](int line) {
    throw ConfigError(name + ":" + std::to_string(line) + ": nested more than " +
                      std::to_string(kMaxNesting) +
                      " levels deep; no serl file nests that far (is it the right file?)");
  };
  std::vector<std::size_t> indents;  // the open block levels' indentation
  int flow = 0, line = 1;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string_view row(text.data() + at, end - at);
    std::size_t indent = row.find_first_not_of(' ');
    if (indent != std::string_view::npos && row[indent] != '#' && flow == 0) {
      while (!indents.empty() && indents.back() >= indent) indents.pop_back();
      indents.push_back(indent);
      for (std::size_t k = indent; k + 1 < row.size() && row[k] == '-' && row[k + 1] == ' ';
           k = row.find_first_not_of(' ', k + 1))
        indents.push_back(k + 1);  // "- - x" opens a level per dash
    }
    char quote = 0;
    for (const char c : row) {
      if (quote != 0) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '#') {
        break;
      } else if (c == '[' || c == '{') {
        ++flow;
      } else if ((c == ']' || c == '}') && flow > 0) {
        --flow;
      }
      if (flow + static_cast<int>(indents.size()) > kMaxNesting) too_deep(line);
    }
    if (static_cast<int>(indents.size()) > kMaxNesting) too_deep(line);
    at = end + 1;
    ++line;
  }
}

// What a value that is not of the expected type looked like, for the message.
std::string Shown(const YAML::Node& node) {
  if (node.IsNull()) return "an empty value";
  if (!node.IsScalar()) return node.IsMap() ? "a mapping" : "a list";
  constexpr std::size_t kLongest = 80;  // a 5 MB line is not echoed back whole
  const std::string& text = node.Scalar();
  return "'" + (text.size() <= kLongest ? text : text.substr(0, kLongest) + "...") + "'";
}

}  // namespace

YamlReader::YamlReader(YAML::Node node, std::shared_ptr<const std::string> file, std::string prefix,
                       std::shared_ptr<std::map<std::string, int>> lines)
    : node_(std::move(node)),
      file_(std::move(file)),
      prefix_(std::move(prefix)),
      lines_(std::move(lines)) {}

YamlReader YamlReader::FromString(const std::string& text, const std::string& name) {
  auto file = std::make_shared<const std::string>(name);
  RejectDeepNesting(text, name);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(name + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw ConfigError(name + ": expected a YAML mapping of keys to values");
  RejectRepeatedKeys(root, name, "");
  return YamlReader(root, file, "", std::make_shared<std::map<std::string, int>>());
}

YamlReader YamlReader::FromFile(const std::string& path) {
  std::string text;
  try {
    text = ReadFile(path);
  } catch (const std::runtime_error& e) {
    throw ConfigError(e.what());  // a config the user gave: its error says so
  }
  return FromString(text, path);
}

std::string YamlReader::Path(std::string_view key) const { return prefix_ + std::string(key); }

void YamlReader::Fail(std::string_view dotted_key, std::string_view message) const {
  std::string where = *file_;
  const auto line = lines_->find(std::string(dotted_key));
  if (line != lines_->end()) where += ":" + std::to_string(line->second);
  throw ConfigError(where + ": " + std::string(dotted_key) + ": " + std::string(message));
}

bool YamlReader::Has(std::string_view key) const { return node_[std::string(key)].IsDefined(); }

YAML::Node YamlReader::Take(std::string_view key, Presence presence) {
  const YAML::Node value = node_[std::string(key)];
  if (!value.IsDefined()) {
    if (presence == Presence::kRequired) {
      throw ConfigError(*file_ + ":" + std::to_string(LineOf(node_)) + ": " + Path(key) +
                        ": required key is missing");
    }
    return value;
  }
  consumed_.insert(std::string(key));
  int line = LineOf(value);
  if (value.IsNull()) {  // an empty value's mark is the next token's: take the key's line
    for (const auto& entry : node_)
      if (entry.first.IsScalar() && entry.first.Scalar() == key) line = LineOf(entry.first);
  }
  (*lines_)[Path(key)] = line;
  return value;
}

template <typename T>
void YamlReader::ReadScalar(std::string_view key, T* value, Presence presence,
                            std::string_view expected) {
  const YAML::Node node = Take(key, presence);
  if (!node.IsDefined()) return;
  try {
    if (!node.IsScalar()) throw YAML::Exception(node.Mark(), "not a scalar");
    *value = node.as<T>();
  } catch (const YAML::Exception&) {
    Fail(Path(key), "expected " + std::string(expected) + ", got " + Shown(node));
  }
}

void YamlReader::Read(std::string_view key, double* value, Presence presence) {
  ReadScalar(key, value, presence, "a number");
}
void YamlReader::Read(std::string_view key, int* value, Presence presence) {
  ReadScalar(key, value, presence, "an integer in [-2147483648, 2147483647]");
}
void YamlReader::Read(std::string_view key, bool* value, Presence presence) {
  ReadScalar(key, value, presence, "true or false");
}
void YamlReader::Read(std::string_view key, std::string* value, Presence presence) {
  ReadScalar(key, value, presence, "a string");
}

void YamlReader::Read(std::string_view key, std::vector<int>* value, Presence presence) {
  const YAML::Node node = Take(key, presence);
  if (!node.IsDefined()) return;
  if (!node.IsSequence()) Fail(Path(key), "expected a list of integers like [512, 256]");
  std::vector<int> parsed;
  for (const YAML::Node& item : node) {
    try {
      parsed.push_back(item.as<int>());
    } catch (const YAML::Exception&) {
      Fail(Path(key), "expected a list of integers, got " + Shown(item));
    }
  }
  *value = parsed;
}

YamlReader YamlReader::Map(std::string_view key) {
  const YAML::Node node = Take(key, Presence::kRequired);
  if (!node.IsMap()) Fail(Path(key), "expected a mapping of keys to values");
  return YamlReader(node, file_, Path(key) + ".", lines_);
}

std::vector<std::string> YamlReader::Keys() const {
  std::vector<std::string> keys;
  for (const auto& entry : node_) keys.push_back(entry.first.as<std::string>());
  return keys;
}

void YamlReader::Finish() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (!consumed_.contains(key)) {
      throw ConfigError(*file_ + ":" + std::to_string(LineOf(entry.first)) + ": " + Path(key) +
                        ": unknown key");
    }
  }
}

}  // namespace serl
