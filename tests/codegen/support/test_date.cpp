// DATE / TOD / DT (iec_date.hpp) and their text form (iec_convert.hpp), against the C library's
// calendar (gmtime_r, an independent implementation) on many random instants, before and after 1970.
#include <ctime>
#include <random>
#include <string>

#include "support_test.hpp"

using namespace iec;

namespace {
constexpr std::int64_t kSec = 1000000000;

std::string text(const StringResult& s) { return std::string(s.data(), s.len()); }

std::string gm(std::int64_t seconds, const char* fmt) {
  std::time_t t = static_cast<std::time_t>(seconds);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, fmt, &tm);
  return buf;
}
}  // namespace

static_assert(CONCAT_DATE_TOD(DATE{86400 * kSec}, TOD{kSec}) == DT{86401 * kSec}, "");
static_assert(TOD{23 * 3600 * kSec} + TIME{2 * 3600 * kSec} == TOD{3600 * kSec}, "a TOD wraps at midnight");
static_assert(TOD{0} - TIME{1} == TOD{86400 * kSec - 1}, "");
static_assert(DT{5} - DT{7} == TIME{-2}, "");

TEST(Date, TextAndPartsMatchTheCLibraryCalendar) {
  std::mt19937_64 rng(20261220);
  // 1678..2261 is what 64-bit ns since 1970 holds; stay a day inside it.
  std::uniform_int_distribution<std::int64_t> secs(-9'200'000'000LL, 9'200'000'000LL);
  for (int i = 0; i < 20000; ++i) {
    const std::int64_t s = secs(rng);
    const DT dt{s * kSec};
    ASSERT_EQ(text(convert<StringResult>(dt)), "DT#" + gm(s, "%Y-%m-%d-%H:%M:%S")) << s;
    ASSERT_EQ(text(convert<StringResult>(convert<DATE>(dt))), "D#" + gm(s, "%Y-%m-%d")) << s;
    ASSERT_EQ(text(convert<StringResult>(convert<TOD>(dt))), "TOD#" + gm(s, "%H:%M:%S")) << s;
    // the parts put together again, and the integer views (days, ms)
    ASSERT_EQ(CONCAT_DATE_TOD(convert<DATE>(dt), convert<TOD>(dt)), dt) << s;
    const std::int64_t days = s >= 0 ? s / 86400 : -((-s + 86399) / 86400);
    ASSERT_EQ(convert<LINT>(convert<DATE>(dt)), days) << s;
    ASSERT_EQ(convert<LINT>(dt), s * 1000) << s;
  }
}

TEST(Date, FractionsOfASecondWithoutTrailingZeros) {
  EXPECT_EQ(text(convert<StringResult>(TOD{12 * 3600 * kSec + 500000000})), "TOD#12:00:00.5");
  EXPECT_EQ(text(convert<StringResult>(TOD{1})), "TOD#00:00:00.000000001");
  EXPECT_EQ(text(convert<StringResult>(DT{-1})), "DT#1969-12-31-23:59:59.999999999");
  EXPECT_EQ(convert<DINT>(TOD{45015 * 1000000LL * 1000 + 500 * 1000000LL}), 45015500);
}

// parse_date_text (the parser stc's lexer and deltaplc-runtime share) against the C library's
// calendar: the text gmtime_r gives reads back as the same instant; then the limits and the errors.
TEST(Date, ParseDateTextReadsTheCLibraryCalendarBack) {
  std::mt19937_64 rng(13);
  std::uniform_int_distribution<std::int64_t> secs(-9'200'000'000LL, 9'200'000'000LL);
  auto parse = [](char kind, const std::string& t) { return parse_date_text(kind, t.data(), t.size()); };
  for (int i = 0; i < 20000; ++i) {
    const std::int64_t s = secs(rng);
    const DateText dt = parse('X', gm(s, "%Y-%m-%d-%H:%M:%S"));
    ASSERT_EQ(dt.error, DateTextError::None) << s;
    ASSERT_EQ(dt.ns, s * kSec) << s;
    ASSERT_EQ(dt.used, 19u) << s;
    const DateText d = parse('D', gm(s, "%Y-%m-%d"));
    ASSERT_EQ(d.ns, dt_date(DT{s * kSec}).ns) << s;
    const std::int64_t frac = static_cast<std::int64_t>(rng() % 1000000000);
    const DateText t = parse('T', gm(s, "%H:%M:%S.") + std::to_string(1000000000 + frac).substr(1));
    ASSERT_EQ(t.ns, dt_tod(DT{s * kSec}).ns + frac) << s;
  }
  // the ends of 64-bit ns since 1970, and one ns beyond each
  EXPECT_EQ(parse('X', "2262-04-11-23:47:16.854775807").ns, INT64_MAX);
  EXPECT_EQ(parse('X', "1677-09-21-00:12:43.145224192").ns, INT64_MIN);
  EXPECT_EQ(parse('X', "2262-04-11-23:47:16.854775808").error, DateTextError::Range);
  EXPECT_EQ(parse('X', "1677-09-21-00:12:43.145224191").error, DateTextError::Range);
  EXPECT_EQ(parse('D', "99999999-01-01").error, DateTextError::Range);
  EXPECT_EQ(parse('T', "1_2:3_0:00").ns, (12 * 60 + 30) * 60 * kSec);
  // errors, and where the literal ends
  const DateText feb = parse('D', "2100-02-29");
  EXPECT_EQ(feb.error, DateTextError::Day);
  EXPECT_EQ(feb.days_in_month, 28u);  // 2100 is no leap year, 2000 was
  EXPECT_EQ(parse('D', "2000-02-29").error, DateTextError::None);
  EXPECT_EQ(parse('D', "2024-00-10").error, DateTextError::Month);
  EXPECT_EQ(parse('D', "2024-01").error, DateTextError::ExpectedDate);
  EXPECT_EQ(parse('X', "2024-01-01").error, DateTextError::ExpectedDateTime);
  EXPECT_EQ(parse('T', "12:30").error, DateTextError::ExpectedTime);
  EXPECT_EQ(parse('T', "24:00:00").error, DateTextError::Hour);
  EXPECT_EQ(parse('T', "23:60:00").error, DateTextError::Minute);
  EXPECT_EQ(parse('T', "23:59:60").error, DateTextError::Second);
  EXPECT_EQ(parse('D', "2024-01-31;").used, 10u);
  EXPECT_EQ(parse('T', "12:00:00..").used, 8u);  // a '.' without digits is not a fraction
  EXPECT_STREQ(date_text_error(DateTextError::Hour), "the hour must be 0..23");
}
static_assert(parse_date_text('T', "00:00:01", 8).ns == kSec, "parse_date_text is constexpr");

TEST_F(Support, StringToDateTodDtReadTheLiteralFormBack) {
  // every instant the formatter writes is read back by STRING_TO_*, with or without the prefix
  std::mt19937_64 rng(13);
  std::uniform_int_distribution<std::int64_t> sec(-9000000000LL, 9000000000LL), frac(0, kSec - 1);
  for (int k = 0; k < 2000; ++k) {
    const std::int64_t ns = sec(rng) * kSec + (k % 3 == 0 ? 0 : frac(rng));
    const DT x{ns};
    EXPECT_EQ(convert<DT>(convert<StringResult>(x)), x) << ns;
    const DATE d = dt_date(x);
    EXPECT_EQ(convert<DATE>(convert<StringResult>(d)), d);
    const TOD t = dt_tod(x);
    const std::string body = text(convert<StringResult>(t)).substr(4);  // without 'TOD#'
    EXPECT_EQ(convert<TOD>(body.c_str()), t) << body;
  }
  EXPECT_NO_FAULT();
  EXPECT_EQ(convert<TOD>(" time_of_day#12:30:15.25 "), TOD{(45015 * kSec) + kSec / 4});
  EXPECT_EQ(convert<DATE>("DATE#2024-02-29"), DATE{19782 * 86400 * kSec});
  EXPECT_EQ(convert<DT>("date_and_time#1970-01-01-00:00:01"), DT{kSec});
  EXPECT_EQ(convert<DT>(convert<WSTRING>("DT#1970-01-02-00:00:00")), DT{86400 * kSec});  // WSTRING_TO_DT
  EXPECT_NO_FAULT();
  // malformed: a day that does not exist, the wrong prefix, trailing text, out of range, empty
  for (const char* bad : {"D#2023-02-29", "TOD#2024-01-01", "2024-01-01x", "D#3000-01-01", "", "D#"}) {
    EXPECT_EQ(convert<DATE>(bad), DATE{0}) << bad;
    EXPECT_FAULT(Fault::ConversionOverflow);
  }
  for (const char* bad : {"24:00:00", "12:60:00", "DT#12:00:00", "12:00"}) {
    EXPECT_EQ(convert<TOD>(bad), TOD{0}) << bad;
    EXPECT_FAULT(Fault::ConversionOverflow);
  }
  EXPECT_EQ(convert<DT>("2024-01-01"), DT{0});
  EXPECT_FAULT(Fault::ConversionOverflow);
}

TEST(WString, FunctionsAndConversions) {
  const WSTRING w = u"h\u00E9llo";
  EXPECT_EQ(LEN(w), 5);
  EXPECT_TRUE(CONCAT(w, u" w") == u"h\u00E9llo w");
  EXPECT_TRUE(MID(w, 2, 2) == u"\u00E9l");
  EXPECT_EQ(FIND(w, u"llo"), 3);
  EXPECT_EQ(text(convert<StringResult>(WString<8>(u"\u20ACx\u00E9"))), std::string("?x\xE9"));
  EXPECT_TRUE(convert<WSTRING>(STRING("caf\xE9")) == u"caf\u00E9");
  EXPECT_EQ(convert<INT>(WSTRING(u"-42")), -42);
  EXPECT_TRUE(convert<WSTRING>(static_cast<DINT>(-7)) == u"-7");
  EXPECT_TRUE(WSTRING(u"abc") < WSTRING(u"abd"));
}
