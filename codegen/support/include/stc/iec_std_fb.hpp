// stc support library: the standard function blocks (IEC 61131-3, 3rd ed., 6.6.3.5).
//
// Each FB is a plain struct with the standard's member names and initial values and a
// `void body()` that executes one call. Timers read the task clock iec::now(); in simulated
// time: set_now()/advance_time(), then body().
//
// Members not in the standard (edge memories, start times) end in an underscore, except the
// standard's own `M` of R_TRIG/F_TRIG.
#pragma once

#include <limits>

#include "iec_runtime.hpp"
#include "iec_types.hpp"

namespace iec {

// ---- Bistables (Table 43) ----------------------------------------------------------------------
// SR: set dominant. Q1 := S1 OR (NOT R AND Q1)
struct SR {
  BOOL S1 = false;
  BOOL R = false;
  BOOL Q1 = false;
  void body() noexcept { Q1 = S1 || (!R && Q1); }
};

// RS: reset dominant. Q1 := NOT R1 AND (S OR Q1)
struct RS {
  BOOL S = false;
  BOOL R1 = false;
  BOOL Q1 = false;
  void body() noexcept { Q1 = !R1 && (S || Q1); }
};

// ---- Edge detection (Table 44) ------------------------------------------------------------------
// R_TRIG: Q := CLK AND NOT M; M := CLK. M starts FALSE, so a TRUE CLK on the first call gives
// a one-call pulse.
struct R_TRIG {
  BOOL CLK = false;
  BOOL Q = false;
  BOOL M = false;
  void body() noexcept {
    Q = CLK && !M;
    M = CLK;
  }
};

// F_TRIG: Q := NOT CLK AND NOT M; M := NOT CLK. M starts TRUE, i.e. "previous CLK = FALSE"
// (the initialisation IEC 61131-8 recommends), so a FALSE CLK on the first call gives no pulse.
struct F_TRIG {
  BOOL CLK = false;
  BOOL Q = false;
  BOOL M = true;
  void body() noexcept {
    Q = !CLK && !M;
    M = !CLK;
  }
};

// ---- Counters (Table 45) ---------------------------------------------------------------------------
// CU/CD are rising-edge inputs (edge memory starts FALSE: TRUE on the first call counts).
// Counting stops at the type's limits (PVmax / PVmin) instead of overflowing.
//   CTU : IF R THEN CV := 0 ELSIF CU rises AND CV < PVmax THEN CV := CV + 1; Q := CV >= PV
//   CTD : IF LD THEN CV := PV ELSIF CD rises AND CV > PVmin THEN CV := CV - 1; Q := CV <= 0
//   CTUD: IF R THEN CV := 0 ELSIF LD THEN CV := PV
//         ELSIF NOT (CU rises AND CD rises) THEN
//           IF CU rises AND CV < PVmax THEN CV := CV + 1
//           ELSIF CD rises AND CV > PVmin THEN CV := CV - 1
//         QU := CV >= PV; QD := CV <= 0
template <class T>
struct CTU_T {
  BOOL CU = false;
  BOOL R = false;
  T PV = 0;
  BOOL Q = false;
  T CV = 0;
  BOOL CU_M_ = false;
  void body() noexcept {
    const bool up = CU && !CU_M_;
    CU_M_ = CU;
    if (R) CV = 0;
    else if (up && CV < std::numeric_limits<T>::max()) CV = static_cast<T>(CV + 1);
    Q = CV >= PV;
  }
};

template <class T>
struct CTD_T {
  BOOL CD = false;
  BOOL LD = false;
  T PV = 0;
  BOOL Q = false;
  T CV = 0;
  BOOL CD_M_ = false;
  void body() noexcept {
    const bool down = CD && !CD_M_;
    CD_M_ = CD;
    if (LD) CV = PV;
    else if (down && CV > std::numeric_limits<T>::min()) CV = static_cast<T>(CV - 1);
    Q = CV <= T(0);
  }
};

template <class T>
struct CTUD_T {
  BOOL CU = false;
  BOOL CD = false;
  BOOL R = false;
  BOOL LD = false;
  T PV = 0;
  BOOL QU = false;
  BOOL QD = false;
  T CV = 0;
  BOOL CU_M_ = false;
  BOOL CD_M_ = false;
  void body() noexcept {
    const bool up = CU && !CU_M_;
    const bool down = CD && !CD_M_;
    CU_M_ = CU;
    CD_M_ = CD;
    if (R) {
      CV = 0;
    } else if (LD) {
      CV = PV;
    } else if (!(up && down)) {
      if (up && CV < std::numeric_limits<T>::max()) CV = static_cast<T>(CV + 1);
      else if (down && CV > std::numeric_limits<T>::min()) CV = static_cast<T>(CV - 1);
    }
    QU = CV >= PV;
    QD = CV <= T(0);
  }
};

using CTU = CTU_T<INT>;
using CTD = CTD_T<INT>;
using CTUD = CTUD_T<INT>;
// CTU_INT is CTU under its typed name; a distinct type, so that overloads on both (stc_describe) coexist.
struct CTU_INT : CTU_T<INT> {};
struct CTD_INT : CTD_T<INT> {};
struct CTUD_INT : CTUD_T<INT> {};
using CTU_DINT = CTU_T<DINT>;
using CTD_DINT = CTD_T<DINT>;
using CTUD_DINT = CTUD_T<DINT>;
using CTU_LINT = CTU_T<LINT>;
using CTD_LINT = CTD_T<LINT>;
using CTUD_LINT = CTUD_T<LINT>;
using CTU_UDINT = CTU_T<UDINT>;
using CTD_UDINT = CTD_T<UDINT>;
using CTUD_UDINT = CTUD_T<UDINT>;
using CTU_ULINT = CTU_T<ULINT>;
using CTD_ULINT = CTD_T<ULINT>;
using CTUD_ULINT = CTUD_T<ULINT>;

// ---- Timers (Table 46) -------------------------------------------------------------------------------
// Common rules: the clock is sampled once per body(); elapsed time is now() - start (wraps
// correctly across the int64 ns range) and is taken as 0 if the clock was moved backwards.
// A negative PT behaves as T#0s. ET never exceeds PT.
namespace detail {
inline TIME elapsed_since(TIME start, TIME t) noexcept {
  const TIME e = t - start;
  return e.ns < 0 ? TIME{0} : e;
}
inline TIME nonneg(TIME t) noexcept { return t.ns < 0 ? TIME{0} : t; }
} // namespace detail

// TON, on-delay. While IN is TRUE, ET counts from T#0s; Q becomes TRUE when ET >= PT and ET
// stays at PT. IN FALSE resets Q := FALSE, ET := T#0s.
// PT changes while timing (Q still FALSE) take effect at the next call (ET is compared with
// the current PT; a PT lowered below the elapsed time sets Q at once). Once Q is TRUE it
// stays TRUE until IN falls, even if PT is raised (as CODESYS).
struct TON {
  BOOL IN = false;
  TIME PT{};
  BOOL Q = false;
  TIME ET{};
  BOOL running_ = false;
  TIME start_{};
  void body() noexcept {
    if (!IN) {
      Q = false;
      ET = TIME{0};
      running_ = false;
      return;
    }
    const TIME t = now();
    if (!running_) {
      running_ = true;
      start_ = t;
    }
    if (Q) return; // latched until IN falls
    const TIME pt = detail::nonneg(PT);
    const TIME e = detail::elapsed_since(start_, t);
    if (e >= pt) {
      Q = true;
      ET = pt;
    } else {
      ET = e;
    }
  }
};

// TOF, off-delay. IN TRUE: Q := TRUE, ET := T#0s. On the falling edge of IN timing starts;
// ET counts while IN stays FALSE and Q falls when ET >= PT (ET then holds PT until IN rises
// again). IN rising again during timing cancels it: Q stays TRUE, ET := T#0s.
// Q starts FALSE (no falling edge has been seen). PT changes while timing take effect at the
// next call.
struct TOF {
  BOOL IN = false;
  TIME PT{};
  BOOL Q = false;
  TIME ET{};
  BOOL in_m_ = false;   // IN of the previous call
  BOOL running_ = false;
  TIME start_{};
  void body() noexcept {
    if (IN) {
      Q = true;
      ET = TIME{0};
      running_ = false;
      in_m_ = true;
      return;
    }
    const TIME t = now();
    if (in_m_) { // falling edge
      running_ = true;
      start_ = t;
    }
    in_m_ = false;
    if (!running_) return;
    const TIME pt = detail::nonneg(PT);
    const TIME e = detail::elapsed_since(start_, t);
    if (e >= pt) {
      Q = false;
      ET = pt;
      running_ = false;
    } else {
      ET = e;
    }
  }
};

// TP, pulse. A rising edge of IN while no pulse is running starts a pulse: Q := TRUE for PT,
// whatever IN does meanwhile (not retriggerable: edges during the pulse are ignored). ET counts
// during the pulse and reaches PT at its end; afterwards ET holds PT while IN is TRUE and
// returns to T#0s once IN is FALSE. PT <= T#0s gives no pulse. PT changes during a pulse take
// effect at the next call.
struct TP {
  BOOL IN = false;
  TIME PT{};
  BOOL Q = false;
  TIME ET{};
  BOOL in_m_ = false;
  BOOL running_ = false;
  TIME start_{};
  void body() noexcept {
    const TIME t = now();
    if (!running_ && IN && !in_m_) {
      running_ = true;
      start_ = t;
    }
    in_m_ = IN;
    if (running_) {
      const TIME pt = detail::nonneg(PT);
      const TIME e = detail::elapsed_since(start_, t);
      if (e >= pt) {
        running_ = false;
        Q = false;
        ET = pt;
      } else {
        Q = true;
        ET = e;
      }
    }
    if (!running_ && !IN) ET = TIME{0};
  }
};

} // namespace iec
