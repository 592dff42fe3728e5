(* tests/plc: command validation (F_CheckTaskPoint, F_CheckEllipse,
   F_CheckPickPlace through FB_MovePickPlace: unreachable, outside the
   workspace, near singular, NaN, limits -> ErrorID, group unchanged) and the
   final safety stage FB_TorqueSafety. *)

TEST 'F_CheckTaskPoint: each rule gives its ErrorID'
    VAR C : ST_GroupConfig; Zero : LREAL; END_VAR
    Zero := 0.0;
    C := F_GroupConfigThesis(0.001);
    ASSERT_TRUE(F_CheckTaskPoint(C, F_Vec3(0.0, 0.0, 0.7)) = MotionOk, 'the origin');
    ASSERT_TRUE(F_CheckTaskPoint(C, F_Vec3(0.2, 0.2, 0.75)) = MotionOk, 'thesis path 1 end');
    ASSERT_TRUE(F_CheckTaskPoint(C, F_Vec3(0.0, 0.0, 1.5)) = ErrTargetUnreachable);
    ASSERT_TRUE(F_CheckTaskPoint(C, F_Vec3(1.0, 0.0, 0.7)) = ErrTargetUnreachable);
    ASSERT_TRUE(F_CheckTaskPoint(C, F_Vec3(0.0, 0.0, 0.55)) = ErrOutsideWorkspace, 'above ZMin');
    ASSERT_TRUE(F_CheckTaskPoint(C, F_Vec3(0.0, 0.0, 0.95)) = ErrOutsideWorkspace, 'below ZMax');
    ASSERT_TRUE(F_CheckTaskPoint(C, F_Vec3(0.25, 0.2, 0.75)) = ErrOutsideWorkspace, 'radius 0.32 m');
    ASSERT_TRUE(F_CheckTaskPoint(C, F_Vec3(Zero / Zero, 0.0, 0.7)) = ErrNotFinite);
    ASSERT_TRUE(F_CheckTaskPoint(C, F_Vec3(0.0, 1.0 / Zero, 0.7)) = ErrNotFinite);
    (* (0, 0, 1.13) is reachable, parallel measure 0.13: refused as near singular once the box allows it *)
    C.ZMax := 1.2;
    C.JointMax := 1.6;
    ASSERT_TRUE(F_CheckTaskPoint(C, F_Vec3(0.0, 0.0, 1.13)) = ErrNearSingular);
    ASSERT_TRUE(F_CheckTaskPoint(C, F_Vec3(0.0, 0.0, 1.0)) = MotionOk, 'measure 0.46');
    C.MinParallel := 0.5;
    ASSERT_TRUE(F_CheckTaskPoint(C, F_Vec3(0.0, 0.0, 1.0)) = ErrNearSingular, 'threshold from the configuration');
    (* the joint range: at (0, 0, 1.1) theta = 1.2856 rad *)
    C.MinParallel := 0.1;
    C.JointMax := 1.2;
    ASSERT_TRUE(F_CheckTaskPoint(C, F_Vec3(0.0, 0.0, 1.1)) = ErrOutsideWorkspace);
    C.JointMax := 1.3;
    ASSERT_TRUE(F_CheckTaskPoint(C, F_Vec3(0.0, 0.0, 1.1)) = MotionOk);
END_TEST

TEST 'F_CheckEllipse finds a path that leaves the box between valid end points'
    VAR C : ST_GroupConfig; END_VAR
    C := F_GroupConfigThesis(0.001);
    ASSERT_TRUE(F_CheckEllipse(C, F_Vec3(0.2, 0.0, 0.62), F_Vec3(-0.2, 0.0, 0.62), 0.01, 16) = MotionOk);
    ASSERT_TRUE(F_CheckEllipse(C, F_Vec3(0.2, 0.0, 0.62), F_Vec3(-0.2, 0.0, 0.62), 0.03, 16) = ErrOutsideWorkspace,
                'the lift goes towards the base: z 0.59 < ZMin');
    ASSERT_TRUE(F_CheckEllipse(C, F_Vec3(0.2, 0.0, 0.75), F_Vec3(0.2, 0.0, 0.75), 0.0, 16) = ErrNotFinite,
                'degenerate path');
END_TEST

TEST 'F_CheckPickPlace: limits of height, period, dwell, cycles, distance; the approach'
    VAR C : ST_GroupConfig; P0, P1, P2 : ST_Vec3; Zero : LREAL; END_VAR
    Zero := 0.0;
    C := F_GroupConfigThesis(0.001);
    P0 := F_Vec3(0.0, 0.0, 0.7);
    P1 := F_Vec3(0.15, 0.0, 0.75);
    P2 := F_Vec3(-0.15, 0.0, 0.75);
    ASSERT_TRUE(F_CheckPickPlace(C, P0, P1, P2, 0.025, 0.0, 0.05, 6) = MotionOk, 'the thesis motion');
    ASSERT_TRUE(F_CheckPickPlace(C, P0, P1, P2, 0.025, 0.3, 0.05, 0) = MotionOk, 'given period');
    ASSERT_TRUE(F_CheckPickPlace(C, P0, P1, P2, 0.2, 0.0, 0.0, 1) = ErrHeightOutOfRange);
    ASSERT_TRUE(F_CheckPickPlace(C, P0, P1, P2, 0.001, 0.0, 0.0, 1) = ErrHeightOutOfRange);
    ASSERT_TRUE(F_CheckPickPlace(C, P0, P1, P2, 0.025, 0.05, 0.0, 1) = ErrPeriodOutOfRange);
    ASSERT_TRUE(F_CheckPickPlace(C, P0, P1, P2, 0.025, 20.0, 0.0, 1) = ErrPeriodOutOfRange);
    ASSERT_TRUE(F_CheckPickPlace(C, P0, P1, P2, 0.025, -0.3, 0.0, 1) = ErrPeriodOutOfRange);
    ASSERT_TRUE(F_CheckPickPlace(C, P0, P1, P2, 0.025, 0.0, -0.01, 1) = ErrDwellOutOfRange);
    ASSERT_TRUE(F_CheckPickPlace(C, P0, P1, P2, 0.025, 0.0, 11.0, 1) = ErrDwellOutOfRange);
    ASSERT_TRUE(F_CheckPickPlace(C, P0, P1, P2, 0.025, 0.0, 0.0, -1) = ErrInvalidParameter);
    ASSERT_TRUE(F_CheckPickPlace(C, P0, P1, P1, 0.025, 0.0, 0.0, 1) = ErrPointsTooClose);
    ASSERT_TRUE(F_CheckPickPlace(C, P0, P1, P2, Zero / Zero, 0.0, 0.0, 1) = ErrNotFinite);
    ASSERT_TRUE(F_CheckPickPlace(C, P0, P1, F_Vec3(Zero / Zero, 0.0, 0.75), 0.025, 0.0, 0.0, 1) = ErrNotFinite);
    ASSERT_TRUE(F_CheckPickPlace(C, P0, P1, F_Vec3(0.0, 0.0, 1.5), 0.025, 0.0, 0.0, 1) = ErrTargetUnreachable);
    ASSERT_TRUE(F_CheckPickPlace(C, P0, F_Vec3(0.0, 0.35, 0.75), P2, 0.025, 0.0, 0.0, 1) = ErrOutsideWorkspace);
    (* an approach that starts outside the box *)
    ASSERT_TRUE(F_CheckPickPlace(C, F_Vec3(0.0, 0.0, 0.55), P1, P2, 0.025, 0.0, 0.0, 1) = ErrOutsideWorkspace);
END_TEST

TEST 'FB_MovePickPlace refuses bad targets with the ErrorID and leaves the group as it was'
    VAR G, G0 : ST_AxesGroup; Mv : FB_MovePickPlace; Zero : LREAL; END_VAR
    Zero := 0.0;
    G.Config := F_GroupConfigThesis(0.001);
    G.State := GroupStandby;
    G.Homed := TRUE;
    G.Ready := TRUE;
    G.CmdPos := F_Vec3(0.0, 0.0, 0.7);
    G0 := G;
    Mv(AxesGroup := G, Execute := TRUE, P1 := F_Vec3(0.15, 0.0, 0.75), P2 := F_Vec3(0.0, 0.0, 1.5), Height := 0.025);
    ASSERT_TRUE(Mv.Error);
    ASSERT_TRUE(Mv.ErrorID = ErrTargetUnreachable);
    Mv(AxesGroup := G, Execute := FALSE);
    Mv(AxesGroup := G, Execute := FALSE);
    Mv(AxesGroup := G, Execute := TRUE, P1 := F_Vec3(Zero / Zero, 0.0, 0.75), P2 := F_Vec3(0.0, 0.0, 0.75), Height := 0.025);
    ASSERT_TRUE(Mv.ErrorID = ErrNotFinite);
    Mv(AxesGroup := G, Execute := FALSE);
    Mv(AxesGroup := G, Execute := FALSE);
    Mv(AxesGroup := G, Execute := TRUE, P1 := F_Vec3(0.15, 0.0, 0.75), P2 := F_Vec3(-0.15, 0.0, 0.75), Height := 0.025,
       MotionTime := 0.01);
    ASSERT_TRUE(Mv.ErrorID = ErrPeriodOutOfRange);
    Mv(AxesGroup := G, Execute := FALSE);
    Mv(AxesGroup := G, Execute := FALSE);
    ASSERT_EQ(G.CmdSeq, G0.CmdSeq, 'nothing posted');
    ASSERT_TRUE(G.State = G0.State);
    ASSERT_TRUE(G.Cmd.Kind = G0.Cmd.Kind);
    ASSERT_EQ(G.CmdPos.Z, G0.CmdPos.Z);
    (* near-singular target, the box enlarged so that only the measure refuses it *)
    G.Config.ZMax := 1.2;
    G.Config.JointMax := 1.6;
    Mv(AxesGroup := G, Execute := TRUE, P1 := F_Vec3(0.0, 0.0, 0.8), P2 := F_Vec3(0.0, 0.0, 1.13), Height := 0.02,
       MotionTime := 0.0);
    ASSERT_EQ(Mv.ErrorID, ErrNearSingular);
    Mv(AxesGroup := G, Execute := FALSE);
    Mv(AxesGroup := G, Execute := FALSE);
    Mv(AxesGroup := G, Execute := TRUE, P1 := F_Vec3(0.15, 0.0, 0.75), P2 := F_Vec3(-0.15, 0.0, 0.75), Height := 0.025);
    ASSERT_TRUE(Mv.Busy, 'a valid command is posted');
    ASSERT_EQ(G.CmdSeq, G0.CmdSeq + 1);
END_TEST

TEST 'FB_TorqueSafety: clamp, NaN and infinity to 0, TorqueOff, bad limit'
    VAR S : FB_TorqueSafety; T : T_Joint3; Zero : LREAL; END_VAR
    Zero := 0.0;
    T[1] := 10.0;  T[2] := -80.0;  T[3] := 60.0;
    S(TorqueOff := FALSE, TorqueIn := T, TorqueMax := 54.537);
    ASSERT_EQ(S.Torque[1], 10.0);
    ASSERT_EQ(S.Torque[2], -54.537);
    ASSERT_EQ(S.Torque[3], 54.537);
    ASSERT_TRUE(S.Limited);
    ASSERT_FALSE(S.NotFinite);
    T[1] := Zero / Zero;  T[2] := 1.0 / Zero;  T[3] := 5.0;
    S(TorqueOff := FALSE, TorqueIn := T, TorqueMax := 54.537);
    ASSERT_EQ(S.Torque[1], 0.0);
    ASSERT_EQ(S.Torque[2], 0.0);
    ASSERT_EQ(S.Torque[3], 5.0, 'the finite joint is kept');
    ASSERT_TRUE(S.NotFinite);
    ASSERT_EQ(S.NotFiniteSeen, 1);
    T[1] := 1.0;  T[2] := -1.0 / Zero;  T[3] := 5.0;
    S(TorqueOff := TRUE, TorqueIn := T, TorqueMax := 54.537);
    ASSERT_EQ(S.Torque[1], 0.0);
    ASSERT_EQ(S.Torque[2], 0.0);
    ASSERT_EQ(S.Torque[3], 0.0);
    ASSERT_EQ(S.NotFiniteSeen, 2);
    T[2] := 2.0;
    S(TorqueOff := FALSE, TorqueIn := T, TorqueMax := Zero / Zero);
    ASSERT_EQ(S.Torque[1], 0.0, 'unusable limit: nothing passes');
    ASSERT_EQ(S.Torque[3], 0.0);
    S(TorqueOff := FALSE, TorqueIn := T, TorqueMax := -1.0);
    ASSERT_EQ(S.Torque[2], 0.0);
    ASSERT_FALSE(S.NotFinite);
END_TEST
