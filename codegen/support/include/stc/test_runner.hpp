// The runner behind `stc test`: each TEST block is a function; assertions record failures with the
// .st file and line, both values and the test's name. Output ends with `N passed, N failed`.
#pragma once
#include <setjmp.h>
#include <signal.h>
#include <sys/time.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <string>
#include <type_traits>

#include "stc/iec.hpp"

namespace stc {

enum class Cmp { Eq, Neq, Gt, Lt, Ge, Le };

class TestContext {
 public:
  TestContext(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
      if (std::strcmp(argv[i], "-v") == 0) verbose_ = true;
      else if (std::strncmp(argv[i], "--timeout=", 10) == 0) timeout_s_ = std::atof(argv[i] + 10);
      else filter_ = argv[i];
  }

  bool failed() const { return current_failed_; }

  template <class F>
  void run(const char* name, const char* file, int line, F fn) {
    if (!filter_.empty() && std::string(name).find(filter_) == std::string::npos) return;
    current_ = name;
    current_failed_ = false;
    iec::set_now(iec::TIME{0});
    iec::clear_faults();
    // A per-test limit on CPU time (not wall time: a loaded machine must not fail a test): a
    // `WHILE TRUE` fails its test and the run goes on with the next one. The test's state is left
    // behind (ST locals are plain values; each test starts from fresh ones).
    if (sigsetjmp(timeout_jump(), 1) == 0) {
      arm(timeout_s_);
      fn(*this);
      arm(0);
    } else {
      current_failed_ = true;
      std::printf("%s:%d: failure in test '%s': it ran longer than the time limit of %g s of CPU time "
                  "(stc test --timeout SECONDS)\n", file, line, name, timeout_s_);
    }
    const iec::FaultState& fs = iec::fault_state();
    if (fs.count > 0 && verbose_)
      std::printf("  note: %u runtime fault(s) in '%s', first at %s:%d\n", fs.count, name, fs.file ? fs.file : "?",
                  fs.line);
    if (current_failed_) {
      ++failed_;
      std::printf("[ FAILED ] %s (%s:%d)\n", name, file, line);
    } else {
      ++passed_;
      if (verbose_) std::printf("[     OK ] %s\n", name);
    }
    std::fflush(stdout);
  }

  int finish() {
    std::printf("%d passed, %d failed\n", passed_, failed_);
    return failed_ == 0 ? 0 : 1;
  }

  bool check_bool(bool expected, bool actual, const char* text, const char* file, int line, const char* msg) {
    if (expected == actual) return true;
    fail(file, line, std::string(expected ? "ASSERT_TRUE(" : "ASSERT_FALSE(") + text + ")", "", "", msg);
    return false;
  }

  template <class A, class B>
  bool check(Cmp op, const A& a, const B& b, const char* ta, const char* tb, const char* file, int line,
             const char* msg) {
    bool ok = false;
    switch (op) {
      case Cmp::Eq: ok = a == b; break;
      case Cmp::Neq: ok = !(a == b); break;
      case Cmp::Gt: ok = a > b; break;
      case Cmp::Lt: ok = a < b; break;
      case Cmp::Ge: ok = a >= b; break;
      case Cmp::Le: ok = a <= b; break;
    }
    if (ok) return true;
    static const char* names[] = {"ASSERT_EQ", "ASSERT_NEQ", "ASSERT_GT", "ASSERT_LT", "ASSERT_GE", "ASSERT_LE"};
    fail(file, line, std::string(names[static_cast<int>(op)]) + "(" + ta + ", " + tb + ")", show(a), show(b), msg);
    return false;
  }

  template <class T>
  bool check_near(const T& a, const T& b, const T& tol, const char* ta, const char* tb, const char* file, int line,
                  const char* msg) {
    double d = std::fabs(static_cast<double>(a) - static_cast<double>(b));
    if (d <= static_cast<double>(tol)) return true;  // NaN fails
    char buf[64];
    std::snprintf(buf, sizeof buf, " (difference %.6g > %.6g)", d, static_cast<double>(tol));
    fail(file, line, std::string("ASSERT_NEAR(") + ta + ", " + tb + ")" + buf, show(a), show(b), msg);
    return false;
  }

 private:
  std::string current_;
  std::string filter_;
  double timeout_s_ = 0;  // 0: no limit

  static sigjmp_buf& timeout_jump() {
    static sigjmp_buf env;
    return env;
  }
  static void on_timeout(int) { siglongjmp(timeout_jump(), 1); }
  static void arm(double seconds) {
    struct sigaction sa {};
    sa.sa_handler = &TestContext::on_timeout;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGVTALRM, &sa, nullptr);
    itimerval tv{};
    tv.it_value.tv_sec = static_cast<time_t>(seconds);
    tv.it_value.tv_usec = static_cast<suseconds_t>((seconds - static_cast<double>(tv.it_value.tv_sec)) * 1e6);
    setitimer(ITIMER_VIRTUAL, &tv, nullptr);  // user CPU time of this process; 0 disarms
  }
  bool verbose_ = false;
  bool current_failed_ = false;
  int passed_ = 0, failed_ = 0;

  template <class T>
  static std::string show(const T& v) {
    if constexpr (std::is_enum<T>::value) return std::to_string(static_cast<long long>(v));
    else return iec::to_display(v);
  }

  void fail(const char* file, int line, const std::string& what, const std::string& a, const std::string& b,
            const char* msg) {
    current_failed_ = true;
    std::printf("%s:%d: failure in test '%s': %s", file, line, current_.c_str(), what.c_str());
    if (!a.empty() || !b.empty()) std::printf("\n    left:  %s\n    right: %s", a.c_str(), b.c_str());
    if (msg && *msg) std::printf("\n    message: %s", msg);
    std::printf("\n");
  }
};

}  // namespace stc
