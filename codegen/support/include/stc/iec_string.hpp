// stc support library: fixed-capacity STRING and WSTRING and the IEC string functions.
//
// String<N> holds at most N single-byte characters inline (no heap), always NUL-terminated,
// with an explicit length (so '$00' characters survive everything but c_str()). It is
// trivially copyable. STRING is String<80> as in the standard; function results are
// String<254>, the maximum length this implementation supports for results.
// WString<N> (WSTRING) is the same with UTF-16 code units (char16_t): every function below takes
// either kind, one kind per call, and returns that kind. Both are BasicString<C, N>.
//
// Truncation (a value longer than the capacity) raises StringOverflow and keeps the first N
// characters. Invalid positions/lengths raise IndexOutOfRange and are clamped (see each
// function). Nothing here is undefined for any input.
#pragma once

#include <cstddef>
#include <type_traits>

#include "iec_runtime.hpp"
#include "iec_types.hpp"

namespace iec {

constexpr std::size_t STRING_RESULT_LEN = 254;

template <class C, std::size_t N>
struct BasicString;
template <std::size_t N>
using String = BasicString<char, N>;
template <std::size_t N>
using WString = BasicString<char16_t, N>;

namespace detail {
template <class C>
struct View {
  const C* p;
  std::size_t n;
};
using StrView = View<char>;

// strlen, but never reads more than `cap` characters.
template <class C>
constexpr std::size_t strnlen_c(const C* s, std::size_t cap) noexcept {
  std::size_t i = 0;
  if (s == nullptr) return 0;
  while (i < cap && s[i] != '\0') ++i;
  return i;
}
constexpr StrView view(const char* s) noexcept {
  return StrView{s != nullptr ? s : "", strnlen_c(s, static_cast<std::size_t>(-1))};
}
constexpr View<char16_t> view(const char16_t* s) noexcept {
  return View<char16_t>{s != nullptr ? s : u"", strnlen_c(s, static_cast<std::size_t>(-1))};
}
template <class C, std::size_t N>
constexpr View<C> view(const BasicString<C, N>& s) noexcept {
  return View<C>{s.data(), s.len()};
}

// <0, 0, >0 like memcmp + length (bytes compared as unsigned char, WSTRING by code unit).
template <class C>
constexpr int compare(View<C> a, View<C> b) noexcept {
  const std::size_t n = a.n < b.n ? a.n : b.n;
  for (std::size_t i = 0; i < n; ++i) {
    const auto x = static_cast<std::make_unsigned_t<C>>(a.p[i]);
    const auto y = static_cast<std::make_unsigned_t<C>>(b.p[i]);
    if (x != y) return x < y ? -1 : 1;
  }
  return a.n < b.n ? -1 : (a.n > b.n ? 1 : 0);
}

// is_str_arg<S>: a string argument; char_type is its character type.
template <class S>
struct is_str_arg : std::false_type {};
template <class C, std::size_t N>
struct is_str_arg<BasicString<C, N>> : std::true_type {
  using char_type = C;
};
template <class C>
struct is_str_arg_c : std::true_type {
  using char_type = C;
};
template <>
struct is_str_arg<const char*> : is_str_arg_c<char> {};
template <>
struct is_str_arg<char*> : is_str_arg_c<char> {};
template <std::size_t K>
struct is_str_arg<char[K]> : is_str_arg_c<char> {};
template <std::size_t K>
struct is_str_arg<const char[K]> : is_str_arg_c<char> {};
template <>
struct is_str_arg<const char16_t*> : is_str_arg_c<char16_t> {};
template <>
struct is_str_arg<char16_t*> : is_str_arg_c<char16_t> {};
template <std::size_t K>
struct is_str_arg<char16_t[K]> : is_str_arg_c<char16_t> {};
template <std::size_t K>
struct is_str_arg<const char16_t[K]> : is_str_arg_c<char16_t> {};
template <class S>
using str_arg_t = is_str_arg<std::remove_cv_t<std::remove_reference_t<S>>>;
template <class S>
constexpr bool is_str_arg_v = str_arg_t<S>::value;

// Integer argument -> long long, saturating (an unsigned value above LLONG_MAX is "huge").
template <class I>
constexpr long long to_ll(I v) noexcept {
  static_assert(std::is_integral<I>::value, "integer position/length expected");
  if constexpr (std::is_unsigned<I>::value) {
    return static_cast<unsigned long long>(v) > 0x7FFFFFFFFFFFFFFFull ? 0x7FFFFFFFFFFFFFFFll
                                                                      : static_cast<long long>(v);
  } else {
    return static_cast<long long>(v);
  }
}
} // namespace detail

template <class C, std::size_t N>
struct BasicString {
  static_assert(N <= 65535, "String<N>: N up to 65535");
  using char_type = C;

  // -- construction / assignment (copy and copy-assignment stay trivial) --
  constexpr BasicString() noexcept = default;
  // From a NUL-terminated C string (a literal); nullptr gives ''.
  constexpr BasicString(const C* s, const char* file = __builtin_FILE(), int line = __builtin_LINE()) noexcept { // NOLINT
    assign(s, file, line);
  }
  template <std::size_t M>
  constexpr BasicString(const BasicString<C, M>& o, const char* file = __builtin_FILE(), // NOLINT
                        int line = __builtin_LINE()) noexcept {
    assign(o, file, line);
  }
  // From raw bytes (may contain NUL).
  static constexpr BasicString from_bytes(const C* p, std::size_t n, const char* file = __builtin_FILE(),
                                          int line = __builtin_LINE()) noexcept {
    BasicString r;
    r.assign_bytes(p, n, file, line);
    return r;
  }

  constexpr BasicString& operator=(const C* s) noexcept {
    assign(s);
    return *this;
  }
  template <std::size_t M>
  constexpr BasicString& operator=(const BasicString<C, M>& o) noexcept {
    assign(o);
    return *this;
  }

  // The assign() forms take the call site for the StringOverflow fault.
  constexpr void assign(const C* s, const char* file = __builtin_FILE(), int line = __builtin_LINE()) noexcept {
    assign_bytes(s, detail::strnlen_c(s, N + 1), file, line);  // (nullptr: '')
  }
  template <std::size_t M>
  constexpr void assign(const BasicString<C, M>& o, const char* file = __builtin_FILE(),
                        int line = __builtin_LINE()) noexcept {
    assign_bytes(o.data(), o.len(), file, line);
  }
  // Copies n characters (the source may overlap this string's own buffer); truncates to N.
  constexpr void assign_bytes(const C* p, std::size_t n, const char* file = __builtin_FILE(),
                              int line = __builtin_LINE()) noexcept {
    if (p == nullptr) n = 0;
    if (n > N) {
      raise_fault(Fault::StringOverflow, file, line);
      n = N;
    }
    // Forward copy is correct even for overlap: a source inside buf_ starts at or after it.
    for (std::size_t i = 0; i < n; ++i) buf_[i] = p[i];
    n_ = n;
    buf_[n_] = C(0);
  }

  // -- access --
  // (Clamped so that even a corrupted object, e.g. copied from garbage memory, is never read
  // past its buffer; this also tells the optimiser the bound.)
  constexpr std::size_t len() const noexcept { return n_ < N ? n_ : N; }
  static constexpr std::size_t capacity() noexcept { return N; }
  constexpr const C* c_str() const noexcept { return buf_; }
  constexpr const C* data() const noexcept { return buf_; }
  constexpr C* data() noexcept { return buf_; }
  constexpr bool empty() const noexcept { return n_ == 0; }

  // -- building (used by the string functions; truncation returns false, no fault) --
  constexpr void clear() noexcept {
    n_ = 0;
    buf_[0] = C(0);
  }
  constexpr bool append(const C* p, std::size_t n) noexcept {
    if (n_ > N) n_ = N;
    const std::size_t room = N - n_;
    const bool ok = n <= room;
    const std::size_t k = ok ? n : room; // (a select, not a branch: keeps g++'s
                                         // -Wstringop-overread from seeing a long copy path)
    for (std::size_t i = 0; i < k; ++i) buf_[n_ + i] = p[i];
    n_ += k;
    buf_[n_] = C(0);
    return ok;
  }
  constexpr bool push_back(C c) noexcept { return append(&c, 1); }

 private:
  std::size_t n_ = 0;
  C buf_[N + 1] = {};
};

using STRING = String<80>;
using WSTRING = WString<80>;
using StringResult = String<STRING_RESULT_LEN>;
template <class C>
using BasicResult = BasicString<C, STRING_RESULT_LEN>;
namespace detail {
// The result of a string function: a STRING or a WSTRING of 254 characters, as its first argument.
template <class S>
using result_t = BasicResult<typename str_arg_t<S>::char_type>;
}  // namespace detail

static_assert(std::is_trivially_copyable<STRING>::value, "String must be trivially copyable");

// --- comparisons (lexicographic on unsigned bytes, then length) --------------------------------
#define STC_STRING_CMP_OP(op)                                                               \
  template <class C, std::size_t N, std::size_t M>                                           \
  constexpr bool operator op(const BasicString<C, N>& a, const BasicString<C, M>& b) noexcept { \
    return detail::compare(detail::view(a), detail::view(b)) op 0;                            \
  }                                                                                          \
  template <class C, std::size_t N>                                                          \
  constexpr bool operator op(const BasicString<C, N>& a, const C* b) noexcept {               \
    return detail::compare(detail::view(a), detail::view(b)) op 0;                            \
  }                                                                                          \
  template <class C, std::size_t N>                                                          \
  constexpr bool operator op(const C* a, const BasicString<C, N>& b) noexcept {               \
    return detail::compare(detail::view(a), detail::view(b)) op 0;                            \
  }
STC_STRING_CMP_OP(==)
STC_STRING_CMP_OP(!=)
STC_STRING_CMP_OP(<)
STC_STRING_CMP_OP(<=)
STC_STRING_CMP_OP(>)
STC_STRING_CMP_OP(>=)
#undef STC_STRING_CMP_OP

// --- string functions (IEC 61131-3, 3rd ed., Table 29) -----------------------------------------
// Arguments may be String<N> of any N or C strings (literals). Positions P are 1-based.

// LEN(IN): number of characters.
template <class S, std::enable_if_t<detail::is_str_arg_v<S>, int> = 0>
constexpr INT LEN(const S& s) noexcept {
  const std::size_t n = detail::view(s).n;
  return static_cast<INT>(n > 32767u ? 32767u : n);
}

namespace detail {
// Result from a slice of a view; raises StringOverflow if longer than 254 characters.
template <class C>
constexpr BasicResult<C> slice(View<C> v, std::size_t pos, std::size_t n, const char* file, int line) noexcept {
  BasicResult<C> r;
  if (!r.append(v.p + pos, n)) raise_fault(Fault::StringOverflow, file, line);
  return r;
}
// Length argument: negative -> IndexOutOfRange and 0.
template <class I>
constexpr std::size_t length_arg(I l, const char* file, int line) noexcept {
  const long long v = to_ll(l);
  if (v < 0) {
    raise_fault(Fault::IndexOutOfRange, file, line);
    return 0;
  }
  return static_cast<std::size_t>(v);
}
// Position argument for MID/DELETE/REPLACE: valid P is 1..LEN+1 (LEN+1 = the empty range at
// the end). P < 1 -> fault, P = 1; P > LEN+1 -> fault, P = LEN+1. Returns a 0-based index.
template <class I>
constexpr std::size_t pos_arg(I p, std::size_t len, const char* file, int line) noexcept {
  const long long v = to_ll(p);
  if (v < 1) {
    raise_fault(Fault::IndexOutOfRange, file, line);
    return 0;
  }
  if (static_cast<unsigned long long>(v) > static_cast<unsigned long long>(len) + 1u) {
    raise_fault(Fault::IndexOutOfRange, file, line);
    return len;
  }
  return static_cast<std::size_t>(v - 1);
}
} // namespace detail

// LEFT(IN, L): the first L characters. L > LEN(IN) gives IN (no fault, as CODESYS);
// L < 0 raises IndexOutOfRange and gives ''.
template <class S, class I, std::enable_if_t<detail::is_str_arg_v<S>, int> = 0>
constexpr detail::result_t<S> LEFT(const S& s, I l, const char* file = __builtin_FILE(), int line = __builtin_LINE()) noexcept {
  const auto v = detail::view(s);
  std::size_t n = detail::length_arg(l, file, line);
  if (n > v.n) n = v.n;
  return detail::slice(v, 0, n, file, line);
}

// RIGHT(IN, L): the last L characters; same rules as LEFT.
template <class S, class I, std::enable_if_t<detail::is_str_arg_v<S>, int> = 0>
constexpr detail::result_t<S> RIGHT(const S& s, I l, const char* file = __builtin_FILE(), int line = __builtin_LINE()) noexcept {
  const auto v = detail::view(s);
  std::size_t n = detail::length_arg(l, file, line);
  if (n > v.n) n = v.n;
  return detail::slice(v, v.n - n, n, file, line);
}

// MID(IN, L, P): L characters from position P. P outside 1..LEN+1 or L < 0 raise
// IndexOutOfRange (clamped as pos_arg/length_arg); a range past the end is cut silently.
template <class S, class IL, class IP, std::enable_if_t<detail::is_str_arg_v<S>, int> = 0>
constexpr detail::result_t<S> MID(const S& s, IL l, IP p, const char* file = __builtin_FILE(),
                           int line = __builtin_LINE()) noexcept {
  const auto v = detail::view(s);
  std::size_t n = detail::length_arg(l, file, line);
  const std::size_t pos = detail::pos_arg(p, v.n, file, line);
  if (n > v.n - pos) n = v.n - pos;
  return detail::slice(v, pos, n, file, line);
}

namespace detail {
template <class Out>
constexpr void concat_into(Out&, bool&) noexcept {}
template <class Out, class S, class... R>
constexpr void concat_into(Out& r, bool& ok, const S& s, const R&... rest) noexcept {
  static_assert(is_str_arg_v<S>, "CONCAT: string arguments expected");
  static_assert(std::is_same<typename str_arg_t<S>::char_type, typename Out::char_type>::value,
                "CONCAT: STRING and WSTRING do not mix");
  const auto v = view(s);
  if (!r.append(v.p, v.n)) ok = false;
  concat_into(r, ok, rest...);
}
} // namespace detail

// CONCAT(IN1, IN2, ...): any number of strings (>= 1). Truncation at 254 characters raises
// StringOverflow (reported against this header: a variadic function has no call-site
// parameters).
template <class S, class... R, std::enable_if_t<detail::is_str_arg_v<S>, int> = 0>
constexpr detail::result_t<S> CONCAT(const S& s, const R&... rest) noexcept {
  detail::result_t<S> r;
  bool ok = true;
  detail::concat_into(r, ok, s, rest...);
  if (!ok) raise_fault(Fault::StringOverflow);
  return r;
}

// INSERT(IN1, IN2, P): IN2 inserted after the P-th character of IN1 (P = 0: in front).
// P outside 0..LEN(IN1) raises IndexOutOfRange and is clamped to that range.
template <class S1, class S2, class I,
          std::enable_if_t<detail::is_str_arg_v<S1> && detail::is_str_arg_v<S2>, int> = 0>
constexpr detail::result_t<S1> INSERT(const S1& in1, const S2& in2, I p, const char* file = __builtin_FILE(),
                              int line = __builtin_LINE()) noexcept {
  const auto a = detail::view(in1);
  const auto b = detail::view(in2);
  long long pv = detail::to_ll(p);
  if (pv < 0) {
    raise_fault(Fault::IndexOutOfRange, file, line);
    pv = 0;
  } else if (static_cast<unsigned long long>(pv) > a.n) {
    raise_fault(Fault::IndexOutOfRange, file, line);
    pv = static_cast<long long>(a.n);
  }
  const std::size_t pos = static_cast<std::size_t>(pv);
  detail::result_t<S1> r;
  bool ok = r.append(a.p, pos);
  ok = r.append(b.p, b.n) && ok;
  ok = r.append(a.p + pos, a.n - pos) && ok;
  if (!ok) raise_fault(Fault::StringOverflow, file, line);
  return r;
}

// DELETE(IN, L, P): IN without the L characters starting at position P (rules as MID).
template <class S, class IL, class IP, std::enable_if_t<detail::is_str_arg_v<S>, int> = 0>
constexpr detail::result_t<S> DELETE(const S& s, IL l, IP p, const char* file = __builtin_FILE(),
                              int line = __builtin_LINE()) noexcept {
  const auto v = detail::view(s);
  std::size_t n = detail::length_arg(l, file, line);
  const std::size_t pos = detail::pos_arg(p, v.n, file, line);
  if (n > v.n - pos) n = v.n - pos;
  detail::result_t<S> r;
  bool ok = r.append(v.p, pos);
  ok = r.append(v.p + pos + n, v.n - pos - n) && ok;
  if (!ok) raise_fault(Fault::StringOverflow, file, line);
  return r;
}

// REPLACE(IN1, IN2, L, P): L characters of IN1 from position P replaced by IN2 (rules as MID).
template <class S1, class S2, class IL, class IP,
          std::enable_if_t<detail::is_str_arg_v<S1> && detail::is_str_arg_v<S2>, int> = 0>
constexpr detail::result_t<S1> REPLACE(const S1& in1, const S2& in2, IL l, IP p, const char* file = __builtin_FILE(),
                               int line = __builtin_LINE()) noexcept {
  const auto a = detail::view(in1);
  const auto b = detail::view(in2);
  std::size_t n = detail::length_arg(l, file, line);
  const std::size_t pos = detail::pos_arg(p, a.n, file, line);
  if (n > a.n - pos) n = a.n - pos;
  detail::result_t<S1> r;
  bool ok = r.append(a.p, pos);
  ok = r.append(b.p, b.n) && ok;
  ok = r.append(a.p + pos + n, a.n - pos - n) && ok;
  if (!ok) raise_fault(Fault::StringOverflow, file, line);
  return r;
}

// FIND(IN1, IN2): 1-based position of the first occurrence of IN2 in IN1, 0 if there is none
// (and 0 for an empty IN2).
template <class S1, class S2, std::enable_if_t<detail::is_str_arg_v<S1> && detail::is_str_arg_v<S2>, int> = 0>
constexpr INT FIND(const S1& in1, const S2& in2) noexcept {
  const auto a = detail::view(in1);
  const auto b = detail::view(in2);
  if (b.n == 0 || b.n > a.n) return 0;
  for (std::size_t i = 0; i + b.n <= a.n; ++i) {
    std::size_t j = 0;
    while (j < b.n && a.p[i + j] == b.p[j]) ++j;
    if (j == b.n) return static_cast<INT>(i + 1 > 32767 ? 32767 : i + 1);
  }
  return 0;
}

} // namespace iec

// Mixed-capacity strings meet in the larger one (MIN/MAX/LIMIT/MUX/SEL of strings).
namespace std {
template <class C, std::size_t N, std::size_t M>
struct common_type<iec::BasicString<C, N>, iec::BasicString<C, M>> {
  using type = iec::BasicString<C, (N > M ? N : M)>;
};
} // namespace std
