// Text forms of values, direct addresses, durations, the STRING/WSTRING layout and the latency histogram.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../../runtime/src/string_layout.hpp"
#include "deltaplc/runtime/runtime.hpp"
#include "deltaplc/runtime/value.hpp"

namespace rt = deltaplc::runtime;
using iec::TypeCode;

namespace {
std::string round_trip(TypeCode c, const std::string& text, std::uint32_t cap = 80) {
  return rt::parse_value(c, cap, text).to_string();
}
std::string error_of(TypeCode c, const std::string& text, std::uint32_t cap = 80) {
  try {
    rt::parse_value(c, cap, text);
  } catch (const rt::BadValue& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(RuntimeValues, ParsesAndPrintsEveryElementaryType) {
  EXPECT_EQ(round_trip(TypeCode::BOOL, "true"), "TRUE");
  EXPECT_EQ(round_trip(TypeCode::BOOL, "0"), "FALSE");
  EXPECT_EQ(round_trip(TypeCode::BOOL, "BOOL#TRUE"), "TRUE");
  EXPECT_EQ(round_trip(TypeCode::SINT, "-128"), "-128");
  EXPECT_EQ(round_trip(TypeCode::INT, "INT#-3_000"), "-3000");
  EXPECT_EQ(round_trip(TypeCode::DINT, "16#7FFF_FFFF"), "2147483647");
  EXPECT_EQ(round_trip(TypeCode::LINT, "-9223372036854775808"), "-9223372036854775808");
  EXPECT_EQ(round_trip(TypeCode::USINT, "2#1111_0000"), "240");
  EXPECT_EQ(round_trip(TypeCode::UDINT, "8#777"), "511");
  EXPECT_EQ(round_trip(TypeCode::ULINT, "18446744073709551615"), "18446744073709551615");
  EXPECT_EQ(round_trip(TypeCode::WORD, "16#beef"), "48879");
  EXPECT_EQ(round_trip(TypeCode::REAL, "1.5"), "1.5");
  EXPECT_EQ(round_trip(TypeCode::REAL, "0.1"), "0.100000001");
  EXPECT_EQ(round_trip(TypeCode::LREAL, "-2.5E-3"), "-0.0025000000000000001");
  EXPECT_EQ(round_trip(TypeCode::LREAL, "1_000.25"), "1000.25");
  EXPECT_EQ(round_trip(TypeCode::TIME, "T#1s500ms"), "T#1s500ms");
  EXPECT_EQ(round_trip(TypeCode::TIME, "time#1h2m3s4ms5us6ns"), "T#1h2m3s4ms5us6ns");
  EXPECT_EQ(round_trip(TypeCode::TIME, "1.5s"), "T#1s500ms");
  EXPECT_EQ(round_trip(TypeCode::TIME, "T#-5s"), "T#-5s");
  EXPECT_EQ(round_trip(TypeCode::TIME, "T#1d_2h"), "T#1d2h");
  EXPECT_EQ(round_trip(TypeCode::STRING, "'it$'s $$5$N'"), "'it$'s $$5$N'");
  EXPECT_EQ(rt::parse_value(TypeCode::STRING, 80, "'a$41'").text(), "aA");
  EXPECT_EQ(rt::parse_value(TypeCode::STRING, 80, "raw text").text(), "raw text");
  EXPECT_EQ(rt::parse_value(TypeCode::TIME, 0, "T#1.5ms").as_time().ns, 1'500'000);
  EXPECT_EQ(rt::parse_value(TypeCode::INT, 0, " 42 ").as_int(), 42);
}

TEST(RuntimeValues, PrintedValuesReadBackExactly) {
  std::mt19937_64 rng(12345);
  for (int i = 0; i < 2000; ++i) {
    const std::uint64_t bits = rng();
    for (TypeCode c : {TypeCode::SINT, TypeCode::INT, TypeCode::DINT, TypeCode::LINT, TypeCode::USINT, TypeCode::UINT,
                       TypeCode::UDINT, TypeCode::ULINT, TypeCode::LWORD, TypeCode::TIME, TypeCode::LREAL, TypeCode::REAL}) {
      const rt::Value v = rt::Value::from_bits(c, bits);
      if ((c == TypeCode::LREAL && std::isnan(v.as_real())) || (c == TypeCode::REAL && std::isnan(v.as_real()))) continue;
      const rt::Value back = rt::parse_value(c, 0, v.to_string());
      EXPECT_EQ(back, v) << iec::type_name(c) << " " << v.to_string();
    }
  }
  EXPECT_TRUE(std::isinf(rt::parse_value(TypeCode::LREAL, 0, "-inf").as_real()));
  EXPECT_TRUE(std::isnan(rt::parse_value(TypeCode::REAL, 0, "nan").as_real()));
}

TEST(RuntimeValues, MalformedOrOutOfRangeTextIsRejectedWithTheReason) {
  EXPECT_NE(error_of(TypeCode::SINT, "300").find("300 is out of range for SINT (-128..127)"), std::string::npos);
  EXPECT_NE(error_of(TypeCode::USINT, "-1").find("out of range for USINT (0..255)"), std::string::npos);
  EXPECT_NE(error_of(TypeCode::INT, "12abc").find("not a valid INT"), std::string::npos);
  EXPECT_NE(error_of(TypeCode::INT, "DINT#5").find("typed DINT#"), std::string::npos);
  EXPECT_NE(error_of(TypeCode::INT, "3#12").find("base"), std::string::npos);
  EXPECT_NE(error_of(TypeCode::INT, "1__0"), "");
  EXPECT_NE(error_of(TypeCode::INT, ""), "");
  EXPECT_NE(error_of(TypeCode::BOOL, "yes").find("TRUE, FALSE, 1 or 0"), std::string::npos);
  EXPECT_NE(error_of(TypeCode::REAL, "1e39").find("out of range for REAL"), std::string::npos);
  EXPECT_NE(error_of(TypeCode::LREAL, "1e999").find("out of range"), std::string::npos);
  EXPECT_NE(error_of(TypeCode::LREAL, "1.5.2"), "");
  EXPECT_NE(error_of(TypeCode::LREAL, ".5"), "");
  EXPECT_NE(error_of(TypeCode::TIME, "T#5").find("unit"), std::string::npos);
  EXPECT_NE(error_of(TypeCode::TIME, "T#1ms2s").find("largest first"), std::string::npos);
  EXPECT_NE(error_of(TypeCode::TIME, "T#1.5s2ms").find("last component"), std::string::npos);
  EXPECT_NE(error_of(TypeCode::TIME, "T#5x").find("unknown unit 'x'"), std::string::npos);
  EXPECT_NE(error_of(TypeCode::TIME, "T#300000d").find("out of range"), std::string::npos);
  EXPECT_NE(error_of(TypeCode::STRING, "'abc'", 2).find("more than the capacity 2"), std::string::npos);
  EXPECT_NE(error_of(TypeCode::STRING, "'a$q'").find("unknown escape"), std::string::npos);
  EXPECT_NE(error_of(TypeCode::STRING, "'a'b'"), "");
}

TEST(RuntimeValues, DirectAddresses) {
  const rt::IoAddress a = rt::parse_io_address("%IX12.7");
  EXPECT_EQ(a.area, rt::IoArea::Input);
  EXPECT_EQ(a.size, rt::IoSize::Bit);
  EXPECT_EQ(a.byte_offset(), 12u);
  EXPECT_EQ(a.bit, 7);
  EXPECT_EQ(a.to_string(), "%IX12.7");
  EXPECT_EQ(rt::parse_io_address("QW3").byte_offset(), 6u);
  EXPECT_EQ(rt::parse_io_address("md2").byte_offset(), 8u);
  EXPECT_EQ(rt::parse_io_address("QL1").byte_offset(), 8u);
  EXPECT_EQ(rt::parse_io_address("IB5").byte_count(), 1u);
  EXPECT_EQ(rt::parse_io_address("%Q1.2").to_string(), "%QX1.2");
  for (const char* bad : {"", "%", "%Z0", "%IX0.8", "%IX3", "%IW2.1", "%I*", "%IQ1", "%IW", "%IW1x", "%I5"})
    EXPECT_THROW(rt::parse_io_address(bad), std::invalid_argument) << bad;
}

TEST(RuntimeValues, Durations) {
  EXPECT_EQ(rt::parse_duration("20s"), 20'000'000'000LL);
  EXPECT_EQ(rt::parse_duration("1.5s"), 1'500'000'000LL);
  EXPECT_EQ(rt::parse_duration("500ms"), 500'000'000LL);
  EXPECT_EQ(rt::parse_duration("T#1m"), 60'000'000'000LL);
  EXPECT_EQ(rt::parse_duration("250us"), 250'000LL);
  EXPECT_THROW(rt::parse_duration("20"), rt::BadValue);
  EXPECT_THROW(rt::parse_duration("-1s"), rt::BadValue);
  EXPECT_THROW(rt::parse_duration("fast"), rt::BadValue);
  EXPECT_EQ(rt::format_duration(1'500'000'000), "1.500 s");
  EXPECT_EQ(rt::format_duration(250'000), "250.0 us");
}

TEST(RuntimeValues, StringLayoutMatchesTheSupportLibrary) {
  iec::String<7> s;
  s.assign("abc");
  EXPECT_EQ(rt::detail::string_length(&s, 7), 3u);
  EXPECT_EQ(std::string(rt::detail::string_chars(&s), 3), "abc");
  rt::detail::string_assign(&s, 7, "hello!!", 7);
  EXPECT_EQ(s.len(), 7u);
  EXPECT_STREQ(s.c_str(), "hello!!");
  rt::detail::string_assign(&s, 7, "x", 1);
  EXPECT_EQ(s.len(), 1u);
  EXPECT_STREQ(s.c_str(), "x");
  iec::String<300> big;
  big.assign("0123456789");
  EXPECT_EQ(rt::detail::string_length(&big, 300), 10u);
}

TEST(RuntimeValues, DatesAndTimesOfDayInBothDirections) {
  EXPECT_EQ(round_trip(TypeCode::DATE, "D#2024-02-29"), "D#2024-02-29");
  EXPECT_EQ(round_trip(TypeCode::DATE, " date#1970-01-01 "), "D#1970-01-01");
  EXPECT_EQ(round_trip(TypeCode::DATE, "1969-12-31"), "D#1969-12-31");  // the prefix is optional
  EXPECT_EQ(round_trip(TypeCode::TOD, "TOD#12:30:15.25"), "TOD#12:30:15.25");
  EXPECT_EQ(round_trip(TypeCode::TOD, "time_of_day#23:59:59.999_999_999"), "TOD#23:59:59.999999999");
  EXPECT_EQ(round_trip(TypeCode::TOD, "00:00:00"), "TOD#00:00:00");
  EXPECT_EQ(round_trip(TypeCode::DT, "DT#2024-02-29-12:30:15"), "DT#2024-02-29-12:30:15");
  EXPECT_EQ(round_trip(TypeCode::DT, "DATE_AND_TIME#1678-01-01-00:00:00"), "DT#1678-01-01-00:00:00");
  EXPECT_EQ(round_trip(TypeCode::DT, "DT#2262-04-11-23:47:16.854775807"), "DT#2262-04-11-23:47:16.854775807");
  // the bits are ns since 1970 (DATE, DT) or midnight (TOD), as iec::DATE/TOD/DT store them
  EXPECT_EQ(rt::parse_value(TypeCode::DATE, 0, "D#1970-01-02").as_ns(), 86400000000000);
  EXPECT_EQ(rt::parse_value(TypeCode::TOD, 0, "TOD#00:00:01.5").as_ns(), 1500000000);
  EXPECT_EQ(rt::parse_value(TypeCode::DT, 0, "DT#1969-12-31-23:59:59").as_ns(), -1000000000);
  // every printed value reads back: random instants over the whole range
  std::mt19937_64 rng(13);
  for (int i = 0; i < 2000; ++i) {
    const auto ns = static_cast<std::int64_t>(rng());
    const std::int64_t day = iec::detail::floor_div(ns, 86400000000000);
    for (TypeCode c : {TypeCode::DATE, TypeCode::TOD, TypeCode::DT}) {
      const std::int64_t v = c == TypeCode::DATE ? (day > -106752 ? day * 86400000000000 : 0)
                             : c == TypeCode::TOD ? iec::detail::floor_mod(ns, 86400000000000) : ns;
      const rt::Value x = rt::Value::from_bits(c, static_cast<std::uint64_t>(v));
      EXPECT_EQ(rt::parse_value(c, 0, x.to_string()), x) << x.to_string();
    }
  }
}

TEST(RuntimeValues, WideStringsInBothDirections) {
  const rt::Value v = rt::parse_value(TypeCode::WSTRING, 80, "\"Lot $00E4 $\"7$\" $$ $N\"");
  EXPECT_EQ(v.wtext(), u"Lot \u00e4 \"7\" $ \n");
  EXPECT_EQ(v.to_string(), "\"Lot $00E4 $\"7$\" $$ $000A\"");
  EXPECT_EQ(rt::parse_value(TypeCode::WSTRING, 80, v.to_string()), v);
  // unquoted: UTF-8 text, stored as UTF-16 (a code point above U+FFFF takes two code units)
  EXPECT_EQ(rt::parse_value(TypeCode::WSTRING, 80, "Gr\xC3\xBC\xC3\x9F \xF0\x9F\x98\x80").wtext(),
            u"Gr\u00fc\u00df \U0001F600");
  EXPECT_EQ(round_trip(TypeCode::WSTRING, "'single' stays"), "\"'single' stays\"");
  EXPECT_EQ(round_trip(TypeCode::WSTRING, "\"\""), "\"\"");
  EXPECT_EQ(rt::parse_value(TypeCode::WSTRING, 3, "\"abc\"").wtext().size(), 3u);
}

TEST(RuntimeValues, MalformedDatesAndWideStringsAreRejectedWithTheReason) {
  struct Case {
    TypeCode code;
    const char* text;
    std::uint32_t capacity;
    const char* error;
  };
  const Case cases[] = {
      {TypeCode::TOD, "TOD#25:00:00", 80,
       "'TOD#25:00:00' is not a valid TOD: the hour must be 0..23"},
      {TypeCode::TOD, "TOD#12:60:00", 80,
       "'TOD#12:60:00' is not a valid TOD: the minute must be 0..59"},
      {TypeCode::TOD, "TOD#12:30", 80,
       "'TOD#12:30' is not a valid TOD: expected hh:mm:ss (seconds may have a fraction)"},
      {TypeCode::TOD, "TOD#12:00:00x", 80,
       "'TOD#12:00:00x' is not a valid TOD: unexpected 'x'"},
      {TypeCode::DATE, "D#2023-02-29", 80,
       "'D#2023-02-29' is not a valid DATE: the day must be 1..28 in 2023-02"},
      {TypeCode::DATE, "D#2024-13-01", 80,
       "'D#2024-13-01' is not a valid DATE: the month must be 1..12"},
      {TypeCode::DATE, "D#2024-02-29-12:00:00", 80,
       "'D#2024-02-29-12:00:00' is not a valid DATE: unexpected '-12:00:00'"},
      {TypeCode::DATE, "TOD#12:00:00", 80,
       "'TOD#12:00:00' is not a valid DATE: the literal is typed TOD#, the variable is DATE"},
      {TypeCode::DATE, "", 80,
       "'' is not a valid DATE: empty value"},
      {TypeCode::DT, "DT#2024-02-29", 80,
       "'DT#2024-02-29' is not a valid DT: expected YYYY-MM-DD-hh:mm:ss"},
      {TypeCode::DT, "DT#2300-01-01-00:00:00", 80,
       "DT#2300-01-01-00:00:00 is out of range for DT (outside the years 1678..2262 that stc represents)"},
      {TypeCode::DATE, "D#1600-01-01", 80,
       "D#1600-01-01 is out of range for DATE (outside the years 1678..2262 that stc represents)"},
      {TypeCode::WSTRING, "\"a$Q\"", 80,
       "'\"a$Q\"' is not a valid WSTRING: unknown escape '$Q' (a code unit is $ and four hex digits)"},
      {TypeCode::WSTRING, "\"a$00E\"", 80,
       "'\"a$00E\"' is not a valid WSTRING: unknown escape '$0' (a code unit is $ and four hex digits)"},
      {TypeCode::WSTRING, "\"x\"y\"", 80,
       "'\"x\"y\"' is not a valid WSTRING: a double quote inside a quoted WSTRING must be written $\""},
      {TypeCode::WSTRING, "\"x$\"", 80,
       "'\"x$\"' is not a valid WSTRING: '$' at the end of the string"},
      {TypeCode::WSTRING, "ab\xC3", 80,
       "'ab\xC3' is not a valid WSTRING: byte 2 is not valid UTF-8"},
      {TypeCode::WSTRING, "\xED\xA0\x80", 80,
       "'\xED\xA0\x80' is not a valid WSTRING: byte 0 is not valid UTF-8"},
      {TypeCode::WSTRING, "\"abcd\"", 3,
       "'\"abcd\"' has 4 characters, more than the capacity 3"},
      {TypeCode::WSTRING, "\"abc", 80,
       "'\"abc' is not a valid WSTRING: the quoted text has no closing \""},
      {TypeCode::WSTRING, "\"", 80,
       "'\"' is not a valid WSTRING: the quoted text has no closing \""},
      {TypeCode::STRING, "'abc", 80,
       "''abc' is not a valid STRING: the quoted text has no closing '"},
  };
  for (const Case& c : cases) EXPECT_EQ(error_of(c.code, c.text, c.capacity), c.error) << c.text;
}

TEST(RuntimeValues, WideStringLayoutMatchesTheSupportLibrary) {
  iec::WString<7> s;
  s.assign(u"abc");
  EXPECT_EQ(rt::detail::string_length(&s, 7), 3u);
  rt::detail::wstring_assign(&s, 7, u"h\u00e9llo!!", 7);
  EXPECT_EQ(s.len(), 7u);
  EXPECT_EQ(std::u16string(s.data(), s.len()), u"h\u00e9llo!!");
  EXPECT_EQ(s.data()[7], u'\0');
  rt::detail::wstring_assign(&s, 7, u"x", 1);
  EXPECT_EQ(std::u16string(s.data(), s.len()), u"x");
  EXPECT_EQ(s.data()[1], u'\0');
}

TEST(RuntimeValues, HistogramPercentilesAreWithinTheBucketResolution) {
  rt::LatencyHistogram h;
  EXPECT_EQ(h.percentile(50), 0);
  std::vector<std::int64_t> xs;
  std::mt19937_64 rng(7);
  std::lognormal_distribution<double> dist(9.0, 1.0);  // ~8 us median, long tail
  for (int i = 0; i < 100000; ++i) {
    const auto v = static_cast<std::int64_t>(dist(rng));
    xs.push_back(v);
    h.record(v);
  }
  std::sort(xs.begin(), xs.end());
  auto exact = [&](double p) { return xs[static_cast<std::size_t>(std::ceil(p / 100 * xs.size())) - 1]; };
  for (double p : {1.0, 50.0, 90.0, 99.0, 99.9}) {
    const double e = static_cast<double>(exact(p));
    EXPECT_NEAR(static_cast<double>(h.percentile(p)), e, e * 0.016 + 1) << p;
  }
  EXPECT_EQ(h.min(), xs.front());
  EXPECT_EQ(h.max(), xs.back());
  EXPECT_EQ(h.percentile(100), xs.back());
  EXPECT_EQ(h.count(), xs.size());
  // Exact below 128 ns; the bucket function is monotone and covers the whole int64 range.
  rt::LatencyHistogram small;
  for (int v : {3, 3, 5, 100}) small.record(v);
  EXPECT_EQ(small.percentile(50), 3);
  EXPECT_EQ(small.percentile(75), 5);
  std::size_t prev = 0;
  for (std::int64_t v = 1; v < (std::int64_t{1} << 61); v = v / 2 * 3 + 2) {
    const std::size_t b = rt::LatencyHistogram::bucket_of(v);
    EXPECT_GE(b, prev);
    EXPECT_LE(rt::LatencyHistogram::bucket_low(b), v);
    EXPECT_GT(rt::LatencyHistogram::bucket_low(b) + rt::LatencyHistogram::bucket_width(b), v);
    prev = b;
  }
  EXPECT_LT(rt::LatencyHistogram::bucket_of(INT64_MAX), rt::LatencyHistogram::kBuckets);
}

TEST(RuntimeValues, HistogramMergeEqualsRecordingEverything) {
  rt::LatencyHistogram a, b, all;
  for (int i = 0; i < 1000; ++i) {
    const std::int64_t v = (i * 7919) % 100000;
    (i % 3 ? a : b).record(v);
    all.record(v);
  }
  a.merge(b);
  EXPECT_EQ(a.count(), all.count());
  EXPECT_EQ(a.min(), all.min());
  EXPECT_EQ(a.max(), all.max());
  EXPECT_DOUBLE_EQ(a.mean(), all.mean());
  for (double p : {10.0, 50.0, 99.0}) EXPECT_EQ(a.percentile(p), all.percentile(p));
  rt::LatencyHistogram empty;
  empty.merge(b);
  EXPECT_EQ(empty.min(), b.min());
}
