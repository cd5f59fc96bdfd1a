// The value of an enum field of a received sample (helix.h's C enums: TurnDirection, SimState, SimAction,
// ...). A peer may put any 32-bit value there; in C++, loading a value outside the enum's range through the
// enum type is undefined behaviour (UBSan: "load of value 7, which is not a valid value for type
// 'helix_SimAction'"), so a field is checked through its integer, read from its bytes, never through the
// enum type. Header-only, no DDS call.
#pragma once

#include <cstdint>
#include <cstring>
#include <type_traits>

namespace helix::sdk {

template <class E>
std::int32_t wire_value(const E& field) noexcept {
  static_assert(std::is_enum_v<E> && sizeof(E) == sizeof(std::int32_t), "an IDL enum field (32 bits on the wire)");
  std::int32_t v;
  std::memcpy(&v, &field, sizeof v);
  return v;
}

}  // namespace helix::sdk
