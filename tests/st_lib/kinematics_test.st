(* ===========================================================================
   kinematics_test.st - unit tests of st_lib/kinematics (IK, FK, passive
   angles, Jacobian, Jacobian time derivative).
   Expected numbers come from an independent computation (sympy/numpy/
   mpmath: IK as ATAN2(Cz, Cx) - ACOS(K/|C_xz|), FK by Newton iteration on
   that IK or on the three sphere equations, J as the inverse of the
   symbolic derivative of the IK), not from the ST.
   =========================================================================== *)

TEST 'IK of the origin [0, 0, 0.700] m'
  VAR Res : ST_IkResult; END_VAR
  Res := F_DeltaIk(F_DeltaGeometryThesis(1.0), 0.0, 0.0, 0.7);
  ASSERT_TRUE(Res.Error = KinOk);
  ASSERT_NEAR(Res.Theta[1], 0.17741940890290753, 1.0E-12);
  ASSERT_NEAR(Res.Theta[2], 0.17741940890290753, 1.0E-12);
  ASSERT_NEAR(Res.Theta[3], 0.17741940890290753, 1.0E-12);
END_TEST

TEST 'IK at the thesis path end points matches the independent IK'
  VAR Geo : ST_DeltaGeometry; Res : ST_IkResult; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  Res := F_DeltaIk(Geo, 0.15, 0.0, 0.75);
  ASSERT_TRUE(Res.Error = KinOk);
  ASSERT_NEAR(Res.Theta[1], 0.06396868969552516, 1.0E-12);
  ASSERT_NEAR(Res.Theta[2], 0.47797935297199023, 1.0E-12);
  ASSERT_NEAR(Res.Theta[3], 0.47797935297199023, 1.0E-12);
  Res := F_DeltaIk(Geo, -0.15, 0.0, 0.75);
  ASSERT_NEAR(Res.Theta[1], 0.6022147078051594, 1.0E-12);
  ASSERT_NEAR(Res.Theta[2], 0.20649266373941266, 1.0E-12);
  ASSERT_NEAR(Res.Theta[3], 0.20649266373941222, 1.0E-12);
  Res := F_DeltaIk(Geo, 0.2, 0.2, 0.75);
  ASSERT_NEAR(Res.Theta[1], 0.07920243491209078, 1.0E-12);
  ASSERT_NEAR(Res.Theta[2], 0.32131120714130645, 1.0E-12);
  ASSERT_NEAR(Res.Theta[3], 0.8866374261896439, 1.0E-12);
  Res := F_DeltaIk(Geo, -0.05, 0.2, 0.75);
  ASSERT_NEAR(Res.Theta[1], 0.4724590108918103, 1.0E-12);
  ASSERT_NEAR(Res.Theta[2], 0.010295903104292847, 1.0E-12);
  ASSERT_NEAR(Res.Theta[3], 0.6361051767659252, 1.0E-12);
  Res := F_DeltaIk(Geo, 0.1, -0.12, 0.62);
  ASSERT_NEAR(Res.Theta[1], -0.22039658460073586, 1.0E-12, 'elbow above the horizontal');
  ASSERT_NEAR(Res.Theta[2], 0.34757118700125034, 1.0E-12);
  ASSERT_NEAR(Res.Theta[3], -0.11141357077650094, 1.0E-12);
  Res := F_DeltaIk(Geo, 0.0, 0.0, 0.9);
  ASSERT_NEAR(Res.Theta[1], 0.6645968066680972, 1.0E-12);
END_TEST

TEST 'IK above the base uses the ATAN2 branch and wraps into (-pi, pi]'
  VAR Geo : ST_DeltaGeometry; Res : ST_IkResult; Fk : ST_FkResult; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  (* Cz + SQRT(Cx^2 + Cz^2 - K^2) < 0 on arms 1 and 2; platform below the
     (almost vertical) elbow plane, so in the assembly mode of F_DeltaFk *)
  Res := F_DeltaIk(Geo, 0.45, 0.8, -0.2);
  ASSERT_TRUE(Res.Error = KinOk);
  ASSERT_NEAR(Res.Theta[1], -0.8637388824726822, 1.0E-12);
  ASSERT_NEAR(Res.Theta[2], -1.0048775193794894, 1.0E-12);
  ASSERT_NEAR(Res.Theta[3], 2.7983278153166167, 1.0E-12);
  Fk := F_DeltaFk(Geo, Res.Theta);
  ASSERT_TRUE(Fk.Error = KinOk);
  ASSERT_NEAR(Fk.Pos.X, 0.45, 1.0E-12, 'round trip x');
  ASSERT_NEAR(Fk.Pos.Y, 0.8, 1.0E-12, 'round trip y');
  ASSERT_NEAR(Fk.Pos.Z, -0.2, 1.0E-12, 'round trip z');
END_TEST

TEST 'IK rejects points reachable only in the other assembly mode'
  VAR Geo : ST_DeltaGeometry; Res : ST_IkResult; Fk : ST_FkResult; Q : T_Joint3;
      Dyn : ST_DeltaDynResult; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  (* [0, 0, -0.9]: the equations of every arm are solved by
     theta = -2.8072932017509498 rad (elbows at z = -0.1139 m), but the point
     is above the elbow plane; F_DeltaFk of those angles is its mirror image *)
  Res := F_DeltaIk(Geo, 0.0, 0.0, -0.9);
  ASSERT_TRUE(Res.Error = KinWrongAssemblyMode);
  ASSERT_NEAR(Res.Theta[1], 0.0, 0.0, 'zero on error');
  ASSERT_NEAR(Res.Theta[2], 0.0, 0.0, 'zero on error');
  ASSERT_NEAR(Res.Theta[3], 0.0, 0.0, 'zero on error');
  Q[1] := -2.8072932017509498; Q[2] := -2.8072932017509498; Q[3] := -2.8072932017509498;
  Fk := F_DeltaFk(Geo, Q);
  ASSERT_TRUE(Fk.Error = KinOk);
  ASSERT_NEAR(Fk.Pos.X, 0.0, 1.0E-12, 'mirror point');
  ASSERT_NEAR(Fk.Pos.Y, 0.0, 1.0E-12, 'mirror point');
  ASSERT_NEAR(Fk.Pos.Z, 0.6722934058627776, 1.0E-12, 'mirror point, below the elbows');
  (* and the task-space dynamics pass the error on *)
  Dyn := F_DeltaDynTask(Geo, F_DeltaMassRobot(9.81), F_Vec3(0.0, 0.0, -0.9),
                        F_Vec3(0.0, 0.0, 0.0), F_Vec3(0.0, 0.0, 0.0));
  ASSERT_TRUE(Dyn.Error = KinWrongAssemblyMode);
END_TEST

TEST 'IK/FK round trips at several poses'
  VAR Geo : ST_DeltaGeometry; Ik : ST_IkResult; Fk : ST_FkResult;
      I : INT; Px : LREAL; Py : LREAL; Pz : LREAL; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  FOR I := 1 TO 8 DO
    IF I = 1 THEN Px := 0.0; Py := 0.0; Pz := 0.7;
    ELSIF I = 2 THEN Px := 0.15; Py := 0.0; Pz := 0.75;
    ELSIF I = 3 THEN Px := -0.15; Py := 0.0; Pz := 0.75;
    ELSIF I = 4 THEN Px := 0.2; Py := 0.2; Pz := 0.75;
    ELSIF I = 5 THEN Px := -0.2; Py := -0.2; Pz := 0.75;
    ELSIF I = 6 THEN Px := -0.05; Py := 0.2; Pz := 0.75;
    ELSIF I = 7 THEN Px := 0.1; Py := -0.12; Pz := 0.62;
    ELSE Px := -0.3; Py := 0.25; Pz := 0.95;
    END_IF;
    Ik := F_DeltaIk(Geo, Px, Py, Pz);
    ASSERT_TRUE(Ik.Error = KinOk, 'IK ok');
    Fk := F_DeltaFk(Geo, Ik.Theta);
    ASSERT_TRUE(Fk.Error = KinOk, 'FK ok');
    ASSERT_NEAR(Fk.Pos.X, Px, 1.0E-12, 'x round trip');
    ASSERT_NEAR(Fk.Pos.Y, Py, 1.0E-12, 'y round trip');
    ASSERT_NEAR(Fk.Pos.Z, Pz, 1.0E-12, 'z round trip');
  END_FOR;
END_TEST

TEST 'FK matches the independent FK and IK inverts it'
  VAR Geo : ST_DeltaGeometry; Q : T_Joint3; Fk : ST_FkResult; Ik : ST_IkResult; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  Q[1] := 0.3; Q[2] := -0.1; Q[3] := 0.5;
  Fk := F_DeltaFk(Geo, Q);
  ASSERT_TRUE(Fk.Error = KinOk);
  ASSERT_NEAR(Fk.Pos.X, -0.029961046199692865, 1.0E-12);
  ASSERT_NEAR(Fk.Pos.Y, 0.1776501429021326, 1.0E-12);
  ASSERT_NEAR(Fk.Pos.Z, 0.6996068342194991, 1.0E-12);
  Ik := F_DeltaIkVec(Geo, Fk.Pos);
  ASSERT_NEAR(Ik.Theta[1], 0.3, 1.0E-12);
  ASSERT_NEAR(Ik.Theta[2], -0.1, 1.0E-12);
  ASSERT_NEAR(Ik.Theta[3], 0.5, 1.0E-12);
  Q[1] := 0.0; Q[2] := 0.0; Q[3] := 0.0;
  Fk := F_DeltaFk(Geo, Q);
  ASSERT_NEAR(Fk.Pos.X, 0.0, 1.0E-12, 'arms horizontal: on the axis');
  ASSERT_NEAR(Fk.Pos.Y, 0.0, 1.0E-12);
  ASSERT_NEAR(Fk.Pos.Z, 0.6345289591500141, 1.0E-12);
  Q[1] := 1.0; Q[2] := 0.6; Q[3] := 0.8;
  Fk := F_DeltaFk(Geo, Q);
  ASSERT_NEAR(Fk.Pos.X, -0.13832773223721215, 1.0E-12);
  ASSERT_NEAR(Fk.Pos.Y, 0.07435858964969468, 1.0E-12);
  ASSERT_NEAR(Fk.Pos.Z, 0.9382946472639885, 1.0E-12);
END_TEST

TEST 'IK reports unreachable poses'
  VAR Geo : ST_DeltaGeometry; Res : ST_IkResult; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  Res := F_DeltaIk(Geo, 0.0, 0.0, 1.5);
  ASSERT_TRUE(Res.Error = KinUnreachable, 'too far below');
  ASSERT_NEAR(Res.Theta[1], 0.0, 0.0, 'zero on error');
  Res := F_DeltaIk(Geo, 0.9, 0.0, 0.7);
  ASSERT_TRUE(Res.Error = KinUnreachable, 'too far out on arm 1');
  Res := F_DeltaIk(Geo, -0.5, -0.9, 0.7);
  ASSERT_TRUE(Res.Error = KinUnreachable, 'too far out on arm 3');
  ASSERT_NEAR(Res.Theta[1], 0.0, 0.0, 'zero on error');
  ASSERT_NEAR(Res.Theta[2], 0.0, 0.0, 'zero on error');
  Res := F_DeltaIk(Geo, 1.0E5, 0.0, 0.7);
  ASSERT_TRUE(Res.Error = KinUnreachable, 'large but finite');
END_TEST

TEST 'IK and FK reject NaN and infinite inputs'
  VAR Geo : ST_DeltaGeometry; Res : ST_IkResult; Fk : ST_FkResult; Q : T_Joint3;
      Zero : LREAL; NanV : LREAL; InfV : LREAL; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  Zero := 0.0;
  NanV := Zero / Zero;
  InfV := 1.0 / Zero;
  Res := F_DeltaIk(Geo, NanV, 0.0, 0.7);
  ASSERT_TRUE(Res.Error = KinNotFinite, 'NaN x');
  Res := F_DeltaIk(Geo, 0.0, NanV, 0.7);
  ASSERT_TRUE(Res.Error = KinNotFinite, 'NaN y');
  Res := F_DeltaIk(Geo, 0.0, 0.0, NanV);
  ASSERT_TRUE(Res.Error = KinNotFinite, 'NaN z');
  Res := F_DeltaIk(Geo, 0.0, 0.0, InfV);
  ASSERT_TRUE(Res.Error = KinNotFinite, '+inf z');
  Res := F_DeltaIk(Geo, -InfV, 0.0, 0.7);
  ASSERT_TRUE(Res.Error = KinNotFinite, '-inf x');
  Q[1] := 0.1; Q[2] := NanV; Q[3] := 0.1;
  Fk := F_DeltaFk(Geo, Q);
  ASSERT_TRUE(Fk.Error = KinNotFinite, 'NaN theta');
  Q[2] := InfV;
  Fk := F_DeltaFk(Geo, Q);
  ASSERT_TRUE(Fk.Error = KinNotFinite, 'inf theta');
  ASSERT_NEAR(Fk.Pos.Z, 0.0, 0.0, 'zero on error');
END_TEST

TEST 'FK reports non-intersecting spheres and a degenerate geometry'
  VAR Geo : ST_DeltaGeometry; Fk : ST_FkResult; Q : T_Joint3; END_VAR
  (* passive arms of 0.3 m cannot reach from elbows on a 0.497 m circle *)
  Geo := F_DeltaGeometryMake(0.2, 0.347, 0.3, 0.05, 0.0, 2.0943951023931957, 4.1887902047863905);
  Q[1] := 0.0; Q[2] := 0.0; Q[3] := 0.0;
  Fk := F_DeltaFk(Geo, Q);
  ASSERT_TRUE(Fk.Error = KinUnreachable);
  (* all arms at the same azimuth and two equal angles: two elbows coincide,
     the spheres meet in a circle *)
  Geo := F_DeltaGeometryMake(0.2, 0.347, 0.806, 0.05, 0.0, 0.0, 0.0);
  Q[1] := 0.1; Q[2] := 0.1; Q[3] := 0.3;
  Fk := F_DeltaFk(Geo, Q);
  ASSERT_TRUE(Fk.Error = KinSingular);
  ASSERT_NEAR(Fk.Pos.Z, 0.0, 0.0, 'zero on error');
  (* distinct angles: the elbows lie on the circle of radius a about
     [R - r, 0, 0] in the plane y = 0 (vertical elbow plane, both solutions at
     z = 0); a regular three-sphere problem, solved on the side of
     N = (B2 - B1) x (B3 - B1): y = -SQRT(b^2 - a^2) *)
  Q[1] := 0.1; Q[2] := 0.2; Q[3] := 0.3;
  Fk := F_DeltaFk(Geo, Q);
  ASSERT_TRUE(Fk.Error = KinOk);
  ASSERT_NEAR(Fk.Pos.X, 0.15, 1.0E-12);
  ASSERT_NEAR(Fk.Pos.Y, -0.72747989662945326, 1.0E-12);
  ASSERT_NEAR(Fk.Pos.Z, 0.0, 1.0E-12);
END_TEST

TEST 'FK is accurate when the elbow plane is vertical'
  VAR Geo : ST_DeltaGeometry; Fk : ST_FkResult; Q : T_Joint3; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  (* theta2 = theta3 = 2.5 rad and theta1 = ACOS((-(a*COS(2.5) + R - r)/2 - (R - r))/a):
     the three elbows project onto one line, a regular folded pose *)
  Q[1] := 1.8212496639495772; Q[2] := 2.5; Q[3] := 2.5;
  Fk := F_DeltaFk(Geo, Q);
  ASSERT_TRUE(Fk.Error = KinOk, 'on the vertical plane: regular, not Singular');
  (* the two solutions differ only in x (mirror images in the plane x = 0.0640), same z *)
  ASSERT_TRUE((ABS(Fk.Pos.X - 0.86217023649158842) < 1.0E-12)
              OR (ABS(Fk.Pos.X + 0.73417340189680243) < 1.0E-12), 'one of the two solutions');
  ASSERT_NEAR(Fk.Pos.Y, 0.0, 1.0E-12);
  ASSERT_NEAR(Fk.Pos.Z, 0.224112303238189, 1.0E-12);
  (* 1e-7 rad off it the branch with the larger z is well defined *)
  Q[1] := 1.8212497639495772;
  Fk := F_DeltaFk(Geo, Q);
  ASSERT_TRUE(Fk.Error = KinOk);
  ASSERT_NEAR(Fk.Pos.X, 0.86217023234461073, 1.0E-12);
  ASSERT_NEAR(Fk.Pos.Y, 0.0, 1.0E-12);
  ASSERT_NEAR(Fk.Pos.Z, 0.22411250454496414, 1.0E-12);
END_TEST

TEST 'passive angles reproduce the chain closure of eq. 3-1'
  VAR Geo : ST_DeltaGeometry; Ik : ST_IkResult; Pa : ST_IkPassiveResult; I : INT;
      Px : LREAL; Py : LREAL; Pz : LREAL; Cx : LREAL; Cy : LREAL; S3 : LREAL; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  Px := 0.12; Py := -0.07; Pz := 0.73;
  Ik := F_DeltaIk(Geo, Px, Py, Pz);
  Pa := F_DeltaIkPassive(Geo, Ik.Theta, F_Vec3(Px, Py, Pz));
  ASSERT_TRUE(Pa.Error = KinOk);
  FOR I := 1 TO 3 DO
    Cx := Geo.CosAzimuth[I] * Px + Geo.SinAzimuth[I] * Py - 0.15;
    Cy := -Geo.SinAzimuth[I] * Px + Geo.CosAzimuth[I] * Py;
    S3 := SIN(Pa.Theta3[I]);
    ASSERT_NEAR(0.347 * COS(Ik.Theta[I]) + 0.806 * S3 * COS(Ik.Theta[I] + Pa.Theta2[I]), Cx, 1.0E-12, 'Cx');
    ASSERT_NEAR(0.806 * COS(Pa.Theta3[I]), Cy, 1.0E-12, 'Cy');
    ASSERT_NEAR(0.347 * SIN(Ik.Theta[I]) + 0.806 * S3 * SIN(Ik.Theta[I] + Pa.Theta2[I]), Pz, 1.0E-12, 'Cz');
  END_FOR;
  Pa := F_DeltaIkPassive(Geo, Ik.Theta, F_Vec3(0.0, 0.9, 0.7));
  ASSERT_TRUE(Pa.Error = KinUnreachable, '|Cy| > b');
END_TEST

TEST 'Jacobian matches the independent symbolic Jacobian'
  VAR Geo : ST_DeltaGeometry; Ik : ST_IkResult; Jac : ST_DeltaJacobian; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  Ik := F_DeltaIk(Geo, 0.1, -0.05, 0.72);
  Jac := F_DeltaJacobian(Geo, Ik.Theta, F_Vec3(0.1, -0.05, 0.72));
  ASSERT_TRUE(Jac.Error = KinOk);
  ASSERT_NEAR(Jac.J.M[1, 1], -0.3175721461608894, 1.0E-12);
  ASSERT_NEAR(Jac.J.M[1, 2], 0.1937450520623858, 1.0E-12);
  ASSERT_NEAR(Jac.J.M[1, 3], 0.18746385497198934, 1.0E-12);
  ASSERT_NEAR(Jac.J.M[2, 1], -0.007592849392113318, 1.0E-12);
  ASSERT_NEAR(Jac.J.M[2, 2], -0.32629903920060177, 1.0E-12);
  ASSERT_NEAR(Jac.J.M[2, 3], 0.2998716531654589, 1.0E-12);
  ASSERT_NEAR(Jac.J.M[3, 1], 0.1773631970775188, 1.0E-12);
  ASSERT_NEAR(Jac.J.M[3, 2], 0.0864155272568693, 1.0E-12);
  ASSERT_NEAR(Jac.J.M[3, 3], 0.12758547387013672, 1.0E-12);
END_TEST

TEST 'Jacobian maps IK finite differences back to the platform velocity'
  VAR Geo : ST_DeltaGeometry; P0 : ST_Vec3; V : ST_Vec3; Ik0 : ST_IkResult;
      Ikp : ST_IkResult; Ikm : ST_IkResult; Jac : ST_DeltaJacobian; Qd : T_Joint3;
      Xd : ST_Vec3; H : LREAL; I : INT; K : INT; Row : LREAL; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  H := 1.0E-6;
  FOR K := 1 TO 3 DO
    IF K = 1 THEN P0 := F_Vec3(0.1, -0.05, 0.72); V := F_Vec3(0.8, -0.3, 0.4);
    ELSIF K = 2 THEN P0 := F_Vec3(-0.2, 0.15, 0.8); V := F_Vec3(-0.2, 0.9, -0.5);
    ELSE P0 := F_Vec3(0.0, 0.0, 0.7); V := F_Vec3(0.0, 0.0, 1.0);
    END_IF;
    Ik0 := F_DeltaIkVec(Geo, P0);
    Ikp := F_DeltaIkVec(Geo, F_Vec3Add(P0, F_Vec3Scale(V, H)));
    Ikm := F_DeltaIkVec(Geo, F_Vec3Sub(P0, F_Vec3Scale(V, H)));
    FOR I := 1 TO 3 DO
      Qd[I] := (Ikp.Theta[I] - Ikm.Theta[I]) / (2.0 * H);
    END_FOR;
    Jac := F_DeltaJacobian(Geo, Ik0.Theta, P0);
    ASSERT_TRUE(Jac.Error = KinOk);
    Xd := F_Mat3MulJoint(Jac.J, Qd);
    ASSERT_NEAR(Xd.X, V.X, 1.0E-8, 'J * dq/dt = dX/dt, x');
    ASSERT_NEAR(Xd.Y, V.Y, 1.0E-8, 'J * dq/dt = dX/dt, y');
    ASSERT_NEAR(Xd.Z, V.Z, 1.0E-8, 'J * dq/dt = dX/dt, z');
    (* eq. 3-15 row by row: Jx*Xd = Jq*qd *)
    FOR I := 1 TO 3 DO
      Row := Jac.Jx.M[I, 1] * V.X + Jac.Jx.M[I, 2] * V.Y + Jac.Jx.M[I, 3] * V.Z;
      ASSERT_NEAR(Row, Jac.Jq[I] * Qd[I], 1.0E-9, 'eq. 3-15');
    END_FOR;
  END_FOR;
END_TEST

TEST 'Jacobian internals: JxInv is the inverse, rows have length b'
  VAR Geo : ST_DeltaGeometry; Ik : ST_IkResult; Jac : ST_DeltaJacobian; P : ST_Mat3;
      I : INT; K : INT; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  Ik := F_DeltaIk(Geo, -0.13, 0.08, 0.68);
  Jac := F_DeltaJacobian(Geo, Ik.Theta, F_Vec3(-0.13, 0.08, 0.68));
  P := F_Mat3Mul(Jac.Jx, Jac.JxInv);
  FOR I := 1 TO 3 DO
    ASSERT_NEAR(Jac.Jx.M[I, 1] * Jac.Jx.M[I, 1] + Jac.Jx.M[I, 2] * Jac.Jx.M[I, 2]
                + Jac.Jx.M[I, 3] * Jac.Jx.M[I, 3], 0.806 * 0.806, 1.0E-12, 'rod length');
    FOR K := 1 TO 3 DO
      IF I = K THEN
        ASSERT_NEAR(P.M[I, K], 1.0, 1.0E-12);
      ELSE
        ASSERT_NEAR(P.M[I, K], 0.0, 1.0E-12);
      END_IF;
    END_FOR;
  END_FOR;
  ASSERT_NEAR(Jac.DetJx, F_Mat3Det(Jac.Jx), 1.0E-15);
END_TEST

TEST 'singularity measures'
  VAR Geo : ST_DeltaGeometry; Ik : ST_IkResult; Jac : ST_DeltaJacobian; Zm : LREAL;
      Zero : LREAL; Q0 : T_Joint3; Dyn : ST_DeltaDynResult; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  Ik := F_DeltaIk(Geo, 0.0, 0.0, 0.7);
  Jac := F_DeltaJacobian(Geo, Ik.Theta, F_Vec3(0.0, 0.0, 0.7));
  ASSERT_GT(Jac.ParallelMeasure, 0.3, 'home is far from parallel singularities');
  ASSERT_LE(Jac.ParallelMeasure, 1.0);
  ASSERT_GT(Jac.SerialMeasure, 0.5, 'home is far from serial singularities');
  ASSERT_LE(Jac.SerialMeasure, 1.0);
  (* arms and rods nearly aligned at the bottom of the workspace:
     z_max = SQRT((a+b)^2 - (R-r)^2) = 1.14320339... m *)
  Zm := SQRT(LREAL#1.153 * LREAL#1.153 - LREAL#0.15 * LREAL#0.15);
  Ik := F_DeltaIk(Geo, 0.0, 0.0, Zm - 1.0E-6);
  ASSERT_TRUE(Ik.Error = KinOk);
  Jac := F_DeltaJacobian(Geo, Ik.Theta, F_Vec3(0.0, 0.0, Zm - 1.0E-6));
  ASSERT_TRUE(Jac.Error = KinOk);
  ASSERT_LT(Jac.SerialMeasure, 0.01, 'near the serial singularity');
  Ik := F_DeltaIk(Geo, 0.0, 0.0, Zm + 1.0E-6);
  ASSERT_TRUE(Ik.Error = KinUnreachable, 'just beyond it');
  (* rods coplanar (all horizontal: elbows and platform at z = 0): parallel
     singularity; the pair is not a valid pose but exercises the guard *)
  Q0[1] := 0.0; Q0[2] := 0.0; Q0[3] := 0.0;
  Jac := F_DeltaJacobian(Geo, Q0, F_Vec3(0.0, 0.0, 0.0));
  ASSERT_TRUE(Jac.Error = KinSingular, 'parallel singularity');
  ASSERT_NEAR(Jac.ParallelMeasure, 0.0, 1.0E-15);
  ASSERT_NEAR(Jac.J.M[1, 1], 0.0, 0.0, 'zero J on error');
  Dyn := F_DeltaDynJointKin(Geo, F_DeltaMassRobot(9.81), Jac, Q0, Q0);
  ASSERT_TRUE(Dyn.Error = KinSingular, 'dynamics refuse it');
  (* NaN position *)
  Zero := 0.0;
  Jac := F_DeltaJacobian(Geo, Ik.Theta, F_Vec3(Zero / Zero, 0.0, 0.7));
  ASSERT_TRUE(Jac.Error = KinNotFinite);
END_TEST

TEST 'JacobianDot equals finite differences of J along a motion'
  VAR Geo : ST_DeltaGeometry; P0 : ST_Vec3; V : ST_Vec3; A : ST_Vec3; Pp : ST_Vec3; Pm : ST_Vec3;
      Ik0 : ST_IkResult; Ikp : ST_IkResult; Ikm : ST_IkResult;
      Jac : ST_DeltaJacobian; Jp : ST_DeltaJacobian; Jm : ST_DeltaJacobian;
      Jd : ST_DeltaJacobianDot; Qd : T_Joint3; H : LREAL; I : INT; K : INT; L : INT;
      Fd : LREAL; RefScale : LREAL; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  H := 1.0E-5;
  FOR L := 1 TO 2 DO
    IF L = 1 THEN
      P0 := F_Vec3(0.1, -0.05, 0.72); V := F_Vec3(0.8, -0.3, 0.4); A := F_Vec3(5.0, 3.0, -7.0);
    ELSE
      P0 := F_Vec3(-0.2, 0.2, 0.78); V := F_Vec3(-1.5, 0.4, 0.9); A := F_Vec3(-20.0, 0.0, 10.0);
    END_IF;
    (* motion P(t) = P0 + V*t + A*t^2/2 *)
    Pp := F_Vec3Add(P0, F_Vec3Add(F_Vec3Scale(V, H), F_Vec3Scale(A, 0.5 * H * H)));
    Pm := F_Vec3Add(P0, F_Vec3Add(F_Vec3Scale(V, -H), F_Vec3Scale(A, 0.5 * H * H)));
    Ik0 := F_DeltaIkVec(Geo, P0);
    Ikp := F_DeltaIkVec(Geo, Pp);
    Ikm := F_DeltaIkVec(Geo, Pm);
    Jac := F_DeltaJacobian(Geo, Ik0.Theta, P0);
    Jp := F_DeltaJacobian(Geo, Ikp.Theta, Pp);
    Jm := F_DeltaJacobian(Geo, Ikm.Theta, Pm);
    (* exact joint velocity from eq. 3-15 *)
    FOR I := 1 TO 3 DO
      Qd[I] := (Jac.Jx.M[I, 1] * V.X + Jac.Jx.M[I, 2] * V.Y + Jac.Jx.M[I, 3] * V.Z) / Jac.Jq[I];
    END_FOR;
    Jd := F_DeltaJacobianDot(Geo, Jac, Qd, V);
    ASSERT_TRUE(Jd.Error = KinOk);
    RefScale := 0.0;
    FOR I := 1 TO 3 DO
      FOR K := 1 TO 3 DO
        RefScale := MAX(RefScale, ABS(Jd.JDot.M[I, K]));
      END_FOR;
    END_FOR;
    ASSERT_GT(RefScale, 0.05, 'JDot is not trivially zero');
    FOR I := 1 TO 3 DO
      Fd := (Jp.Jq[I] - Jm.Jq[I]) / (2.0 * H);
      ASSERT_NEAR(Jd.JqDot[I], Fd, 1.0E-7, 'JqDot');
      FOR K := 1 TO 3 DO
        Fd := (Jp.Jx.M[I, K] - Jm.Jx.M[I, K]) / (2.0 * H);
        ASSERT_NEAR(Jd.JxDot.M[I, K], Fd, 1.0E-7, 'JxDot');
        Fd := (Jp.J.M[I, K] - Jm.J.M[I, K]) / (2.0 * H);
        ASSERT_NEAR(Jd.JDot.M[I, K], Fd, 1.0E-7 * RefScale, 'JDot');
      END_FOR;
    END_FOR;
  END_FOR;
END_TEST
