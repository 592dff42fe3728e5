(* ===========================================================================
   F_SplineProfile.st - a C2 (in fact C4) time scaling s(u) of a path as a
   clamped quintic B-spline with 32 coefficients on 27 uniform knot intervals
   (beyond the thesis, issue 12; the motion laws of section 2.2 are F_MotionLaws.st).

   u = t/T in [0, 1]; knots 0 (x6), 1/27, ..., 26/27, 1 (x6); S(u) is the sum
   of Coef[k]*N_k(u).  Coef[0..2] = 0 and Coef[29..31] = 1 give S = 0, 1 and
   dS/du = d2S/du2 = 0 at both ends: rest to rest, the acceleration (and so
   the torque) continuous at the start and the end.  The planner is
   FB_SplineTimeScaling (F_PlanSpline.st).
   =========================================================================== *)

(* the data types of this file are in PlanTypes.st: declared before every POU for single-file compilers *)

(* F_SplineKnot - knot J (0..37) of the clamped uniform knot vector *)
FUNCTION F_SplineKnot : LREAL
VAR_INPUT
    J : INT;  (* knot index, 0..37 *)
END_VAR
IF J <= 5 THEN
    F_SplineKnot := 0.0;
ELSIF J >= 32 THEN
    F_SplineKnot := 1.0;
ELSE
    F_SplineKnot := INT_TO_LREAL(J - 5) / 27.0;
END_IF;
END_FUNCTION

(* F_SplineBasisAt - the non-zero basis functions of degree 5 and their first
   three derivatives at u (Piegl & Tiller, The NURBS Book, algorithm A2.3);
   u is clamped to [0, 1] *)
FUNCTION F_SplineBasisAt : ST_SplineBasis
VAR_INPUT
    U : LREAL;  (* normalised time t/T, - *)
END_VAR
VAR
    Res : ST_SplineBasis;
    X : LREAL;
    Ndu : ARRAY[0..5, 0..5] OF LREAL;
    Lft : ARRAY[0..5] OF LREAL;
    Rgt : ARRAY[0..5] OF LREAL;
    Aw : ARRAY[0..1, 0..5] OF LREAL;
    J, R, K, S1, S2, Rk, Pk, J1, J2, Tmp : INT;
    Sp : DINT;
    Saved, Temp, Dsum, Fac : LREAL;
END_VAR
IF U > 0.0 THEN
    X := U;
ELSE
    X := 0.0;  (* also a NaN *)
END_IF;
IF X > 1.0 THEN
    X := 1.0;
END_IF;
Sp := TRUNC(X * 27.0);
IF Sp > 26 THEN
    Sp := 26;
END_IF;
Res.Span := 5 + DINT_TO_INT(Sp);
Ndu[0, 0] := 1.0;
FOR J := 1 TO 5 DO
    Lft[J] := X - F_SplineKnot(Res.Span + 1 - J);
    Rgt[J] := F_SplineKnot(Res.Span + J) - X;
    Saved := 0.0;
    FOR R := 0 TO J - 1 DO
        Ndu[J, R] := Rgt[R + 1] + Lft[J - R];
        Temp := Ndu[R, J - 1] / Ndu[J, R];
        Ndu[R, J] := Saved + Rgt[R + 1] * Temp;
        Saved := Lft[J - R] * Temp;
    END_FOR;
    Ndu[J, J] := Saved;
END_FOR;
FOR J := 0 TO 5 DO
    Res.D[0, J] := Ndu[J, 5];
END_FOR;
FOR R := 0 TO 5 DO
    S1 := 0;
    S2 := 1;
    Aw[0, 0] := 1.0;
    FOR K := 1 TO 3 DO
        Dsum := 0.0;
        Rk := R - K;
        Pk := 5 - K;
        IF R >= K THEN
            Aw[S2, 0] := Aw[S1, 0] / Ndu[Pk + 1, Rk];
            Dsum := Aw[S2, 0] * Ndu[Rk, Pk];
        END_IF;
        IF Rk >= -1 THEN
            J1 := 1;
        ELSE
            J1 := -Rk;
        END_IF;
        IF R - 1 <= Pk THEN
            J2 := K - 1;
        ELSE
            J2 := 5 - R;
        END_IF;
        FOR J := J1 TO J2 DO
            Aw[S2, J] := (Aw[S1, J] - Aw[S1, J - 1]) / Ndu[Pk + 1, Rk + J];
            Dsum := Dsum + Aw[S2, J] * Ndu[Rk + J, Pk];
        END_FOR;
        IF R <= Pk THEN
            Aw[S2, K] := -Aw[S1, K - 1] / Ndu[Pk + 1, R];
            Dsum := Dsum + Aw[S2, K] * Ndu[R, Pk];
        END_IF;
        Res.D[K, R] := Dsum;
        Tmp := S1;
        S1 := S2;
        S2 := Tmp;
    END_FOR;
END_FOR;
Fac := 5.0;
FOR K := 1 TO 3 DO
    FOR J := 0 TO 5 DO
        Res.D[K, J] := Res.D[K, J] * Fac;
    END_FOR;
    Fac := Fac * INT_TO_LREAL(5 - K);
END_FOR;
F_SplineBasisAt := Res;
END_FUNCTION

(* F_SplinePolyFill - the basis of every knot span as polynomials (Taylor
   about the span's middle um): values and three derivatives from
   F_SplineBasisAt at um, the fourth and fifth from its third derivative at
   um - H/4, um, um + H/4 (a quadratic in a span of a quintic: the central
   differences are exact).  Evaluating them (F_SplineBasisPoly) costs a
   fifth of F_SplineBasisAt; FALSE if a span was not the expected one *)
FUNCTION F_SplinePolyFill : BOOL
VAR_IN_OUT
    Poly : T_SplinePoly;  (* filled, - *)
END_VAR
VAR
    Sp, J : INT;
    Hs, Um : LREAL;
    Bm, Bl, Br : ST_SplineBasis;
    Ok : BOOL;
END_VAR
Ok := TRUE;
Hs := 1.0 / 27.0;
FOR Sp := 5 TO 31 DO
    Um := (INT_TO_LREAL(Sp - 5) + 0.5) * Hs;
    Bm := F_SplineBasisAt(Um);
    Bl := F_SplineBasisAt(Um - 0.25 * Hs);
    Br := F_SplineBasisAt(Um + 0.25 * Hs);
    Ok := Ok AND (Bm.Span = Sp) AND (Bl.Span = Sp) AND (Br.Span = Sp);
    FOR J := 0 TO 5 DO
        Poly[Sp].C[J, 0] := Bm.D[0, J];
        Poly[Sp].C[J, 1] := Bm.D[1, J];
        Poly[Sp].C[J, 2] := Bm.D[2, J] / 2.0;
        Poly[Sp].C[J, 3] := Bm.D[3, J] / 6.0;
        Poly[Sp].C[J, 4] := (Br.D[3, J] - Bl.D[3, J]) / (0.5 * Hs) / 24.0;
        Poly[Sp].C[J, 5] := (Br.D[3, J] - 2.0 * Bm.D[3, J] + Bl.D[3, J]) / (0.0625 * Hs * Hs) / 120.0;
    END_FOR;
END_FOR;
F_SplinePolyFill := Ok;
END_FUNCTION

(* F_SplineBasisPoly - F_SplineBasisAt from the polynomials of
   F_SplinePolyFill (the same span choice; equal to ~1e-13) *)
FUNCTION F_SplineBasisPoly : ST_SplineBasis
VAR_IN_OUT
    Poly : T_SplinePoly;  (* from F_SplinePolyFill *)
END_VAR
VAR_INPUT
    U : LREAL;  (* normalised time t/T, clamped to [0, 1], - *)
END_VAR
VAR
    Res : ST_SplineBasis;
    X, H : LREAL;
    Sp : DINT;
    J, K : INT;
END_VAR
IF U > 0.0 THEN
    X := U;
ELSE
    X := 0.0;  (* also a NaN *)
END_IF;
IF X > 1.0 THEN
    X := 1.0;
END_IF;
Sp := TRUNC(X * 27.0);
IF Sp > 26 THEN
    Sp := 26;
END_IF;
K := 5 + DINT_TO_INT(Sp);
Res.Span := K;
H := X - (DINT_TO_LREAL(Sp) + 0.5) / 27.0;
FOR J := 0 TO 5 DO
    Res.D[0, J] := ((((Poly[K].C[J, 5] * H + Poly[K].C[J, 4]) * H + Poly[K].C[J, 3]) * H + Poly[K].C[J, 2]) * H + Poly[K].C[J, 1]) * H + Poly[K].C[J, 0];
    Res.D[1, J] := (((5.0 * Poly[K].C[J, 5] * H + 4.0 * Poly[K].C[J, 4]) * H + 3.0 * Poly[K].C[J, 3]) * H + 2.0 * Poly[K].C[J, 2]) * H + Poly[K].C[J, 1];
    Res.D[2, J] := ((20.0 * Poly[K].C[J, 5] * H + 12.0 * Poly[K].C[J, 4]) * H + 6.0 * Poly[K].C[J, 3]) * H + 2.0 * Poly[K].C[J, 2];
    Res.D[3, J] := (60.0 * Poly[K].C[J, 5] * H + 24.0 * Poly[K].C[J, 4]) * H + 6.0 * Poly[K].C[J, 3];
END_FOR;
F_SplineBasisPoly := Res;
END_FUNCTION

(* F_SplineCombine - S, dS/du, d2S/du2, d3S/du3 of the coefficients on a basis *)
FUNCTION F_SplineCombine : ST_ProfilePoint
VAR_IN_OUT
    Basis : ST_SplineBasis;   (* from F_SplineBasisAt *)
    Prof  : ST_SplineProfile; (* coefficients *)
END_VAR
VAR
    Res : ST_ProfilePoint;
    J : INT;
    C : LREAL;
END_VAR
FOR J := 0 TO 5 DO
    C := Prof.Coef[Basis.Span - 5 + J];
    Res.S := Res.S + Basis.D[0, J] * C;
    Res.V := Res.V + Basis.D[1, J] * C;
    Res.A := Res.A + Basis.D[2, J] * C;
    Res.J := Res.J + Basis.D[3, J] * C;
END_FOR;
F_SplineCombine := Res;
END_FUNCTION

(* F_SplineProfileAt - the time scaling at u = t/T (derivatives with respect
   to u); outside [0, 1] (or for a NaN u) at rest at the nearest end *)
FUNCTION F_SplineProfileAt : ST_ProfilePoint
VAR_INPUT
    Prof : ST_SplineProfile;  (* coefficients (from FB_SplineTimeScaling) *)
    U    : LREAL;             (* normalised time t/T, - *)
END_VAR
VAR
    Basis : ST_SplineBasis;
    Res : ST_ProfilePoint;
    P : ST_SplineProfile;
END_VAR
IF U >= 1.0 THEN
    Res.S := Prof.Coef[31];
ELSIF U > 0.0 THEN
    Basis := F_SplineBasisAt(U);
    P := Prof;
    Res := F_SplineCombine(Basis := Basis, Prof := P);
ELSE
    Res.S := Prof.Coef[0];
END_IF;
F_SplineProfileAt := Res;
END_FUNCTION

(* F_SplineProfileValid - TRUE when the coefficients are finite, rest to rest
   from 0 to 1 (Coef[0..2] = 0, Coef[29..31] = 1) and within [-0.5, 1.5] *)
FUNCTION F_SplineProfileValid : BOOL
VAR_INPUT
    Prof : ST_SplineProfile;  (* coefficients *)
END_VAR
VAR
    K : INT;
    Ok : BOOL;
END_VAR
Ok := (Prof.Coef[0] = 0.0) AND (Prof.Coef[1] = 0.0) AND (Prof.Coef[2] = 0.0)
      AND (Prof.Coef[29] = 1.0) AND (Prof.Coef[30] = 1.0) AND (Prof.Coef[31] = 1.0);
FOR K := 3 TO 28 DO
    Ok := Ok AND F_IsFiniteBounded(Prof.Coef[K] - 0.5, 1.0);
END_FOR;
F_SplineProfileValid := Ok;
END_FUNCTION

(* F_EllipseAtTimeSpline - the ellipse timed by a B-spline time scaling of
   duration T: s = S(t/T), sd = V/T, sdd = A/T^2 *)
FUNCTION F_EllipseAtTimeSpline : ST_TrajPoint
VAR_INPUT
    Path : ST_EllipsePath;    (* from F_EllipsePathMake *)
    Prof : ST_SplineProfile;  (* time scaling *)
    T    : LREAL;             (* duration, s (> 0) *)
    Tnow : LREAL;             (* time since P1, s *)
END_VAR
VAR
    Pt  : ST_ProfilePoint;
    Res : ST_TrajPoint;
END_VAR
Pt := F_SplineProfileAt(Prof, Tnow / T);
Res := F_PlanChain(F_EllipsePoint(Path, Pt.S), Pt.V / T, Pt.A / (T * T));
Res.U := F_PlanClampU(Tnow / T);
F_EllipseAtTimeSpline := Res;
END_FUNCTION
