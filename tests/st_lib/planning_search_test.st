(* ===========================================================================
   planning_search_test.st - FB_TimeOptimalPickPlace against the thesis's
   tables 3-3, 3-4 and fig. 3-12 (section 3.4.2).  The DIGEST (section 8)
   explains the systematic offset: with the corrected model every T comes out
   about 1.5 % longer than printed, Af within ~0.002.  Tolerances: Af 0.005,
   T 2.5 %.
   =========================================================================== *)


(* FB_TestPlan - runs the search to the end in one call *)
FUNCTION_BLOCK FB_TestPlan
VAR_INPUT
    X1, Y1, X2, Y2 : LREAL;  (* path ends at z = 0.75 m *)
    A : LREAL;
    Friction, Fixed : BOOL;
END_VAR
VAR_OUTPUT
    Af, T : LREAL;
    Ok : BOOL;
    Bind : E_PlanBinding;
    Evals : INT;
    Peak : T_Joint3;
END_VAR
VAR
    Fb : FB_TimeOptimalPickPlace;
END_VAR
Fb(Execute := FALSE);
Fb(Execute := TRUE, P1 := F_Vec3(X1, Y1, 0.75), P2 := F_Vec3(X2, Y2, 0.75), Height := 0.025, A := A,
   FixedAf := Fixed, Af := 0.5, UseFriction := Friction, Geo := F_DeltaGeometryThesis(1.0),
   Mass := F_DeltaMassRobot(9.81), Limits := F_PlanLimitsThesis(1.0E-3), StepsPerCall := 0);
Ok := Fb.Done AND NOT Fb.Busy AND NOT Fb.Error;
Af := Fb.OptimalAf;
T := Fb.MotionTime;
Bind := Fb.Binding;
Evals := Fb.Evaluations;
Peak := Fb.PeakTorque;
END_FUNCTION_BLOCK

TEST 'table 3-3 (path 1, no friction) and table 3-4 (path 2, no friction)'
  VAR P : FB_TestPlan; END_VAR
  P(X1 := 0.2, Y1 := 0.2, X2 := -0.2, Y2 := -0.2, A := 0.125, Friction := FALSE, Fixed := FALSE);
  ASSERT_TRUE(P.Ok);
  ASSERT_NEAR(P.Af, 0.6201, 0.005, 'path 1, a = 0.125: Af');
  ASSERT_NEAR(P.T / 0.315, 1.0, 0.025, 'path 1, a = 0.125: T');
  ASSERT_TRUE((P.Bind = BindTorqueMax) OR (P.Bind = BindTorqueMin), 'torque binds');
  ASSERT_LE(P.Evals, 12, 'a handful of evaluations');
  P(A := 0.25);
  ASSERT_TRUE(P.Ok);
  ASSERT_NEAR(P.Af, 0.6166, 0.005, 'path 1, a = 0.25: Af');
  ASSERT_NEAR(P.T / 0.334, 1.0, 0.025, 'path 1, a = 0.25: T');
  P(A := 0.5);
  ASSERT_NEAR(P.Af, 0.6072, 0.005, 'path 1, a = 0.5: Af');
  ASSERT_NEAR(P.T / 0.377, 1.0, 0.025, 'path 1, a = 0.5: T');
  P(A := 0.125, Fixed := TRUE);
  ASSERT_EQ(P.Af, 0.5, 'path 1, Af fixed');
  ASSERT_NEAR(P.T / 0.337, 1.0, 0.025, 'path 1, Af = 0.5: T');
  P(X1 := -0.05, Y1 := 0.2, X2 := 0.05, Y2 := -0.2, A := 0.125, Fixed := FALSE);
  ASSERT_TRUE(P.Ok);
  ASSERT_NEAR(P.Af, 0.3881, 0.005, 'path 2, a = 0.125: Af');
  ASSERT_NEAR(P.T / 0.266, 1.0, 0.025, 'path 2, a = 0.125: T');
  P(A := 0.25);
  ASSERT_NEAR(P.Af, 0.3893, 0.005, 'path 2, a = 0.25: Af');
  ASSERT_NEAR(P.T / 0.281, 1.0, 0.025, 'path 2, a = 0.25: T');
  P(A := 0.5);
  ASSERT_NEAR(P.Af, 0.3986, 0.005, 'path 2, a = 0.5: Af');
  ASSERT_NEAR(P.T / 0.318, 1.0, 0.025, 'path 2, a = 0.5: T');
  P(A := 0.125, Fixed := TRUE);
  ASSERT_NEAR(P.T / 0.283, 1.0, 0.025, 'path 2, Af = 0.5: T');
END_TEST

TEST 'fig. 3-12: with friction (path 1 Af = 0.8367 T = 0.333 s; path 2 Af = 0.5852 T = 0.267 s)'
  VAR P : FB_TestPlan; END_VAR
  P(X1 := 0.2, Y1 := 0.2, X2 := -0.2, Y2 := -0.2, A := 0.125, Friction := TRUE, Fixed := FALSE);
  ASSERT_TRUE(P.Ok);
  ASSERT_NEAR(P.Af, 0.8367, 0.005, 'path 1 with friction: Af');
  ASSERT_NEAR(P.T / 0.333, 1.0, 0.025, 'path 1 with friction: T');
  P(X1 := -0.05, Y1 := 0.2, X2 := 0.05, Y2 := -0.2);
  ASSERT_TRUE(P.Ok);
  ASSERT_NEAR(P.Af, 0.5852, 0.005, 'path 2 with friction: Af');
  ASSERT_NEAR(P.T / 0.267, 1.0, 0.025, 'path 2 with friction: T');
END_TEST

TEST 'the optimum is a balance: a = larger is slower, Af fixed is slower, the peaks reach the bound'
  VAR P : FB_TestPlan; T0 : LREAL; I : INT; Lim : LREAL; Top : LREAL; END_VAR
  Lim := 1.5 * 36.358 * (1.0 - 1.0E-3);
  P(X1 := 0.2, Y1 := 0.2, X2 := -0.2, Y2 := -0.2, A := 0.125, Friction := FALSE, Fixed := FALSE);
  T0 := P.T;
  Top := 0.0;
  FOR I := 1 TO 3 DO
    ASSERT_LE(P.Peak[I], Lim * (1.0 + 1.0E-9), 'no sample above the bound');
    Top := MAX(Top, P.Peak[I]);
  END_FOR;
  ASSERT_NEAR(Top, Lim, 1.0E-6 * Lim, 'the binding sample is at the bound');
  P(Fixed := TRUE);
  ASSERT_GT(P.T, T0, 'Af = 0.5 is slower');
  P(Fixed := FALSE, A := 0.25);
  ASSERT_GT(P.T, T0, 'a = 0.25 is slower');
END_TEST

TEST 'without friction the return stroke is the time reversal: Af_back = 1 - Af_go, same T'
  VAR P : FB_TestPlan; Af1, T1 : LREAL; END_VAR
  P(X1 := 0.2, Y1 := 0.2, X2 := -0.2, Y2 := -0.2, A := 0.125, Friction := FALSE, Fixed := FALSE);
  Af1 := P.Af;  T1 := P.T;
  P(X1 := -0.2, Y1 := -0.2, X2 := 0.2, Y2 := 0.2);
  ASSERT_NEAR(P.Af, 1.0 - Af1, 1.0E-5, 'Af mirrored');
  ASSERT_NEAR(P.T, T1, 1.0E-6 * T1, 'same T');
END_TEST

TEST 'the path table interpolates the dynamics coefficients'
  VAR Tab : ST_PlanPathTable; Path : ST_EllipsePath; C : ST_PlanPathCoef; J, K, I : INT; S, Err, RefScale : LREAL;
    Nodes : INT := 32;  (* the planner's path-table size (PlanTypes.st: ST_PlanPathTable.Val is ARRAY[0..32, ...]) *)
      Geo : ST_DeltaGeometry; Mass : ST_DeltaMass; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);  Mass := F_DeltaMassRobot(9.81);
  Path := F_EllipsePathMake(F_Vec3(0.2, 0.2, 0.75), F_Vec3(-0.2, -0.2, 0.75), 0.025);
  FOR J := 0 TO Nodes DO
    ASSERT_TRUE(F_PlanTableSetNode(Tab, J, F_PlanPathCoefAt(Geo, Mass, Path, INT_TO_LREAL(J) / INT_TO_LREAL(Nodes))));
  END_FOR;
  ASSERT_TRUE(F_PlanTableFinish(Tab));
  FOR K := 0 TO 200 DO
    S := INT_TO_LREAL(K) / 200.0;
    C := F_PlanPathCoefAt(Geo, Mass, Path, S);
    FOR I := 1 TO 3 DO
      ASSERT_NEAR(F_PlanTableAt(Tab, S, I), C.Ms[I], 1.0E-4 * 0.81, 'Ms');
      ASSERT_NEAR(F_PlanTableAt(Tab, S, 3 + I), C.Cs[I], 1.0E-4 * 3.1, 'Cs');
      ASSERT_NEAR(F_PlanTableAt(Tab, S, 6 + I), C.Ns[I], 1.0E-4 * 8.4, 'Ns');
      ASSERT_NEAR(F_PlanTableAt(Tab, S, 9 + I), C.Q1[I], 1.0E-4 * 1.8, 'q prime');
      ASSERT_NEAR(F_PlanTableAt(Tab, S, 12 + I), C.Q2[I], 1.0E-4 * 6.4, 'q second');
    END_FOR;
  END_FOR;
  (* the table reproduces the nodes exactly *)
  C := F_PlanPathCoefAt(Geo, Mass, Path, 0.5);
  ASSERT_NEAR(F_PlanTableAt(Tab, 0.5, 2), C.Ms[2], 1.0E-12);
END_TEST

TEST 'background use: one step per call gives the same result, Progress rises to 1'
  VAR Fb : FB_TimeOptimalPickPlace; Base : FB_TimeOptimalPickPlace; Calls : INT; Last : LREAL; Mono : BOOL := TRUE; END_VAR
  Base(Execute := TRUE, P1 := F_Vec3(0.2, 0.2, 0.75), P2 := F_Vec3(-0.2, -0.2, 0.75), Height := 0.025,
      A := 0.125, UseFriction := TRUE, Geo := F_DeltaGeometryThesis(1.0), Mass := F_DeltaMassRobot(9.81),
      Limits := F_PlanLimitsThesis(1.0E-3), StepsPerCall := 0);
  ASSERT_TRUE(Base.Done);
  Fb(Execute := TRUE, P1 := F_Vec3(0.2, 0.2, 0.75), P2 := F_Vec3(-0.2, -0.2, 0.75), Height := 0.025,
     A := 0.125, UseFriction := TRUE, Geo := F_DeltaGeometryThesis(1.0), Mass := F_DeltaMassRobot(9.81),
     Limits := F_PlanLimitsThesis(1.0E-3), StepsPerCall := 1);
  Calls := 1;
  Last := Fb.Progress;
  ASSERT_TRUE(Fb.Busy);
  Fb.P1 := F_Vec3(0.0, 0.0, 0.7);  (* latched: no effect *)
  WHILE Fb.Busy AND (Calls < 500) DO
    Fb(Execute := FALSE);  (* a falling Execute does not abort *)
    Calls := Calls + 1;
    IF Fb.Progress < Last THEN Mono := FALSE; END_IF;
    Last := Fb.Progress;
    ASSERT_FALSE(Fb.Busy AND Fb.Done);
  END_WHILE;
  ASSERT_TRUE(Mono, 'Progress never decreases');
  ASSERT_TRUE(Fb.Done);
  ASSERT_EQ(Fb.Progress, 1.0);
  ASSERT_GT(Calls, 33, 'at least one call per path node');
  ASSERT_EQ(Fb.OptimalAf, Base.OptimalAf, 'same Af');
  ASSERT_EQ(Fb.MotionTime, Base.MotionTime, 'same T');
  Fb(Execute := FALSE);
  ASSERT_FALSE(Fb.Done, 'Done shown for one call only (Execute was FALSE)');
  ASSERT_EQ(Fb.MotionTime, Base.MotionTime, 'results stay until the next start');
END_TEST

TEST 'errors: bad input, unreachable path, too heavy to hold'
  VAR Fb : FB_TimeOptimalPickPlace; Lim : ST_PlanLimits; Mass : ST_DeltaMass; END_VAR
  Lim := F_PlanLimitsThesis(1.0E-3);
  Fb(Execute := TRUE, P1 := F_Vec3(0.2, 0.2, 0.75), P2 := F_Vec3(-0.2, -0.2, 0.75), Height := 0.025,
     A := 0.0, Geo := F_DeltaGeometryThesis(1.0), Mass := F_DeltaMassRobot(9.81), Limits := Lim);
  ASSERT_TRUE(Fb.Error);  ASSERT_FALSE(Fb.Busy);  ASSERT_FALSE(Fb.Done);
  ASSERT_TRUE(Fb.ErrorID = PlanBadInput, 'a = 0');
  ASSERT_EQ(Fb.MotionTime, 0.0);
  Fb(Execute := TRUE);
  ASSERT_TRUE(Fb.Error, 'held while Execute is TRUE');
  Fb(Execute := FALSE);
  ASSERT_TRUE(Fb.Error, 'one call after Execute falls');
  Fb(Execute := FALSE);
  ASSERT_FALSE(Fb.Error);
  Fb(Execute := TRUE, A := 0.125, P2 := F_Vec3(-0.2, -0.2, 1.5));
  ASSERT_TRUE(Fb.Error);
  ASSERT_TRUE(Fb.ErrorID = PlanUnreachable, 'outside the workspace');
  Fb(Execute := FALSE);
  (* above the base: the arm equations are solved only in the other assembly mode *)
  Fb(Execute := TRUE, P1 := F_Vec3(0.0, 0.0, -0.9), P2 := F_Vec3(0.05, 0.0, -0.9));
  ASSERT_TRUE(Fb.ErrorID = PlanUnreachable, 'other assembly mode');
  Fb(Execute := FALSE);
  Fb(Execute := FALSE);
  Fb.P1 := F_Vec3(0.2, 0.2, 0.75);
  Lim.TorqueMax := 5.0;
  Fb(Execute := TRUE, P2 := F_Vec3(-0.2, -0.2, 0.75), Limits := Lim);
  ASSERT_TRUE(Fb.Error);
  ASSERT_TRUE(Fb.ErrorID = PlanInfeasible, 'gravity alone exceeds 5 N*m');
  ASSERT_EQ(Fb.PeakTorque[1], 0.0, 'no torque output on error');
  Fb(Execute := FALSE);
  Lim := F_PlanLimitsThesis(1.0E-3);
  Lim.VelMax := SQRT(LREAL#-1.0);
  Fb(Execute := TRUE, Limits := Lim);
  ASSERT_TRUE(Fb.ErrorID = PlanBadInput, 'NaN limit');
  Fb(Execute := FALSE);
  Fb(Execute := FALSE);
  Mass := F_DeltaMassRobot(9.81);
  Mass.PlatformMass := Lim.VelMax;  (* NaN *)
  Fb(Execute := TRUE, Limits := F_PlanLimitsThesis(1.0E-3), Mass := Mass);
  ASSERT_TRUE(Fb.Error);
  ASSERT_TRUE(Fb.ErrorID = PlanBadInput, 'NaN mass');
  ASSERT_EQ(Fb.PeakTorque[2], 0.0, 'no NaN reaches the torque output');
  Fb(Execute := FALSE);
  Fb(Execute := FALSE);
  Fb(Execute := TRUE, Mass := F_DeltaMassRobot(9.81), Limits := Lim);
  Fb(Execute := FALSE);
  Lim := F_PlanLimitsThesis(1.0E-3);
  Lim.VelMax := 2.0;  (* a low speed limit binds instead of the torque *)
  Fb(Execute := FALSE);
  Fb(Execute := TRUE, Limits := Lim, UseFriction := FALSE);
  ASSERT_TRUE(Fb.Done);
  ASSERT_TRUE(Fb.Binding = BindVelocity, 'velocity binds');
END_TEST
