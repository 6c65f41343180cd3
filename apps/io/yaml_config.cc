#include "serl/io/yaml_config.h"

#include <cmath>
#include <iomanip>
#include <stdexcept>

#include "serl/io/config_error.h"

namespace serl {

using Presence = YamlReader::Presence;

YamlConfigReader::YamlConfigReader(YamlReader reader, Presence presence) : presence_(presence) {
  stack_.push_back(std::move(reader));
}

void YamlConfigReader::Field(std::string_view key, double* value) {
  current().Read(key, value, presence_);
}
void YamlConfigReader::Field(std::string_view key, int* value) {
  current().Read(key, value, presence_);
}
void YamlConfigReader::Field(std::string_view key, std::int64_t* value) {
  double number = static_cast<double>(*value);
  current().Read(key, &number, presence_);
  // Doubles hold every whole number up to 2^53 exactly; beyond, "an integer" would round.
  if (!(number == std::floor(number)) || std::abs(number) > 9e15) {
    std::ostringstream shown;
    shown << number;
    current().Fail(current().Path(key),
                   "expected a whole number of magnitude at most 9e15, got " + shown.str());
  }
  *value = static_cast<std::int64_t>(number);
}
void YamlConfigReader::Field(std::string_view key, bool* value) {
  current().Read(key, value, presence_);
}
void YamlConfigReader::Field(std::string_view key, std::string* value) {
  current().Read(key, value, presence_);
}
void YamlConfigReader::Field(std::string_view key, std::vector<int>* value) {
  current().Read(key, value, presence_);
}

void YamlConfigReader::Section(std::string_view key, const std::function<void()>& body) {
  if (presence_ == Presence::kOptional && !current().Has(key)) return;
  stack_.push_back(current().Map(key));
  body();
  stack_.back().Finish();
  stack_.pop_back();
}

void YamlConfigReader::Fail(std::string_view key, const std::string& message) {
  current().Fail(current().Path(key), message);
}

void YamlConfigReader::Finish() { stack_.front().Finish(); }

void YamlConfigReader::FailValidation(const std::string& error) {
  const std::size_t colon = error.find(':');
  stack_.front().Fail(error.substr(0, colon),
                      colon == std::string::npos ? error : error.substr(colon + 2));
}

std::ostream& YamlConfigWriter::Key(std::string_view key) {
  return out_ << std::string(2 * depth_, ' ') << key << ": ";
}

void YamlConfigWriter::Field(std::string_view key, double* value) {
  Key(key) << std::setprecision(17) << *value << "\n";
}
void YamlConfigWriter::Field(std::string_view key, int* value) { Key(key) << *value << "\n"; }
void YamlConfigWriter::Field(std::string_view key, std::int64_t* value) {
  Key(key) << *value << "\n";
}
void YamlConfigWriter::Field(std::string_view key, bool* value) {
  Key(key) << (*value ? "true" : "false") << "\n";
}
std::string YamlQuoted(std::string_view text) {
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') quoted += '\\';
    if (c == '\n') {
      quoted += "\\n";
      continue;
    }
    quoted += c;
  }
  return quoted + "\"";
}

void YamlConfigWriter::Field(std::string_view key, std::string* value) {
  Key(key) << YamlQuoted(*value) << "\n";
}
void YamlConfigWriter::Field(std::string_view key, std::vector<int>* value) {
  std::ostream& out = Key(key);
  out << "[";
  for (std::size_t k = 0; k < value->size(); ++k) out << (k ? ", " : "") << (*value)[k];
  out << "]\n";
}
void YamlConfigWriter::Section(std::string_view key, const std::function<void()>& body) {
  out_ << std::string(2 * depth_, ' ') << key << ":\n";
  ++depth_;
  body();
  --depth_;
}
void YamlConfigWriter::Fail(std::string_view key, const std::string& message) {
  throw std::logic_error("writing config key " + std::string(key) + ": " + message);
}

}  // namespace serl
