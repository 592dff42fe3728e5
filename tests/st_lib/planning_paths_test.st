(* ===========================================================================
   planning_paths_test.st - the pick-and-place paths of st_lib/planning
   (eq. 3-38..3-43 with B = -delta, DIGEST section 7; section 5.3) and
   FB_PickPlaceTrajectory.
   =========================================================================== *)

TEST 'ellipse: passes through P1 and P2, vertical departure and arrival, apex delta towards the base'
  VAR Path : ST_EllipsePath; P : ST_PathPoint; TrajPt : ST_TrajPoint; K : INT; S, Lift, MaxLift, LineZ : LREAL;
      P1, P2 : ST_Vec3; END_VAR
  P1 := F_Vec3(0.2, 0.2, 0.75);  P2 := F_Vec3(-0.2, -0.2, 0.72);
  Path := F_EllipsePathMake(P1, P2, 0.025);
  ASSERT_TRUE(Path.Error = PlanOk);
  P := F_EllipsePoint(Path, 0.0);
  ASSERT_NEAR(P.Pos.X, P1.X, 1.0E-15);  ASSERT_NEAR(P.Pos.Y, P1.Y, 1.0E-15);  ASSERT_NEAR(P.Pos.Z, P1.Z, 1.0E-15);
  ASSERT_NEAR(P.D1.X, 0.0, 1.0E-15, 'vertical departure');  ASSERT_NEAR(P.D1.Y, 0.0, 1.0E-15);
  ASSERT_LT(P.D1.Z, 0.0, 'departs towards the base (z down)');
  P := F_EllipsePoint(Path, 1.0);
  ASSERT_NEAR(P.Pos.X, P2.X, 1.0E-15);  ASSERT_NEAR(P.Pos.Y, P2.Y, 1.0E-15);  ASSERT_NEAR(P.Pos.Z, P2.Z, 1.0E-15);
  ASSERT_NEAR(P.D1.X, 0.0, 1.0E-15, 'vertical arrival');  ASSERT_NEAR(P.D1.Y, 0.0, 1.0E-15);
  ASSERT_GT(P.D1.Z, 0.0, 'arrives moving down');
  (* timed: xd = yd = 0 at both ends for every law with V = 0 there and in between *)
  TrajPt := F_EllipseAtTime(Path, LawModifiedSine, 0.125, 0.62, 0.3, 1.0E-4);
  ASSERT_LT(ABS(TrajPt.Vel.X) + ABS(TrajPt.Vel.Y), 1.0E-6 * ABS(TrajPt.Vel.Z) + 1.0E-12, 'departure vertical in time');
  TrajPt := F_EllipseAtTime(Path, LawModifiedSine, 0.125, 0.62, 0.3, 0.3);
  ASSERT_NEAR(TrajPt.Vel.X, 0.0, 1.0E-15);  ASSERT_NEAR(TrajPt.Vel.Y, 0.0, 1.0E-15);  ASSERT_NEAR(TrajPt.Vel.Z, 0.0, 1.0E-15);
  (* the lift above the P1-P2 line (towards the base: smaller z) peaks at delta at s = 1/2 *)
  MaxLift := 0.0;
  FOR K := 0 TO 1000 DO
    S := INT_TO_LREAL(K) / 1000.0;
    P := F_EllipsePoint(Path, S);
    (* the straight line P1 -> P2 at the same horizontal position *)
    LineZ := P1.Z + (P2.Z - P1.Z) * (P1.X - P.Pos.X) / (P1.X - P2.X);
    Lift := LineZ - P.Pos.Z;
    ASSERT_GE(Lift, -1.0E-15, 'never below the line');
    MaxLift := MAX(MaxLift, Lift);
    ASSERT_NEAR(P.Pos.X - P.Pos.Y, 0.0, 1.0E-15, 'stays in the vertical plane of P1, P2');
  END_FOR;
  ASSERT_NEAR(MaxLift, 0.025, 1.0E-12, 'apex at height delta');
  P := F_EllipsePoint(Path, 0.5);
  ASSERT_NEAR(0.5 * (P1.Z + P2.Z) - P.Pos.Z, 0.025, 1.0E-15, 'apex at s = 1/2');
END_TEST

TEST 'ellipse: derivatives agree with central differences; bad input rejected'
  VAR Path : ST_EllipsePath; Pm, P0, Pp : ST_PathPoint; K : INT; S, H : LREAL; Nan : LREAL; END_VAR
  Path := F_EllipsePathMake(F_Vec3(-0.05, 0.2, 0.75), F_Vec3(0.05, -0.2, 0.75), 0.025);
  H := 1.0E-6;
  FOR K := 1 TO 19 DO
    S := INT_TO_LREAL(K) / 20.0;
    Pm := F_EllipsePoint(Path, S - H);  P0 := F_EllipsePoint(Path, S);  Pp := F_EllipsePoint(Path, S + H);
    ASSERT_NEAR((Pp.Pos.X - Pm.Pos.X) / (2.0 * H), P0.D1.X, 1.0E-8);
    ASSERT_NEAR((Pp.Pos.Y - Pm.Pos.Y) / (2.0 * H), P0.D1.Y, 1.0E-8);
    ASSERT_NEAR((Pp.Pos.Z - Pm.Pos.Z) / (2.0 * H), P0.D1.Z, 1.0E-8);
    ASSERT_NEAR((Pp.D1.X - Pm.D1.X) / (2.0 * H), P0.D2.X, 1.0E-7);
    ASSERT_NEAR((Pp.D1.Z - Pm.D1.Z) / (2.0 * H), P0.D2.Z, 1.0E-7);
  END_FOR;
  Nan := SQRT(LREAL#-1.0);
  Path := F_EllipsePathMake(F_Vec3(Nan, 0.0, 0.7), F_Vec3(0.1, 0.0, 0.7), 0.025);
  ASSERT_TRUE(Path.Error = PlanBadInput, 'NaN');
  Path := F_EllipsePathMake(F_Vec3(0.0, 0.0, 0.7), F_Vec3(0.1, 0.0, 0.7), -0.01);
  ASSERT_TRUE(Path.Error = PlanBadInput, 'negative height');
  Path := F_EllipsePathMake(F_Vec3(0.1, 0.0, 0.7), F_Vec3(0.1, 0.0, 0.7), 0.0);
  ASSERT_TRUE(Path.Error = PlanBadInput, 'no motion');
  Path := F_EllipsePathMake(F_Vec3(0.1, 0.0, 0.7), F_Vec3(0.1, 0.0, 0.7), 0.02);
  ASSERT_TRUE(Path.Error = PlanOk, 'pure lift is a motion');
END_TEST

TEST 'rectangle (section 5.3): up, arcs of radius h/2, across, down; C1 and arc-length parametrised'
  VAR Path : ST_RectPath; P, Q : ST_PathPoint; K : INT; L, H, Dmax, Nrm : LREAL; P1, P2 : ST_Vec3; TrajPt : ST_TrajPoint; END_VAR
  P1 := F_Vec3(0.15, 0.0, 0.75);  P2 := F_Vec3(-0.15, 0.0, 0.75);
  Path := F_RectPathMake(P1, P2, 0.025);
  ASSERT_TRUE(Path.Error = PlanOk);
  ASSERT_NEAR(Path.Length, 0.3 + 3.14159265358979323846 * 0.025 / 2.0, 1.0E-15, 'length D + pi*h/2');
  P := F_RectPathPoint(Path, 0.0);
  ASSERT_NEAR(P.Pos.X, 0.15, 1.0E-15);  ASSERT_NEAR(P.Pos.Z, 0.75, 1.0E-15);
  ASSERT_NEAR(P.D1.Z, -1.0, 1.0E-15, 'vertical up');
  P := F_RectPathPoint(Path, Path.Length);
  ASSERT_NEAR(P.Pos.X, -0.15, 1.0E-15);  ASSERT_NEAR(P.Pos.Z, 0.75, 1.0E-15);
  ASSERT_NEAR(P.D1.Z, 1.0, 1.0E-15, 'vertical down');
  P := F_RectPathPoint(Path, 0.5 * Path.Length);
  ASSERT_NEAR(P.Pos.Z, 0.725, 1.0E-15, 'top leg at height h');
  (* unit speed, continuous position and tangent, |curvature| = 1/r on the arcs *)
  H := Path.Length / 4000.0;
  Dmax := 0.0;
  Q := F_RectPathPoint(Path, 0.0);
  FOR K := 1 TO 4000 DO
    L := INT_TO_LREAL(K) * H;
    P := F_RectPathPoint(Path, L);
    ASSERT_NEAR(F_Vec3Norm(P.D1), 1.0, 1.0E-14, 'unit tangent');
    ASSERT_NEAR(F_Vec3Norm(F_Vec3Sub(P.Pos, Q.Pos)), H, 1.0E-8, 'arc length');
    Dmax := MAX(Dmax, F_Vec3Norm(F_Vec3Sub(P.D1, Q.D1)));
    Nrm := F_Vec3Norm(P.D2);
    ASSERT_TRUE((ABS(Nrm) < 1.0E-12) OR (ABS(Nrm - 80.0) < 1.0E-9), 'curvature 0 or 1/r');
    Q := P;
  END_FOR;
  ASSERT_LT(Dmax, 80.0 * H * 1.0001, 'tangent continuous');
  (* timed with the S-curve: at rest at both ends *)
  TrajPt := F_RectAtTime(Path, LawSCurve, 0.0, 0.0, 0.3, 0.3);
  ASSERT_NEAR(F_Vec3Norm(TrajPt.Vel), 0.0, 1.0E-15);
  ASSERT_NEAR(TrajPt.Pos.X, -0.15, 1.0E-12);
  Path := F_RectPathMake(P1, F_Vec3(0.14, 0.0, 0.75), 0.025);
  ASSERT_TRUE(Path.Error = PlanBadInput, 'no room for the arcs');
END_TEST

TEST 'FB_PickPlaceTrajectory: PLCopen handshake, sampled motion matches the path function'
  VAR Fb : FB_PickPlaceTrajectory; Ell : ST_EllipsePath; TrajPt : ST_TrajPoint; K : INT; Moves : INT; END_VAR
  Ell := F_EllipsePathMake(F_Vec3(0.15, 0.0, 0.75), F_Vec3(-0.15, 0.0, 0.75), 0.025);
  Fb(Execute := FALSE);
  ASSERT_FALSE(Fb.Busy);
  Fb(Execute := TRUE, P1 := F_Vec3(0.15, 0.0, 0.75), P2 := F_Vec3(-0.15, 0.0, 0.75), Height := 0.025,
     PathKind := PathEllipse, Law := LawModifiedSine, A := 0.125, Af := 0.5,
     Duration := 0.3, CycleTime := 0.001);
  ASSERT_TRUE(Fb.Busy);  ASSERT_FALSE(Fb.Done);  ASSERT_FALSE(Fb.Error);
  ASSERT_NEAR(Fb.Pos.X, 0.15, 1.0E-15, 'starts at P1');
  (* inputs are latched: changing them has no effect *)
  Fb.Duration := 5.0;
  Fb.P2 := F_Vec3(0.0, 0.1, 0.7);
  FOR K := 1 TO 150 DO
    Fb(Execute := K < 50);  (* a falling Execute does not stop the motion *)
  END_FOR;
  TrajPt := F_EllipseAtTime(Ell, LawModifiedSine, 0.125, 0.5, 0.3, 0.15);
  ASSERT_NEAR(Fb.Pos.X, TrajPt.Pos.X, 1.0E-12, 'X(t) at t = 0.15 s');
  ASSERT_NEAR(Fb.Vel.X, TrajPt.Vel.X, 1.0E-12, 'Xd(t)');
  ASSERT_NEAR(Fb.Acc.Z, TrajPt.Acc.Z, 1.0E-9, 'Xdd(t)');
  ASSERT_TRUE(Fb.Busy);
  Moves := 150;
  WHILE Fb.Busy AND (Moves < 1000) DO
    Fb(Execute := FALSE);
    Moves := Moves + 1;
  END_WHILE;
  ASSERT_EQ(Moves, 300, 'Done after Duration/CycleTime cycles');
  ASSERT_TRUE(Fb.Done, 'Done shown for one call with Execute FALSE');
  ASSERT_NEAR(Fb.Pos.X, -0.15, 1.0E-15, 'ends at P2');
  ASSERT_NEAR(Fb.Vel.X, 0.0, 1.0E-15);  ASSERT_NEAR(Fb.Acc.X, 0.0, 1.0E-12);
  Fb(Execute := FALSE);
  ASSERT_FALSE(Fb.Done, 'cleared on the next call');
  ASSERT_NEAR(Fb.Pos.X, -0.15, 1.0E-15, 'position held');
  (* Done held while Execute stays TRUE, one more call after it falls *)
  Fb(Execute := TRUE, Duration := 0.002, P2 := F_Vec3(-0.15, 0.0, 0.75));
  Fb(Execute := TRUE);
  Fb(Execute := TRUE);
  ASSERT_TRUE(Fb.Done);  ASSERT_FALSE(Fb.Busy);
  Fb(Execute := TRUE);
  ASSERT_TRUE(Fb.Done, 'held');
  Fb(Execute := FALSE);
  ASSERT_TRUE(Fb.Done, 'one call after Execute falls');
  Fb(Execute := FALSE);
  ASSERT_FALSE(Fb.Done);
  (* bad input: Error with ErrorID, zero velocity, Busy/Done/Error exclusive *)
  Fb(Execute := TRUE, Duration := -1.0);
  ASSERT_TRUE(Fb.Error);  ASSERT_FALSE(Fb.Busy);  ASSERT_FALSE(Fb.Done);
  ASSERT_TRUE(Fb.ErrorID = PlanBadInput);
  ASSERT_NEAR(F_Vec3Norm(Fb.Vel), 0.0, 0.0);
  Fb(Execute := FALSE);
  ASSERT_TRUE(Fb.Error);
  Fb(Execute := FALSE);
  ASSERT_FALSE(Fb.Error);
  (* the rectangle with the S-curve *)
  Fb(Execute := TRUE, Duration := 0.3, PathKind := PathRectangle, Law := LawSCurve);
  ASSERT_TRUE(Fb.Busy);
  FOR K := 1 TO 300 DO
    Fb(Execute := TRUE);
  END_FOR;
  ASSERT_TRUE(Fb.Done);
  ASSERT_NEAR(Fb.Pos.X, -0.15, 1.0E-12);
END_TEST
