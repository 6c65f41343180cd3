#pragma once

#include <array>
#include <string_view>
#include <utility>

namespace serl {

// The spelling of an enum's values in config files: one table per enum, read both ways.
template <typename E, std::size_t N>
using EnumNames = std::array<std::pair<E, std::string_view>, N>;

template <typename E, std::size_t N>
constexpr std::string_view NameOf(const EnumNames<E, N>& names, E value) {
  for (const auto& [v, name] : names)
    if (v == value) return name;
  return "?";
}

// False (and *value untouched) when `name` is not in the table.
template <typename E, std::size_t N>
constexpr bool ValueOf(const EnumNames<E, N>& names, std::string_view name, E* value) {
  for (const auto& [v, n] : names) {
    if (n == name) {
      *value = v;
      return true;
    }
  }
  return false;
}

}  // namespace serl
