#pragma once

// The benchmark programs' positional arguments: each a number in a range or a word, checked
// before any timing starts. --help prints the usage; a bad argument names itself and exits 2.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace serl {

class BenchArgs {
 public:
  BenchArgs(int argc, char** argv, const char* usage) : argc_(argc), argv_(argv), usage_(usage) {
    for (int a = 1; a < argc; ++a) {
      if (std::strcmp(argv[a], "--help") == 0 || std::strcmp(argv[a], "-h") == 0) {
        std::printf("%s\n", usage_);
        std::exit(0);
      }
    }
  }

  int count() const { return argc_ - 1; }

  // Argument `index` (1-based) as a number in [min, max], or `fallback` when it is absent.
  double Number(int index, const char* name, double fallback, double min, double max) const {
    if (index >= argc_) return fallback;
    const char* text = argv_[index];
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text, &end);
    if (end == text || *end != '\0' || errno != 0 || !(value >= min && value <= max))
      Fail(name, text, "a number in [" + Format(min) + ", " + Format(max) + "]");
    return value;
  }
  int Integer(int index, const char* name, int fallback, int min, int max) const {
    const double value = Number(index, name, fallback, min, max);
    if (value != static_cast<int>(value)) Fail(name, argv_[index], "a whole number");
    return static_cast<int>(value);
  }
  std::string Word(int index, const std::string& fallback) const {
    return index < argc_ ? std::string(argv_[index]) : fallback;
  }

  [[noreturn]] void Fail(const char* name, const char* text, const std::string& expected) const {
    std::fprintf(stderr, "%s: %s: expected %s, got '%s'\n%s\n", argv_[0], name, expected.c_str(),
                 text, usage_);
    std::exit(2);
  }

 private:
  static std::string Format(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", x);
    return buffer;
  }

  int argc_;
  char** argv_;
  const char* usage_;
};

}  // namespace serl
