#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace roomslam {

// The one table that names an enum's values, for parsing (configuration keys, flags) and for
// printing them back. Declared next to the enum:
//   inline constexpr EnumTable<GraphMode, 2> kGraphModes{{{{GraphMode::kRoom, "room"}, ...}}};
template <typename E>
struct EnumEntry {
  E value;
  std::string_view name;
};

template <typename E, std::size_t N>
struct EnumTable {
  std::array<EnumEntry<E>, N> entries;

  constexpr std::string_view Name(E value) const {
    for (const auto& e : entries) {
      if (e.value == value) return e.name;
    }
    return "?";
  }
  constexpr std::optional<E> Parse(std::string_view name) const {
    for (const auto& e : entries) {
      if (e.name == name) return e.value;
    }
    return std::nullopt;
  }
  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    for (const auto& e : entries) names.emplace_back(e.name);
    return names;
  }
  // "a, b, c": for messages.
  std::string List() const {
    std::string list;
    for (const auto& e : entries) list += (list.empty() ? "" : ", ") + std::string(e.name);
    return list;
  }
};

}  // namespace roomslam
