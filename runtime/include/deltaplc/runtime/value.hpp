// deltaplc-runtime: a typed value of one elementary variable, and its text form.
//
// Text forms (parse and print): BOOL TRUE/FALSE (also 1/0); integers in decimal or as based
// literals 2#.., 8#.., 16#.. with '_' between digits, range-checked for the type; REAL/LREAL as
// decimal or exponent literals (inf/nan accepted so that every printed value reads back); TIME as
// an IEC duration T#1h2m3s4ms5us6ns (prefix optional, last component may have a fraction, sign
// allowed: T#-5s); DATE D#2024-02-29, TOD TOD#12:30:15.25, DT DT#2024-02-29-12:30:15 (prefix
// optional, also DATE#, TIME_OF_DAY#, DATE_AND_TIME#; read by the support library's parser, so as
// stc reads literals); STRING as a quoted IEC literal 'it$'s' ($$ $' $N $R $T $L $P $hh) or, unquoted,
// the raw characters; WSTRING as "…" ($$ $" $N $R $T $L $P $hhhh) or, unquoted, UTF-8 text (stored
// as UTF-16 code units). An optional typed-literal prefix (INT#5) must name the variable's type.
// Enumerations (variables whose table entry carries the type's enumerator names): printed as the
// bare enumerator name (Running), or as the number when the value is none of the enumerators;
// parsed from Name, Type#Name or an integer that is one of the enumerators' values.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

#include <stc/iec_date.hpp>
#include <stc/iec_types.hpp>

namespace stc {
struct EnumType;  // stc/iec_meta.hpp
}

namespace deltaplc::runtime {

// Malformed or out-of-range text for a variable's type.
class BadValue : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Storage size of an elementary value in bytes (0 for STRING and WSTRING, whose size depends on
// their capacity).
std::size_t storage_size(iec::TypeCode code) noexcept;
bool is_signed_int(iec::TypeCode code) noexcept;
bool is_unsigned_int(iec::TypeCode code) noexcept;  // USINT..ULINT and BYTE..LWORD
bool is_string(iec::TypeCode code) noexcept;        // STRING, WSTRING
bool is_known(iec::TypeCode code) noexcept;         // one of the codes this runtime knows

class Value {
 public:
  Value() = default;
  // From the storage bits of a non-string type (zero-extended little-endian bytes of the C++ value).
  static Value from_bits(iec::TypeCode code, std::uint64_t bits);
  static Value from_string(std::string text);  // a STRING value
  static Value from_wstring(std::u16string text);  // a WSTRING value (UTF-16 code units)
  // A value of an enumerated type: the bits of its integer base (`code`) and the type's names.
  static Value from_enum(const stc::EnumType* enumeration, iec::TypeCode code, std::uint64_t bits);

  iec::TypeCode code() const noexcept { return code_; }
  std::uint64_t bits() const noexcept { return bits_; }  // non-string only
  const std::string& text() const noexcept { return text_; }  // STRING only
  const std::u16string& wtext() const noexcept { return wtext_; }  // WSTRING only

  bool as_bool() const noexcept { return bits_ != 0; }
  std::int64_t as_int() const noexcept;    // signed integer types, sign-extended
  std::uint64_t as_uint() const noexcept;  // unsigned integer and bit-string types
  double as_real() const noexcept;         // REAL, LREAL
  iec::TIME as_time() const noexcept { return iec::TIME{static_cast<std::int64_t>(bits_)}; }
  std::int64_t as_ns() const noexcept { return static_cast<std::int64_t>(bits_); }  // TIME, DATE, TOD, DT

  const stc::EnumType* enumeration() const noexcept { return enum_; }  // nullptr unless enumerated
  // The enumerator whose value this is; nullptr when not enumerated or none matches.
  const char* enumerator() const noexcept;

  // The IEC text form (iec::to_display: TRUE, 42, 1.5, T#1s500ms, D#2024-02-29, 'abc', "abc";
  // enumerations: the name).
  std::string to_string() const;

  // Compares the value (code, bits, text), not the enumeration it was read with.
  bool operator==(const Value& o) const noexcept {
    return code_ == o.code_ && bits_ == o.bits_ && text_ == o.text_ && wtext_ == o.wtext_;
  }
  bool operator!=(const Value& o) const noexcept { return !(*this == o); }

 private:
  iec::TypeCode code_ = iec::TypeCode::BOOL;
  std::uint64_t bits_ = 0;
  std::string text_;
  std::u16string wtext_;
  const stc::EnumType* enum_ = nullptr;
};

// Parses `text` for a variable of type `code` (capacity: STRING/WSTRING capacity). Throws BadValue with
// the reason, e.g. "300 is out of range for SINT (-128..127)".
Value parse_value(iec::TypeCode code, std::uint32_t capacity, std::string_view text);
// Parses an enumerated value (base type `code`): Name, Type#Name (Type: the enumeration's name or
// `declared_type`, an alias of it) or an integer that is one of its values, case-insensitively.
// Anything else throws BadValue naming the valid enumerators.
Value parse_enum_value(const stc::EnumType& e, iec::TypeCode code, std::string_view text,
                       std::string_view declared_type = {});
// "E_Mode (Idle = 0, Running = 5, Stopped = 6)", for messages.
std::string describe_enumeration(const stc::EnumType& e);

// The C++ storage type of each code, for typed access.
template <class T>
constexpr bool stores_as(iec::TypeCode c) noexcept {
  using iec::TypeCode;
  if constexpr (std::is_same<T, iec::BOOL>::value) return c == TypeCode::BOOL;
  else if constexpr (std::is_same<T, iec::SINT>::value) return c == TypeCode::SINT;
  else if constexpr (std::is_same<T, iec::INT>::value) return c == TypeCode::INT;
  else if constexpr (std::is_same<T, iec::DINT>::value) return c == TypeCode::DINT;
  else if constexpr (std::is_same<T, iec::LINT>::value) return c == TypeCode::LINT;
  else if constexpr (std::is_same<T, iec::USINT>::value) return c == TypeCode::USINT || c == TypeCode::BYTE;
  else if constexpr (std::is_same<T, iec::UINT>::value) return c == TypeCode::UINT || c == TypeCode::WORD;
  else if constexpr (std::is_same<T, iec::UDINT>::value) return c == TypeCode::UDINT || c == TypeCode::DWORD;
  else if constexpr (std::is_same<T, iec::ULINT>::value) return c == TypeCode::ULINT || c == TypeCode::LWORD;
  else if constexpr (std::is_same<T, iec::REAL>::value) return c == TypeCode::REAL;
  else if constexpr (std::is_same<T, iec::LREAL>::value) return c == TypeCode::LREAL;
  else if constexpr (std::is_same<T, iec::TIME>::value) return c == TypeCode::TIME;
  else if constexpr (std::is_same<T, iec::DATE>::value) return c == TypeCode::DATE;
  else if constexpr (std::is_same<T, iec::TOD>::value) return c == TypeCode::TOD;
  else if constexpr (std::is_same<T, iec::DT>::value) return c == TypeCode::DT;
  else if constexpr (std::is_same<T, std::string>::value) return c == TypeCode::STRING;
  else if constexpr (std::is_same<T, std::u16string>::value) return c == TypeCode::WSTRING;
  else return false;
}

}  // namespace deltaplc::runtime
