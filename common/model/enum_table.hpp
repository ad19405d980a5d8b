#pragma once
// One table per enumeration: each value beside the name that scenario files, reports and logs
// use. Names, the scenario loader's choices and the wire's range checks all come from the table,
// so a new value is one row (and the enumerator it names).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace uavcov {

template <typename E>
struct EnumName {
  E value;
  const char* name;
};

// Specialised beside each enumeration with `static constexpr std::array table`, one row per
// value, in the order of the values (0, 1, 2, ...), which enum_table_is_dense checks.
template <typename E>
struct EnumTable;

template <typename E>
constexpr bool enum_table_is_dense() {
  std::size_t i = 0;
  for (const auto& row : EnumTable<E>::table) {
    if (static_cast<std::size_t>(row.value) != i++) return false;
  }
  return true;
}

template <typename E>
constexpr std::size_t enum_count() {
  static_assert(enum_table_is_dense<E>(), "an enumeration's table lists every value in order");
  return EnumTable<E>::table.size();
}

template <typename E>
constexpr const char* enum_name(E value) {
  const auto index = static_cast<std::size_t>(value);
  return index < enum_count<E>() ? EnumTable<E>::table[index].name : "?";
}

template <typename E>
std::optional<E> parse_enum(std::string_view name) {
  for (const auto& row : EnumTable<E>::table) {
    if (name == row.name) return row.value;
  }
  return std::nullopt;
}

// The value whose underlying number is `raw` (as the wire carries it), if there is one.
template <typename E>
constexpr std::optional<E> enum_from_number(std::uint64_t raw) {
  if (raw >= enum_count<E>()) return std::nullopt;
  return EnumTable<E>::table[raw].value;
}

// "one of a | b | c", for error messages.
template <typename E>
std::string enum_choices() {
  std::string out = "one of ";
  for (std::size_t i = 0; i < enum_count<E>(); ++i) {
    if (i > 0) out += " | ";
    out += EnumTable<E>::table[i].name;
  }
  return out;
}

}  // namespace uavcov
