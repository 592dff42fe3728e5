(* ===========================================================================
   planning_laws_test.st - motion laws of st_lib/planning (thesis section 2.2,
   table 2-1; eq. 3-44..3-47 as corrected in the DIGEST, section 7).
   Peaks are measured by sampling the laws, not read from constants.
   =========================================================================== *)

(* F_TestLawPeaks - max |V|, max |A|, max |J| of a law on a grid of N+1 points,
   and the largest jump of S, V, A between neighbouring points *)
FUNCTION F_TestLawPeaks : ARRAY[1..6] OF LREAL
VAR_INPUT
    Law : E_MotionLaw;
    N   : INT;
END_VAR
VAR
    K : INT;
    P, Q : ST_ProfilePoint;
    Res : ARRAY[1..6] OF LREAL;
END_VAR
Q := F_MotionLaw(Law, 0.0, 0.25, 0.5);
FOR K := 0 TO N DO
    P := F_MotionLaw(Law, INT_TO_LREAL(K) / INT_TO_LREAL(N), 0.25, 0.5);
    Res[1] := MAX(Res[1], ABS(P.V));
    Res[2] := MAX(Res[2], ABS(P.A));
    Res[3] := MAX(Res[3], ABS(P.J));
    Res[4] := MAX(Res[4], ABS(P.S - Q.S));
    Res[5] := MAX(Res[5], ABS(P.V - Q.V));
    Res[6] := MAX(Res[6], ABS(P.A - Q.A));
    Q := P;
END_FOR;
F_TestLawPeaks := Res;
END_FUNCTION

TEST 'table 2-1: trapezoid (triangular velocity) v_max 2, a_max 4, jerk unbounded'
  VAR Pk : ARRAY[1..6] OF LREAL; P, Q : ST_ProfilePoint; H : LREAL := 1.0E-7; END_VAR
  Pk := F_TestLawPeaks(LawTrapezoid, 10000);
  ASSERT_NEAR(Pk[1], 2.0, 1.0E-12, 'v_max');
  ASSERT_NEAR(Pk[2], 4.0, 1.0E-12, 'a_max');
  P := F_ProfileTrapezoid(1.0);
  ASSERT_NEAR(P.S, 1.0, 1.0E-15, 'S(1)');
  ASSERT_NEAR(P.V, 0.0, 1.0E-15, 'V(1)');
  (* jerk: the acceleration jumps by +4 at u = 0 and by -8 at u = 1/2, so the
     finite-difference jerk grows without bound as the step shrinks *)
  P := F_ProfileTrapezoid(-H);  Q := F_ProfileTrapezoid(H);
  ASSERT_GT((Q.A - P.A) / (2.0 * H), 1.0E7, 'initial jerk +inf');
  P := F_ProfileTrapezoid(0.5 - H);  Q := F_ProfileTrapezoid(0.5 + H);
  ASSERT_LT((Q.A - P.A) / (2.0 * H), -1.0E7, 'middle jerk -inf');
  ASSERT_NEAR(Pk[5], 0.0, 1.0E-3, 'velocity continuous');
END_TEST

TEST 'table 2-1: cubic v_max 2, a_max 8, jerk 32 / -32'
  VAR Pk : ARRAY[1..6] OF LREAL; P : ST_ProfilePoint; END_VAR
  Pk := F_TestLawPeaks(LawCubic, 10000);
  ASSERT_NEAR(Pk[1], 2.0, 1.0E-12, 'v_max');
  ASSERT_NEAR(Pk[2], 8.0, 1.0E-12, 'a_max');
  ASSERT_NEAR(Pk[3], 32.0, 1.0E-12, '|jerk| max');
  P := F_ProfileCubic(0.01);
  ASSERT_NEAR(P.J, 32.0, 1.0E-12, 'initial jerk');
  P := F_ProfileCubic(0.5);
  ASSERT_NEAR(P.J, -32.0, 1.0E-12, 'middle jerk');
  P := F_ProfileCubic(1.0);
  ASSERT_NEAR(P.S, 1.0, 1.0E-15, 'S(1)');
  ASSERT_NEAR(P.V, 0.0, 1.0E-15, 'V(1)');
  ASSERT_NEAR(P.A, 0.0, 1.0E-15, 'A(1)');
  ASSERT_LT(Pk[6], 1.0E-2, 'acceleration continuous (jumps shrink with the step)');
END_TEST

TEST 'table 2-1: S-curve CV = CA = 20 %: v_max 1.667, a_max 5.56, jerk 55.6 then 0'
  VAR Pk : ARRAY[1..6] OF LREAL; P : ST_ProfilePoint; END_VAR
  Pk := F_TestLawPeaks(LawSCurve, 10000);
  ASSERT_NEAR(Pk[1], 5.0 / 3.0, 1.0E-12, 'v_max (table prints 1.65)');
  ASSERT_NEAR(Pk[2], 50.0 / 9.0, 1.0E-12, 'a_max (table prints 5.55)');
  ASSERT_NEAR(Pk[3], 500.0 / 9.0, 1.0E-9, '|jerk| max');
  P := F_ProfileSCurve(0.05);
  ASSERT_NEAR(P.J, 55.6, 0.05, 'initial jerk 55.6');
  P := F_ProfileSCurve(0.5);
  ASSERT_NEAR(P.J, 0.0, 1.0E-15, 'middle jerk 0');
  ASSERT_NEAR(P.A, 0.0, 1.0E-15, 'cruise');
  P := F_ProfileSCurve(0.2);
  ASSERT_NEAR(P.A, 50.0 / 9.0, 1.0E-12, 'constant acceleration phase');
  P := F_ProfileSCurve(1.0);
  ASSERT_NEAR(P.S, 1.0, 1.0E-14, 'S(1)');
  ASSERT_NEAR(P.V, 0.0, 1.0E-14, 'V(1)');
  ASSERT_NEAR(P.A, 0.0, 1.0E-14, 'A(1)');
  P := F_ProfileSCurve(0.5);
  ASSERT_NEAR(P.S, 0.5, 1.0E-14, 'symmetric');
  ASSERT_LT(Pk[6], 1.0E-2, 'acceleration continuous');
END_TEST

TEST 'laws: derivatives agree with central differences of S, V, A'
  VAR L : INT; K : INT; U, H : LREAL; Pm, P0, Pp : ST_ProfilePoint; Law : E_MotionLaw; END_VAR
  H := 1.0E-6;
  FOR L := 0 TO 3 DO
    CASE L OF
      0: Law := LawTrapezoid;
      1: Law := LawCubic;
      2: Law := LawSCurve;
    ELSE
      Law := LawModifiedSine;
    END_CASE;
    FOR K := 1 TO 97 DO
      U := INT_TO_LREAL(K) / 98.0 + 0.0013;  (* avoids the segment boundaries *)
      Pm := F_MotionLaw(Law, U - H, 0.25, 0.5);
      P0 := F_MotionLaw(Law, U, 0.25, 0.5);
      Pp := F_MotionLaw(Law, U + H, 0.25, 0.5);
      ASSERT_NEAR((Pp.S - Pm.S) / (2.0 * H), P0.V, 1.0E-7, 'V = dS/du');
      ASSERT_NEAR((Pp.V - Pm.V) / (2.0 * H), P0.A, 1.0E-6, 'A = dV/du');
      IF Law <> LawTrapezoid THEN
        ASSERT_NEAR((Pp.A - Pm.A) / (2.0 * H), P0.J, 1.0E-4, 'J = dA/du');
      END_IF;
    END_FOR;
  END_FOR;
END_TEST

TEST 'modified sine: eq. 3-46 constants'
  ASSERT_NEAR(F_ModSineCa(0.125), 5.21457, 1.0E-5);
  ASSERT_NEAR(F_ModSineCa(0.25), 5.52796, 1.0E-5);
  ASSERT_NEAR(F_ModSineCa(0.5), 6.28319, 1.0E-5);
END_TEST

TEST 'modified sine: end conditions and continuity at every boundary, grid of (a, Af)'
  VAR Ia, Jf, Seg : INT; A, Af, Ub, Ca : LREAL; P, Q : ST_ProfilePoint; Pk : LREAL; K : INT;
      Bound : ARRAY[1..3] OF LREAL; END_VAR
  FOR Ia := 0 TO 8 DO
    A := 0.05 + 0.05 * INT_TO_LREAL(Ia) + 0.05 * INT_TO_LREAL(Ia / 4);  (* 0.05 .. 0.55 *)
    Ca := F_ModSineCa(A);
    FOR Jf := 0 TO 8 DO
      Af := 0.1 + 0.1 * INT_TO_LREAL(Jf);
      P := F_ProfileModSine(0.0, A, Af);
      ASSERT_NEAR(P.S, 0.0, 1.0E-15, 's(0) = 0');
      ASSERT_NEAR(P.V, 0.0, 1.0E-15, 'sd(0) = 0');
      ASSERT_NEAR(P.A, 0.0, 1.0E-15, 'sdd(0) = 0');
      P := F_ProfileModSine(1.0, A, Af);
      ASSERT_NEAR(P.S, 1.0, 1.0E-14, 's(1) = 1');
      ASSERT_NEAR(P.V, 0.0, 1.0E-14, 'sd(1) = 0');
      ASSERT_NEAR(P.A, 0.0, 1.0E-13, 'sdd(1) = 0');
      Bound[1] := Af * A;  Bound[2] := Af;  Bound[3] := 1.0 - (1.0 - Af) * A;
      FOR Seg := 1 TO 3 DO
        Ub := Bound[Seg];
        P := F_ModSineSegment(Seg, Ub, A, Af);
        Q := F_ModSineSegment(Seg + 1, Ub, A, Af);
        ASSERT_NEAR(P.S, Q.S, 1.0E-12, 's continuous');
        ASSERT_NEAR(P.V, Q.V, 1.0E-12, 'sd continuous');
        ASSERT_NEAR(P.A, Q.A, 1.0E-12, 'sdd continuous');
        (* the law itself picks the segments on either side *)
        P := F_ProfileModSine(Ub - 1.0E-13, A, Af);
        Q := F_ProfileModSine(Ub + 1.0E-13, A, Af);
        ASSERT_NEAR(P.S, Q.S, 1.0E-12, 's continuous (law)');
        ASSERT_NEAR(P.V, Q.V, 1.0E-11, 'sd continuous (law)');
      END_FOR;
      (* peak speed Ca/pi at u = Af, S(Af) = Af, acceleration extremes *)
      P := F_ProfileModSine(Af, A, Af);
      ASSERT_NEAR(P.V, Ca / 3.14159265358979323846, 1.0E-12, 'peak speed');
      ASSERT_NEAR(P.S, Af, 1.0E-12, 'S(Af) = Af');
      P := F_ProfileModSine(Af * A, A, Af);
      ASSERT_NEAR(P.A, Ca / (2.0 * Af), 1.0E-12, 'peak acceleration');
      P := F_ProfileModSine(1.0 - (1.0 - Af) * A, A, Af);
      ASSERT_NEAR(P.A, -Ca / (2.0 * (1.0 - Af)), 1.0E-12, 'peak deceleration');
      (* monotone position *)
      Pk := 0.0;
      FOR K := 0 TO 200 DO
        P := F_ProfileModSine(INT_TO_LREAL(K) / 200.0, A, Af);
        ASSERT_GE(P.V, 0.0, 'never backwards');
        Pk := MAX(Pk, P.V);
      END_FOR;
      ASSERT_LE(Pk, Ca / 3.14159265358979323846 + 1.0E-12, 'speed bounded by the peak');
    END_FOR;
  END_FOR;
END_TEST

TEST 'modified sine: our derived forms equal the digest forms of eq. 3-45'
  VAR A, Af, Ca, U, F2, F3, Pi : LREAL; K : INT; P : ST_ProfilePoint; END_VAR
  Pi := 3.14159265358979323846;
  A := 0.125;  Af := 0.62;  Ca := F_ModSineCa(A);
  FOR K := 1 TO 9 DO
    U := Af * A + (Af - Af * A) * INT_TO_LREAL(K) / 10.0;
    F2 := 2.0 * Ca * Af * (1.0 - 2.0 * A) / (Pi * Pi) + Ca * A / Pi * U
          - 2.0 * Ca * Af * (1.0 - A) * (1.0 - A) / (Pi * Pi)
            * SIN(Pi * U / (2.0 * Af * (1.0 - A)) + (1.0 - 2.0 * A) * Pi / (2.0 * (1.0 - A)));
    P := F_ProfileModSine(U, A, Af);
    ASSERT_NEAR(P.S, F2, 1.0E-14, 'f2');
    U := Af + (1.0 - (1.0 - Af) * A - Af) * INT_TO_LREAL(K) / 10.0;
    F3 := 1.0 - 2.0 * Ca * (1.0 - Af) * (1.0 - 2.0 * A) / (Pi * Pi) - Ca * A / Pi * (1.0 - U)
          + 2.0 * Ca * (1.0 - Af) * (1.0 - A) * (1.0 - A) / (Pi * Pi)
            * SIN(Pi * (1.0 - U) / (2.0 * (1.0 - Af) * (1.0 - A)) + (1.0 - 2.0 * A) * Pi / (2.0 * (1.0 - A)));
    P := F_ProfileModSine(U, A, Af);
    ASSERT_NEAR(P.S, F3, 1.0E-14, 'f3');
  END_FOR;
END_TEST

TEST 'laws: out-of-range u and bad parameters give a law at rest'
  VAR P : ST_ProfilePoint; Nan : LREAL; END_VAR
  Nan := SQRT(LREAL#-1.0);
  P := F_ProfileModSine(Nan, 0.125, 0.5);
  ASSERT_EQ(P.S, 0.0);  ASSERT_EQ(P.V, 0.0);  ASSERT_EQ(P.A, 0.0);
  P := F_ProfileModSine(0.3, Nan, 0.5);
  ASSERT_EQ(P.S, 0.0);  ASSERT_EQ(P.V, 0.0);
  P := F_ProfileModSine(0.3, 0.125, 1.0);
  ASSERT_EQ(P.S, 0.0);
  P := F_ProfileModSine(1.5, 0.125, 0.5);
  ASSERT_EQ(P.S, 1.0);  ASSERT_EQ(P.V, 0.0);
  P := F_ProfileSCurve(-0.1);
  ASSERT_EQ(P.S, 0.0);
  P := F_ProfileCubic(2.0);
  ASSERT_EQ(P.S, 1.0);  ASSERT_EQ(P.A, 0.0);
  P := F_ProfileTrapezoid(Nan);
  ASSERT_EQ(P.S, 0.0);
  P := F_ProfileSCurveGen(0.3, 0.3, 0.2);  (* no room for constant acceleration *)
  ASSERT_EQ(P.S, 0.0);
END_TEST
