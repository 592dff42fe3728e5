(* ===========================================================================
   common_test.st - unit tests of st_lib/common (math helpers, parameter sets).
   Expected values are exact or computed independently (numpy).
   =========================================================================== *)

TEST 'F_Atan2 covers the four quadrants and the axes'
  VAR Pi : LREAL; Zero : LREAL; NanV : LREAL; R : LREAL; END_VAR
  Pi := 3.14159265358979323846;
  ASSERT_NEAR(F_Atan2(1.0, 1.0), Pi / 4.0, 1.0E-15, 'Q1');
  ASSERT_NEAR(F_Atan2(1.0, -1.0), 3.0 * Pi / 4.0, 1.0E-15, 'Q2');
  ASSERT_NEAR(F_Atan2(-1.0, -1.0), -3.0 * Pi / 4.0, 1.0E-15, 'Q3');
  ASSERT_NEAR(F_Atan2(-1.0, 1.0), -Pi / 4.0, 1.0E-15, 'Q4');
  ASSERT_NEAR(F_Atan2(0.0, -2.0), Pi, 1.0E-15, 'negative x axis is +pi');
  ASSERT_NEAR(F_Atan2(3.0, 0.0), Pi / 2.0, 1.0E-15, '+y axis');
  ASSERT_NEAR(F_Atan2(-3.0, 0.0), -Pi / 2.0, 1.0E-15, '-y axis');
  ASSERT_NEAR(F_Atan2(0.0, 0.0), 0.0, 0.0, 'origin');
  ASSERT_NEAR(F_Atan2(0.5, 0.8660254037844386), Pi / 6.0, 1.0E-15, '30 deg');
  Zero := 0.0;
  NanV := Zero / Zero;
  R := F_Atan2(NanV, 1.0);
  ASSERT_TRUE(R <> R, 'NaN in, NaN out (y)');
  R := F_Atan2(1.0, NanV);
  ASSERT_TRUE(R <> R, 'NaN in, NaN out (x)');
END_TEST

TEST 'F_WrapPi wraps into (-pi, pi]'
  VAR Pi : LREAL; END_VAR
  Pi := 3.14159265358979323846;
  ASSERT_NEAR(F_WrapPi(0.5), 0.5, 0.0);
  ASSERT_NEAR(F_WrapPi(Pi + 0.5), -Pi + 0.5, 1.0E-15);
  ASSERT_NEAR(F_WrapPi(-Pi - 0.5), Pi - 0.5, 1.0E-15);
  ASSERT_NEAR(F_WrapPi(Pi), Pi, 0.0, 'pi stays pi');
  ASSERT_NEAR(F_WrapPi(-Pi), Pi, 1.0E-15, '-pi becomes pi');
END_TEST

TEST 'F_SmoothSign is odd, bounded and exact for Eps = 0'
  ASSERT_NEAR(F_SmoothSign(0.0, 0.01), 0.0, 0.0);
  ASSERT_NEAR(F_SmoothSign(0.01, 0.01), 0.70710678118654752, 1.0E-15, '1/sqrt(2) at Eps');
  ASSERT_NEAR(F_SmoothSign(-0.01, 0.01), -0.70710678118654752, 1.0E-15);
  ASSERT_NEAR(F_SmoothSign(0.1, 0.01), 0.99503719020998915, 1.0E-15, '10 Eps');
  ASSERT_LT(F_SmoothSign(100.0, 0.01), 1.0);
  ASSERT_GT(F_SmoothSign(100.0, 0.01), 0.99999999);
  ASSERT_NEAR(F_SmoothSign(-3.0, 0.0), -1.0, 0.0);
  ASSERT_NEAR(F_SmoothSign(3.0, 0.0), 1.0, 0.0);
  ASSERT_NEAR(F_SmoothSign(0.0, 0.0), 0.0, 0.0);
END_TEST

TEST 'F_IsFiniteBounded rejects NaN and inf'
  VAR Zero : LREAL; END_VAR
  Zero := 0.0;
  ASSERT_TRUE(F_IsFiniteBounded(1.0, 1.0E6));
  ASSERT_TRUE(F_IsFiniteBounded(-1.0E6, 1.0E6));
  ASSERT_FALSE(F_IsFiniteBounded(2.0E6, 1.0E6));
  ASSERT_FALSE(F_IsFiniteBounded(Zero / Zero, 1.0E6), 'NaN');
  ASSERT_FALSE(F_IsFiniteBounded(1.0 / Zero, 1.0E300), '+inf');
  ASSERT_FALSE(F_IsFiniteBounded(-1.0 / Zero, 1.0E300), '-inf');
END_TEST

TEST 'vector helpers'
  VAR U : ST_Vec3; V : ST_Vec3; W : ST_Vec3; END_VAR
  U := F_Vec3(1.0, 2.0, 3.0);
  V := F_Vec3(-2.0, 0.5, 4.0);
  ASSERT_NEAR(F_Vec3Dot(U, V), 11.0, 1.0E-15);
  W := F_Vec3Cross(U, V);
  ASSERT_NEAR(W.X, 6.5, 1.0E-15);
  ASSERT_NEAR(W.Y, -10.0, 1.0E-15);
  ASSERT_NEAR(W.Z, 4.5, 1.0E-15);
  ASSERT_NEAR(F_Vec3Dot(W, U), 0.0, 1.0E-14, 'cross is orthogonal');
  W := F_Vec3Sub(F_Vec3Add(U, V), F_Vec3Scale(V, 2.0));
  ASSERT_NEAR(W.X, 3.0, 1.0E-15);
  ASSERT_NEAR(W.Y, 1.5, 1.0E-15);
  ASSERT_NEAR(W.Z, -1.0, 1.0E-15);
  ASSERT_NEAR(F_Vec3Norm(F_Vec3(3.0, 4.0, 12.0)), 13.0, 1.0E-15);
END_TEST

TEST '3x3 inverse, solve, determinant and products'
  VAR A : ST_Mat3; Inv : ST_Mat3InvResult; P : ST_Mat3; S : ST_Vec3Result;
      V : ST_Vec3; Q : T_Joint3; I : INT; K : INT; END_VAR
  (* A = [[2, -1, 0], [1, 3, 2], [0, 1, 4]], det = 2*(12-2) + 1*(4-0) = 24 *)
  A.M[1, 1] := 2.0;  A.M[1, 2] := -1.0; A.M[1, 3] := 0.0;
  A.M[2, 1] := 1.0;  A.M[2, 2] := 3.0;  A.M[2, 3] := 2.0;
  A.M[3, 1] := 0.0;  A.M[3, 2] := 1.0;  A.M[3, 3] := 4.0;
  ASSERT_NEAR(F_Mat3Det(A), 24.0, 1.0E-13);
  Inv := F_Mat3Inverse(A, 1.0E-12);
  ASSERT_TRUE(Inv.Error = KinOk);
  ASSERT_NEAR(Inv.Det, 24.0, 1.0E-13);
  ASSERT_NEAR(Inv.Inv.M[1, 1], 10.0 / 24.0, 1.0E-15);
  ASSERT_NEAR(Inv.Inv.M[1, 2], 4.0 / 24.0, 1.0E-15);
  ASSERT_NEAR(Inv.Inv.M[3, 1], 1.0 / 24.0, 1.0E-15);
  P := F_Mat3Mul(A, Inv.Inv);
  FOR I := 1 TO 3 DO
    FOR K := 1 TO 3 DO
      IF I = K THEN
        ASSERT_NEAR(P.M[I, K], 1.0, 1.0E-14, 'A*inv(A) diagonal');
      ELSE
        ASSERT_NEAR(P.M[I, K], 0.0, 1.0E-14, 'A*inv(A) off-diagonal');
      END_IF;
    END_FOR;
  END_FOR;
  S := F_Mat3Solve(A, F_Vec3(1.0, 2.0, 3.0), 1.0E-12);
  ASSERT_TRUE(S.Error = KinOk);
  V := F_Mat3MulVec(A, S.V);
  ASSERT_NEAR(V.X, 1.0, 1.0E-14);
  ASSERT_NEAR(V.Y, 2.0, 1.0E-14);
  ASSERT_NEAR(V.Z, 3.0, 1.0E-14);
  V := F_Mat3TMulVec(A, F_Vec3(1.0, 1.0, 1.0));
  ASSERT_NEAR(V.X, 3.0, 0.0, 'column sums');
  ASSERT_NEAR(V.Y, 3.0, 0.0);
  ASSERT_NEAR(V.Z, 6.0, 0.0);
  Q[1] := 1.0; Q[2] := 0.0; Q[3] := -1.0;
  V := F_Mat3MulJoint(A, Q);
  ASSERT_NEAR(V.X, 2.0, 0.0);
  ASSERT_NEAR(V.Y, -1.0, 0.0);
  ASSERT_NEAR(V.Z, -4.0, 0.0);
  P := F_Mat3Transpose(A);
  ASSERT_NEAR(P.M[1, 2], 1.0, 0.0);
  ASSERT_NEAR(P.M[2, 1], -1.0, 0.0);
  P := F_Mat3Identity(2.5);
  ASSERT_NEAR(P.M[2, 2], 2.5, 0.0);
  ASSERT_NEAR(P.M[2, 3], 0.0, 0.0);
END_TEST

TEST '3x3 inverse and solve report a singular matrix'
  VAR A : ST_Mat3; Inv : ST_Mat3InvResult; S : ST_Vec3Result; END_VAR
  (* row 3 = row 1 + row 2 *)
  A.M[1, 1] := 1.0;  A.M[1, 2] := 2.0;  A.M[1, 3] := 3.0;
  A.M[2, 1] := 4.0;  A.M[2, 2] := 5.0;  A.M[2, 3] := 6.0;
  A.M[3, 1] := 5.0;  A.M[3, 2] := 7.0;  A.M[3, 3] := 9.0;
  Inv := F_Mat3Inverse(A, 1.0E-12);
  ASSERT_TRUE(Inv.Error = KinSingular);
  ASSERT_NEAR(Inv.Inv.M[1, 1], 0.0, 0.0, 'zero inverse on error');
  S := F_Mat3Solve(A, F_Vec3(1.0, 2.0, 3.0), 1.0E-12);
  ASSERT_TRUE(S.Error = KinSingular);
END_TEST

TEST 'thesis parameter sets'
  VAR G : ST_DeltaGeometry; M : ST_DeltaMass; END_VAR
  G := F_DeltaGeometryThesis(1.0);
  ASSERT_NEAR(G.BaseRadius, 0.200, 0.0);
  ASSERT_NEAR(G.ActiveArm, 0.347, 0.0);
  ASSERT_NEAR(G.PassiveArm, 0.806, 0.0);
  ASSERT_NEAR(G.PlatformRadius, 0.050, 0.0);
  ASSERT_NEAR(G.CosAzimuth[2], COS(G.Azimuth[2]), 1.0E-15, 'precomputed cos');
  ASSERT_NEAR(G.SinAzimuth[3], SIN(G.Azimuth[3]), 1.0E-15, 'precomputed sin');
  G := F_DeltaGeometryMake(0.2, 0.347, 0.806, 0.05, 0.0, 2.0943951023931957, 4.1887902047863905);
  ASSERT_NEAR(G.CosAzimuth[3], -0.5, 1.0E-15);
  ASSERT_NEAR(G.SinAzimuth[2], 0.8660254037844386, 1.0E-15);
  M := F_DeltaMassRobot(9.81);
  ASSERT_NEAR(M.MotorInertia, 2.0733E-4, 0.0);
  ASSERT_NEAR(M.GearRatio, 16.0, 0.0);
  ASSERT_NEAR(M.PlatformMass, 1.1766, 0.0);
  ASSERT_NEAR(M.ViscousFriction, 2.3, 0.0);
  ASSERT_NEAR(M.CoulombFriction, 1.3, 0.0);
  M := F_DeltaMassSimController(9.81);
  ASSERT_NEAR(M.MotorInertia, 1.8E-4, 0.0);
  ASSERT_NEAR(M.PlatformMass, 1.0, 0.0);
  ASSERT_NEAR(M.ViscousFriction, 0.0, 0.0);
  M := F_DeltaMassSimPlant(9.81);
  ASSERT_NEAR(M.PlatformMass, 1.8310481, 0.0);
  ASSERT_NEAR(M.RodMass, 0.42144, 0.0);
  ASSERT_NEAR(M.Gravity, 9.81, 0.0);
END_TEST
