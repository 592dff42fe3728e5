// The storage of iec::String<N> / iec::WString<N> as the runtime sees it through a void*: the length
// (std::size_t), then N + 1 characters (char / char16_t), NUL-terminated
// (codegen/support/include/stc/iec_string.hpp). Checked by the static_asserts below and by
// tests/runtime (runtime_values_test: StringLayout, WStringLayout).
#pragma once

#include <cstddef>
#include <cstring>
#include <type_traits>

#include <stc/iec_string.hpp>

namespace deltaplc::runtime::detail {

static_assert(std::is_standard_layout<iec::String<7>>::value, "iec::String must be standard layout");
static_assert(sizeof(iec::String<7>) == sizeof(std::size_t) + 8, "iec::String<N> is {size_t n; char buf[N + 1];}");
static_assert(sizeof(iec::String<15>) == sizeof(std::size_t) + 16, "iec::String<N> is {size_t n; char buf[N + 1];}");
static_assert(std::is_standard_layout<iec::WString<7>>::value, "iec::WString must be standard layout");
static_assert(sizeof(iec::WString<3>) == sizeof(std::size_t) + 8, "iec::WString<N> is {size_t n; char16_t buf[N + 1];}");
static_assert(sizeof(iec::WString<7>) == sizeof(std::size_t) + 16, "iec::WString<N> is {size_t n; char16_t buf[N + 1];}");

inline std::size_t string_length(const void* s, std::size_t capacity) noexcept {
  std::size_t n;
  std::memcpy(&n, s, sizeof n);
  return n < capacity ? n : capacity;
}
inline const char* string_chars(const void* s) noexcept {
  return static_cast<const char*>(s) + sizeof(std::size_t);
}
// The bytes of a WSTRING's code units (read with memcpy: the live storage is char16_t).
inline const char* wstring_bytes(const void* s) noexcept { return string_chars(s); }
// Assigns n characters (n <= capacity, checked by the caller).
inline void string_assign(void* s, std::size_t capacity, const char* p, std::size_t n) noexcept {
  if (n > capacity) n = capacity;
  char* buf = static_cast<char*>(s) + sizeof(std::size_t);
  std::memcpy(buf, p, n);
  buf[n] = '\0';
  std::memcpy(s, &n, sizeof n);
}

// Assigns n code units (n <= capacity, checked by the caller) from their bytes (2 n of them).
inline void wstring_assign(void* s, std::size_t capacity, const void* units, std::size_t n) noexcept {
  if (n > capacity) n = capacity;
  char* buf = static_cast<char*>(s) + sizeof(std::size_t);
  std::memcpy(buf, units, 2 * n);
  std::memset(buf + 2 * n, 0, 2);
  std::memcpy(s, &n, sizeof n);
}

}  // namespace deltaplc::runtime::detail
