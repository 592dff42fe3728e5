// TIME, type codes, fault record and clock (iec_types.hpp, iec_runtime.hpp).
#include <climits>
#include <cmath>
#include <thread>
#include <type_traits>

#include "support_test.hpp"

using namespace iec;

namespace {
constexpr TIME kMax{INT64_MAX};
constexpr TIME kMin{INT64_MIN};
} // namespace

// ---- static properties ----------------------------------------------------------------------
static_assert(std::is_same<BOOL, bool>::value && std::is_same<SINT, std::int8_t>::value &&
                  std::is_same<INT, std::int16_t>::value && std::is_same<DINT, std::int32_t>::value &&
                  std::is_same<LINT, std::int64_t>::value && std::is_same<USINT, std::uint8_t>::value &&
                  std::is_same<UINT, std::uint16_t>::value && std::is_same<UDINT, std::uint32_t>::value &&
                  std::is_same<ULINT, std::uint64_t>::value && std::is_same<BYTE, std::uint8_t>::value &&
                  std::is_same<WORD, std::uint16_t>::value && std::is_same<DWORD, std::uint32_t>::value &&
                  std::is_same<LWORD, std::uint64_t>::value && std::is_same<REAL, float>::value &&
                  std::is_same<LREAL, double>::value,
              "type aliases");
static_assert(std::is_trivially_copyable<TIME>::value, "TIME trivially copyable");
static_assert(std::is_standard_layout<TIME>::value, "TIME standard layout");
static_assert(!std::is_same<TIME, LINT>::value && !std::is_convertible<LINT, TIME>::value, "TIME distinct");
static_assert(TIME{}.ns == 0, "TIME value-initialises to 0");
static_assert(ms(1500) == TIME{1500000000}, "ms");
static_assert(ns(7) == TIME{7}, "ns");
static_assert(us(3) == TIME{3000}, "us");
static_assert(ms(1) + ms(2) == ms(3) && ms(5) - ms(7) == ms(-2) && -ms(4) == ms(-4), "TIME +-");
static_assert(ms(2) * 3 == ms(6) && 3 * ms(2) == ms(6), "TIME * int");
static_assert(ms(1) < ms(2) && ms(2) <= ms(2) && ms(3) > ms(2) && ms(3) >= ms(3) && ms(1) != ms(2), "TIME cmp");
static_assert(type_name(TypeCode::LREAL)[0] == 'L', "type_name constexpr");

TEST_F(Support, TimeArithmeticWraps) {
  EXPECT_EQ(kMax + ns(1), kMin);
  EXPECT_EQ(kMin - ns(1), kMax);
  EXPECT_EQ(-kMin, kMin);
  EXPECT_EQ(kMax * 2, ns(-2));
  EXPECT_EQ(kMin * -1, kMin);
  EXPECT_EQ(ms(INT64_MAX), TIME{static_cast<std::int64_t>(static_cast<std::uint64_t>(INT64_MAX) * 1000000u)});
  TIME t = ms(1);
  t += ms(2);
  EXPECT_EQ(t, ms(3));
  t -= ms(5);
  EXPECT_EQ(t, ms(-2));
  EXPECT_NO_FAULT();
}

TEST_F(Support, TimeMulDivReal) {
  EXPECT_EQ(ms(100) * 2.5, ms(250));
  EXPECT_EQ(0.5 * ms(3), us(1500));
  EXPECT_EQ(ns(3) * 0.5, ns(2)); // 1.5 ns: ties to even
  EXPECT_EQ(ns(5) * 0.5, ns(2)); // 2.5 ns -> 2
  EXPECT_EQ(ms(1) * 2.0f, ms(2));
  EXPECT_EQ(ms(100) / 4, ms(25));
  EXPECT_EQ(ms(-7) / 2, us(-3500));
  EXPECT_EQ(ns(-7) / 2, ns(-3)); // toward zero
  EXPECT_EQ(ms(100) / 2.5, ms(40));
  EXPECT_EQ(kMin / -1, kMin);
  EXPECT_EQ(kMin / static_cast<ULINT>(1ull << 63), ns(-1));
  EXPECT_EQ(kMax / static_cast<ULINT>(UINT64_MAX), ns(0));
  EXPECT_EQ(ms(10) / static_cast<UINT>(4), us(2500));
  EXPECT_NO_FAULT();
}

TEST_F(Support, TimeFaults) {
  EXPECT_EQ(ms(5) / 0, TIME{0});
  EXPECT_FAULT(Fault::DivisionByZero);
  EXPECT_EQ(ms(5) / 0.0, TIME{0});
  EXPECT_FAULT(Fault::DivisionByZero);
  EXPECT_EQ(ms(5) * std::nan(""), TIME{0});
  EXPECT_FAULT(Fault::ConversionOverflow);
  EXPECT_EQ(kMax * 2.0, kMax);
  EXPECT_FAULT(Fault::ConversionOverflow);
  EXPECT_EQ(ms(-1) * HUGE_VAL, kMin);
  EXPECT_FAULT(Fault::ConversionOverflow);
  EXPECT_EQ(ms(1) / 1e-300, kMax);
  EXPECT_FAULT(Fault::ConversionOverflow);
  // div_time / mul_time report the call site.
  const int line = __LINE__; const TIME q = div_time(ms(1), 0);
  EXPECT_EQ(q, TIME{0});
  EXPECT_EQ(fault_state().line, line);
  EXPECT_STREQ(fault_state().file, __FILE__);
  clear_faults();
  const int line2 = __LINE__; (void)mul_time(ms(1), INFINITY);
  EXPECT_EQ(fault_state().line, line2);
  EXPECT_FAULT(Fault::ConversionOverflow);
  // ... and so do the operators (the right operand's conversion captures the call site).
  const int line3 = __LINE__; const TIME q3 = ms(1) / static_cast<ULINT>(0);
  EXPECT_EQ(q3, TIME{0});
  EXPECT_EQ(fault_state().line, line3);
  EXPECT_STREQ(fault_state().file, __FILE__);
  EXPECT_FAULT(Fault::DivisionByZero);
  const int line4 = __LINE__; (void)(ms(1) * std::nan(""));
  EXPECT_EQ(fault_state().line, line4);
  EXPECT_FAULT(Fault::ConversionOverflow);
  const int line5 = __LINE__; (void)(std::nan("") * ms(1));
  EXPECT_EQ(fault_state().line, line5);
  EXPECT_FAULT(Fault::ConversionOverflow);
  TIME d = ms(9);
  d /= 3;
  EXPECT_EQ(d, ms(3));
  const int line6 = __LINE__; d /= 0.0f;
  EXPECT_EQ(d, TIME{0});
  EXPECT_EQ(fault_state().line, line6);
  EXPECT_FAULT(Fault::DivisionByZero);
}

TEST_F(Support, TypeNames) {
  const std::pair<TypeCode, const char*> all[] = {
      {TypeCode::BOOL, "BOOL"},   {TypeCode::SINT, "SINT"},   {TypeCode::INT, "INT"},     {TypeCode::DINT, "DINT"},
      {TypeCode::LINT, "LINT"},   {TypeCode::USINT, "USINT"}, {TypeCode::UINT, "UINT"},   {TypeCode::UDINT, "UDINT"},
      {TypeCode::ULINT, "ULINT"}, {TypeCode::BYTE, "BYTE"},   {TypeCode::WORD, "WORD"},   {TypeCode::DWORD, "DWORD"},
      {TypeCode::LWORD, "LWORD"}, {TypeCode::REAL, "REAL"},   {TypeCode::LREAL, "LREAL"}, {TypeCode::TIME, "TIME"},
      {TypeCode::STRING, "STRING"}, {TypeCode::DATE, "DATE"},   {TypeCode::TOD, "TOD"},     {TypeCode::DT, "DT"},
      {TypeCode::WSTRING, "WSTRING"}};
  // the codes are numbers in .dplc files and RETAIN copies: appended, never renumbered
  EXPECT_EQ(static_cast<int>(TypeCode::STRING), 16);
  EXPECT_EQ(static_cast<int>(TypeCode::DATE), 17);
  EXPECT_EQ(static_cast<int>(TypeCode::WSTRING), 20);
  EXPECT_EQ(kLastTypeCode, TypeCode::WSTRING);
  for (const auto& p : all) EXPECT_STREQ(type_name(p.first), p.second);
  EXPECT_STREQ(type_name(static_cast<TypeCode>(200)), "?");
}

TEST_F(Support, FaultRecordsFirstAndCounts) {
  EXPECT_EQ(fault_state().first, Fault::None);
  EXPECT_EQ(fault_state().file, nullptr);
  raise_fault(Fault::User, "a.st", 10);
  raise_fault(Fault::DivisionByZero, "b.st", 20);
  raise_fault(Fault::IndexOutOfRange);
  EXPECT_EQ(fault_state().first, Fault::User);
  EXPECT_STREQ(fault_state().file, "a.st");
  EXPECT_EQ(fault_state().line, 10);
  EXPECT_EQ(fault_state().count, 3u);
  raise_fault(Fault::None); // ignored
  EXPECT_EQ(fault_state().count, 3u);
  clear_faults();
  EXPECT_EQ(fault_state().first, Fault::None);
  EXPECT_EQ(fault_state().count, 0u);
  EXPECT_EQ(fault_state().file, nullptr);
  EXPECT_EQ(fault_state().line, 0);
  const int line = __LINE__; raise_fault(Fault::User);
  EXPECT_EQ(fault_state().line, line);
  EXPECT_STREQ(fault_state().file, __FILE__);
  // The count saturates instead of wrapping to 0 (which would re-arm "first").
  fault_state().count = 0xFFFFFFFFu;
  raise_fault(Fault::DivisionByZero);
  EXPECT_EQ(fault_state().count, 0xFFFFFFFFu);
  EXPECT_EQ(fault_state().first, Fault::User);
}

TEST_F(Support, Clock) {
  EXPECT_EQ(now(), TIME{0});
  set_now(ms(1000));
  EXPECT_EQ(now(), ms(1000));
  advance_time(ms(1));
  EXPECT_EQ(now(), ms(1001));
  advance_time(ms(-2));
  EXPECT_EQ(now(), ms(999));
  set_now(kMax);
  advance_time(ns(1));
  EXPECT_EQ(now(), kMin);
}

TEST_F(Support, ClockAndFaultsAreThreadLocal) {
  set_now(ms(5));
  raise_fault(Fault::User, "main.st", 1);
  TIME other_now_at_start{-1};
  unsigned other_count_at_start = 99;
  TIME other_now_after{};
  Fault other_first_after = Fault::None;
  std::thread th([&] {
    other_now_at_start = now();
    other_count_at_start = fault_state().count;
    set_now(ms(77));
    advance_time(ms(1));
    raise_fault(Fault::DivisionByZero, "task2.st", 2);
    (void)div<INT>(1, 0);
    other_now_after = now();
    other_first_after = fault_state().first;
  });
  th.join();
  EXPECT_EQ(other_now_at_start, TIME{0});
  EXPECT_EQ(other_count_at_start, 0u);
  EXPECT_EQ(other_now_after, ms(78));
  EXPECT_EQ(other_first_after, Fault::DivisionByZero);
  // The main thread's state is untouched.
  EXPECT_EQ(now(), ms(5));
  EXPECT_EQ(fault_state().first, Fault::User);
  EXPECT_EQ(fault_state().count, 1u);
  EXPECT_STREQ(fault_state().file, "main.st");
}
