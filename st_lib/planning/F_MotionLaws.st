(* ===========================================================================
   F_MotionLaws.st - 1-D motion laws on unit distance and unit time
   (thesis section 2.2, table 2-1; eq. 3-44..3-47; DIGEST section 7).

   Every law returns ST_ProfilePoint {S, V, A, J} at u = t/T: S(0) = 0,
   S(1) = 1, V(0) = V(1) = 0.  Outside [0, 1] (and for a NaN u) the law is
   at rest at its nearest end (S = 0 or 1, V = A = J = 0).
   =========================================================================== *)

(* F_PlanClampU - u limited to [0, 1]; a NaN gives 0 *)
FUNCTION F_PlanClampU : LREAL
VAR_INPUT
    U : LREAL;  (* normalised time, - *)
END_VAR
IF U > 0.0 THEN
    F_PlanClampU := MIN(U, 1.0);
ELSE
    F_PlanClampU := 0.0;  (* also NaN: every comparison with NaN is FALSE *)
END_IF;
END_FUNCTION

(* F_ProfileRest - the law at rest at S = S0 *)
FUNCTION F_ProfileRest : ST_ProfilePoint
VAR_INPUT
    S0 : LREAL;  (* position, - *)
END_VAR
VAR
    Res : ST_ProfilePoint;
END_VAR
Res.S := S0;
F_ProfileRest := Res;
END_FUNCTION

(* F_ProfileTrapezoid - 2nd-order law of table 2-1: acceleration +4 on
   [0, 1/2), -4 on [1/2, 1]; triangular velocity, V max 2 at u = 1/2.
   The jerk is an impulse at u = 0, 1/2 and 1 (infinite); J = 0 inside. *)
FUNCTION F_ProfileTrapezoid : ST_ProfilePoint
VAR_INPUT
    U : LREAL;  (* normalised time t/T, - *)
END_VAR
VAR
    Res : ST_ProfilePoint;
    W   : LREAL;  (* 1 - u, - *)
END_VAR
IF NOT (U >= 0.0) THEN
    F_ProfileTrapezoid := F_ProfileRest(0.0);
    RETURN;
ELSIF U >= 1.0 THEN
    F_ProfileTrapezoid := F_ProfileRest(1.0);  (* at rest from u = 1 on *)
    RETURN;
END_IF;
IF U < 0.5 THEN
    Res.S := 2.0 * U * U;
    Res.V := 4.0 * U;
    Res.A := 4.0;
ELSE
    W := 1.0 - U;
    Res.S := 1.0 - 2.0 * W * W;
    Res.V := 4.0 * W;
    Res.A := -4.0;
END_IF;
Res.J := 0.0;
F_ProfileTrapezoid := Res;
END_FUNCTION

(* F_ProfileCubic - 3rd-order law of table 2-1: piecewise cubic position,
   jerk +32 on [0, 1/4], -32 on [1/4, 3/4], +32 on [3/4, 1]; the
   acceleration is a triangle wave (max 8), V max 2. *)
FUNCTION F_ProfileCubic : ST_ProfilePoint
VAR_INPUT
    U : LREAL;  (* normalised time t/T, - *)
END_VAR
VAR
    Res : ST_ProfilePoint;
    W   : LREAL;  (* local time of the segment, - *)
END_VAR
IF NOT (U >= 0.0) THEN
    F_ProfileCubic := F_ProfileRest(0.0);
    RETURN;
ELSIF U > 1.0 THEN
    F_ProfileCubic := F_ProfileRest(1.0);
    RETURN;
END_IF;
IF U <= 0.25 THEN
    Res.J := 32.0;
    Res.A := 32.0 * U;
    Res.V := 16.0 * U * U;
    Res.S := 16.0 / 3.0 * U * U * U;
ELSIF U <= 0.75 THEN
    W := U - 0.25;
    Res.J := -32.0;
    Res.A := 8.0 - 32.0 * W;
    Res.V := 1.0 + 8.0 * W - 16.0 * W * W;
    Res.S := 1.0 / 12.0 + W + 4.0 * W * W - 16.0 / 3.0 * W * W * W;
ELSE
    W := 1.0 - U;
    Res.J := 32.0;
    Res.A := -32.0 * W;
    Res.V := 16.0 * W * W;
    Res.S := 1.0 - 16.0 / 3.0 * W * W * W;
END_IF;
F_ProfileCubic := Res;
END_FUNCTION

(* F_ProfileSCurveGen - symmetric 7-segment S-curve: jerk +J for JerkFrac,
   constant acceleration for (1 - CruiseFrac)/2 - 2*JerkFrac, jerk -J for
   JerkFrac, cruise for CruiseFrac, then the mirror image.  J follows from
   S(1) = 1.  Bad fractions (NaN, negative, no room) give the law at rest. *)
FUNCTION F_ProfileSCurveGen : ST_ProfilePoint
VAR_INPUT
    U          : LREAL;  (* normalised time t/T, - *)
    JerkFrac   : LREAL;  (* duration of each jerk phase / T, - *)
    CruiseFrac : LREAL;  (* duration of the constant-velocity phase / T, - *)
END_VAR
VAR
    Res  : ST_ProfilePoint;
    Tj, Ta : LREAL;        (* jerk and constant-acceleration durations, - *)
    Uh   : LREAL;          (* time in the rising half, - *)
    W    : LREAL;          (* local time of the segment, - *)
    V1, S1, V2, S2, Vm, S3 : LREAL;  (* state at the segment ends for J = 1 *)
    Jm   : LREAL;          (* jerk magnitude, - *)
    Am   : LREAL;          (* acceleration magnitude, - *)
    Mirror : BOOL;         (* u in the falling half *)
    Valid  : BOOL;         (* the segment fractions make a profile *)
END_VAR
Tj := JerkFrac;
Ta := 0.5 * (1.0 - CruiseFrac) - 2.0 * Tj;
Valid := (Tj > 0.0) AND (Ta >= 0.0) AND (CruiseFrac >= 0.0) AND (CruiseFrac < 1.0);
IF NOT Valid THEN
    F_ProfileSCurveGen := F_ProfileRest(0.0);
    RETURN;
END_IF;
IF NOT (U >= 0.0) THEN
    F_ProfileSCurveGen := F_ProfileRest(0.0);
    RETURN;
ELSIF U > 1.0 THEN
    F_ProfileSCurveGen := F_ProfileRest(1.0);
    RETURN;
END_IF;
(* segment-end states for unit jerk *)
V1 := 0.5 * Tj * Tj;
S1 := Tj * Tj * Tj / 6.0;
V2 := V1 + Tj * Ta;
S2 := S1 + V1 * Ta + 0.5 * Tj * Ta * Ta;
Vm := V2 + Tj * Tj - 0.5 * Tj * Tj;
S3 := S2 + V2 * Tj + 0.5 * Tj * Tj * Tj - Tj * Tj * Tj / 6.0;
(* S(1/2) = S3 + Vm*CruiseFrac/2 must be 1/2 *)
Jm := 0.5 / (S3 + 0.5 * Vm * CruiseFrac);
Am := Jm * Tj;
Mirror := U > 0.5;
IF Mirror THEN
    Uh := 1.0 - U;
ELSE
    Uh := U;
END_IF;
IF Uh <= Tj THEN
    Res.J := Jm;
    Res.A := Jm * Uh;
    Res.V := 0.5 * Jm * Uh * Uh;
    Res.S := Jm * Uh * Uh * Uh / 6.0;
ELSIF Uh <= Tj + Ta THEN
    W := Uh - Tj;
    Res.J := 0.0;
    Res.A := Am;
    Res.V := Jm * V1 + Am * W;
    Res.S := Jm * S1 + Jm * V1 * W + 0.5 * Am * W * W;
ELSIF Uh <= 2.0 * Tj + Ta THEN
    W := Uh - Tj - Ta;
    Res.J := -Jm;
    Res.A := Am - Jm * W;
    Res.V := Jm * V2 + Am * W - 0.5 * Jm * W * W;
    Res.S := Jm * S2 + Jm * V2 * W + 0.5 * Am * W * W - Jm * W * W * W / 6.0;
ELSE
    W := Uh - 2.0 * Tj - Ta;
    Res.J := 0.0;
    Res.A := 0.0;
    Res.V := Jm * Vm;
    Res.S := Jm * S3 + Jm * Vm * W;
END_IF;
IF Mirror THEN
    (* S(u) = 1 - S(1 - u): V even, A odd, J even about u = 1/2 *)
    Res.S := 1.0 - Res.S;
    Res.A := -Res.A;
END_IF;
F_ProfileSCurveGen := Res;
END_FUNCTION

(* F_ProfileSCurve - the S-curve of table 2-1, CV = CA = 20 %: jerk phases
   of 0.1, constant acceleration 0.2, cruise 0.2 (V max 5/3, A max 50/9,
   jerk 500/9) *)
FUNCTION F_ProfileSCurve : ST_ProfilePoint
VAR_INPUT
    U : LREAL;  (* normalised time t/T, - *)
END_VAR
F_ProfileSCurve := F_ProfileSCurveGen(U, 0.1, 0.2);
END_FUNCTION

(* F_ModSineCa - peak-acceleration constant of the modified sine,
   eq. 3-46: Ca*a/pi + 2*Ca*(1 - 2a)/pi^2 = 1 *)
FUNCTION F_ModSineCa : LREAL
VAR_INPUT
    A : LREAL;  (* jerk factor a, - *)
END_VAR
VAR CONSTANT
    Pi : LREAL := 3.14159265358979323846;
END_VAR
F_ModSineCa := Pi * Pi / (A * Pi + 2.0 * (1.0 - 2.0 * A));
END_FUNCTION

(* F_ModSineValid - TRUE when (a, Af) define a modified sine: both finite
   and in [0.01, 0.99] *)
FUNCTION F_ModSineValid : BOOL
VAR_INPUT
    A  : LREAL;  (* jerk factor a, - *)
    Af : LREAL;  (* asymmetry factor Af, - *)
END_VAR
F_ModSineValid := (A >= 0.01) AND (A <= 0.99) AND (Af >= 0.01) AND (Af <= 0.99);
END_FUNCTION

(* F_ModSineHalf - one half of the modified sine, derived from its
   acceleration law (DIGEST section 7 corrects eq. 3-45):
     segment 1, 0 <= w <= F*a:   acc = Ca/(2F)*SIN(th), th = pi*w/(2*F*a)
     segment 2, F*a <= w <= F:   acc = Ca/(2F)*COS(th), th = pi*(w - F*a)/(2*F*(1 - a))
   integrated from rest: V(F*a) = Ca*a/pi, V(F) = Ca/pi (the peak), S(F) = F.
   Seg selects the formula (1 or 2) whatever w is, so that tests can
   compare neighbouring formulas at their common boundary. *)
FUNCTION F_ModSineHalf : ST_ProfilePoint
VAR_INPUT
    Seg : INT;    (* 1 = jerk segment, 2 = cosine segment *)
    W   : LREAL;  (* time from the rest end of this half, - *)
    A   : LREAL;  (* jerk factor a, - *)
    F   : LREAL;  (* duration of this half: Af (rising) or 1 - Af (falling), - *)
END_VAR
VAR
    Res : ST_ProfilePoint;
    Ca  : LREAL;  (* eq. 3-46, - *)
    Th  : LREAL;  (* sine argument, rad *)
    Amp : LREAL;  (* Ca/(2F), peak acceleration, - *)
END_VAR
VAR CONSTANT
    Pi : LREAL := 3.14159265358979323846;
END_VAR
Ca := F_ModSineCa(A);
Amp := Ca / (2.0 * F);
IF Seg = 1 THEN
    Th := Pi * W / (2.0 * F * A);
    Res.A := Amp * SIN(Th);
    Res.J := Amp * Pi / (2.0 * F * A) * COS(Th);
    Res.V := Ca * A / Pi * (1.0 - COS(Th));
    Res.S := Ca * A / Pi * W - 2.0 * Ca * F * A * A / (Pi * Pi) * SIN(Th);
ELSE
    Th := Pi * (W - F * A) / (2.0 * F * (1.0 - A));
    Res.A := Amp * COS(Th);
    Res.J := -Amp * Pi / (2.0 * F * (1.0 - A)) * SIN(Th);
    Res.V := Ca * A / Pi + Ca * (1.0 - A) / Pi * SIN(Th);
    Res.S := Ca * F * A * A * (1.0 / Pi - 2.0 / (Pi * Pi)) + Ca * A / Pi * (W - F * A)
           + 2.0 * Ca * F * (1.0 - A) * (1.0 - A) / (Pi * Pi) * (1.0 - COS(Th));
END_IF;
F_ModSineHalf := Res;
END_FUNCTION

(* F_ModSineSegment - formula Seg (1..4) of eq. 3-44 at u, evaluated
   whatever the segment u lies in.  Segments 3 and 4 are segments 2 and 1
   of the falling half mirrored: S(u) = 1 - S_h(1 - u), V = V_h, A = -A_h,
   J = J_h, with F = 1 - Af. *)
FUNCTION F_ModSineSegment : ST_ProfilePoint
VAR_INPUT
    Seg : INT;    (* 1..4 *)
    U   : LREAL;  (* normalised time t/T, - *)
    A   : LREAL;  (* jerk factor a, - *)
    Af  : LREAL;  (* asymmetry factor Af, - *)
END_VAR
VAR
    Res : ST_ProfilePoint;
END_VAR
IF Seg <= 2 THEN
    F_ModSineSegment := F_ModSineHalf(Seg, U, A, Af);
ELSE
    Res := F_ModSineHalf(5 - Seg, 1.0 - U, A, 1.0 - Af);
    Res.S := 1.0 - Res.S;
    Res.A := -Res.A;
    F_ModSineSegment := Res;
END_IF;
END_FUNCTION

(* F_ProfileModSine - the modified sine of eq. 3-44 (segment boundaries
   Af*a, Af, 1 - (1 - Af)*a).  Invalid (a, Af) (see F_ModSineValid) give
   the law at rest at S = 0. *)
FUNCTION F_ProfileModSine : ST_ProfilePoint
VAR_INPUT
    U  : LREAL;  (* normalised time t/T, - *)
    A  : LREAL;  (* jerk factor a, - *)
    Af : LREAL;  (* asymmetry factor Af, - *)
END_VAR
IF NOT F_ModSineValid(A, Af) OR NOT (U >= 0.0) THEN
    F_ProfileModSine := F_ProfileRest(0.0);
ELSIF U > 1.0 THEN
    F_ProfileModSine := F_ProfileRest(1.0);
ELSIF U <= Af * A THEN
    F_ProfileModSine := F_ModSineSegment(1, U, A, Af);
ELSIF U <= Af THEN
    F_ProfileModSine := F_ModSineSegment(2, U, A, Af);
ELSIF U <= 1.0 - (1.0 - Af) * A THEN
    F_ProfileModSine := F_ModSineSegment(3, U, A, Af);
ELSE
    F_ProfileModSine := F_ModSineSegment(4, U, A, Af);
END_IF;
END_FUNCTION

(* F_MotionLaw - the law selected by Law at u (A and Af are used by the
   modified sine only) *)
FUNCTION F_MotionLaw : ST_ProfilePoint
VAR_INPUT
    Law : E_MotionLaw;  (* which law *)
    U   : LREAL;        (* normalised time t/T, - *)
    A   : LREAL;        (* jerk factor a (modified sine), - *)
    Af  : LREAL;        (* asymmetry factor Af (modified sine), - *)
END_VAR
CASE Law OF
    LawTrapezoid:
        F_MotionLaw := F_ProfileTrapezoid(U);
    LawCubic:
        F_MotionLaw := F_ProfileCubic(U);
    LawSCurve:
        F_MotionLaw := F_ProfileSCurve(U);
ELSE
    F_MotionLaw := F_ProfileModSine(U, A, Af);
END_CASE;
END_FUNCTION
