(* tests/plc: the setpoint generators of the kernel on their own:
   FB_TimeScale (stop on the path), FB_PickPlaceCycle (approach, strokes,
   dwell, cycles, stop during a stroke and during a dwell) and
   FB_JointHoming (switch, index, ranges, stop). *)

TEST 'FB_TimeScale: Tau follows t at Ovr = 1; a stop ramps Ovr to 0 in StopTime with OvrDot its derivative'
    VAR S : FB_TimeScale; I : INT; OPrev, DPrev, Num : LREAL; TauPrev : LREAL; Mono : BOOL; END_VAR
    S(Start := FALSE);
    S(Start := TRUE, Duration := 10.0, CycleTime := 0.001, StopTime := 0.2);
    FOR I := 1 TO 100 DO
        S(Start := TRUE);
    END_FOR;
    ASSERT_NEAR(S.Tau, 0.1, 1.0E-12);
    ASSERT_EQ(S.Ovr, 1.0);
    S(Start := TRUE, Stop := TRUE);
    OPrev := S.Ovr;
    DPrev := S.OvrDot;
    TauPrev := S.Tau;
    Mono := TRUE;
    FOR I := 1 TO 198 DO
        S(Start := TRUE, Stop := FALSE);   (* the stop is latched *)
        Num := (S.Ovr - OPrev) / 0.001;
        IF S.Tau < TauPrev THEN Mono := FALSE; END_IF;
        IF (I > 1) AND (I < 198) THEN
            ASSERT_NEAR(0.5 * (S.OvrDot + DPrev), Num, 1.0E-3, 'OvrDot is dOvr/dt');
        END_IF;
        OPrev := S.Ovr;
        DPrev := S.OvrDot;
        TauPrev := S.Tau;
    END_FOR;
    ASSERT_TRUE(Mono, 'Tau never goes back');
    ASSERT_FALSE(S.Stopped);
    ASSERT_GT(S.Ovr, 0.0);
    S(Start := TRUE);
    S(Start := TRUE);
    ASSERT_TRUE(S.Stopped, 'at rest after StopTime');
    ASSERT_EQ(S.Ovr, 0.0);
    (* half-cosine ramp: Tau advanced by StopTime/2 during the ramp *)
    ASSERT_NEAR(S.Tau, 0.1 + 0.001 + 0.1, 2.0E-3);
    TauPrev := S.Tau;
    S(Start := TRUE);
    ASSERT_EQ(S.Tau, TauPrev, 'no motion after the stop');
    (* restart *)
    S(Start := FALSE);
    S(Start := TRUE);
    ASSERT_EQ(S.Tau, 0.0);
    ASSERT_EQ(S.Ovr, 1.0);
    ASSERT_FALSE(S.Stopped);
END_TEST

TEST 'FB_TimeScale: Finished at Duration, Tau clamped'
    VAR S : FB_TimeScale; I : INT; END_VAR
    S(Start := TRUE, Duration := 0.05, CycleTime := 0.001);
    FOR I := 1 TO 49 DO S(Start := TRUE); END_FOR;
    ASSERT_FALSE(S.Finished);
    S(Start := TRUE);
    ASSERT_TRUE(S.Finished);
    S(Start := TRUE);
    ASSERT_EQ(S.Tau, 0.05);
END_TEST

TEST 'FB_PickPlaceCycle: approach, go, dwell, back, dwell, Cycles round trips, exact end points'
    VAR C : FB_PickPlaceCycle; I : INT; P0, P1, P2 : ST_Vec3; SawDwell2, SawBack : BOOL; N : INT; END_VAR
    P0 := F_Vec3(0.0, 0.0, 0.7);
    P1 := F_Vec3(0.1, 0.05, 0.75);
    P2 := F_Vec3(-0.1, -0.05, 0.72);
    C(Start := TRUE, StartPos := P0, P1 := P1, P2 := P2, Height := 0.02, AfGo := 0.6, TGo := 0.2, AfBack := 0.4,
      TBack := 0.25, Dwell := 0.05, Cycles := 2, ApproachTime := 0.3, CycleTime := 0.001);
    ASSERT_EQ(C.Stage, 1);
    ASSERT_TRUE(C.Busy);
    ASSERT_NEAR(C.Pos.Z, 0.7, 1.0E-12, 'starts where the robot is');
    N := 1;
    WHILE C.Busy AND (N < 5000) DO
        C(Start := TRUE);
        N := N + 1;
        IF C.Stage = 3 THEN
            SawDwell2 := TRUE;
            ASSERT_NEAR(C.Pos.X, -0.1, 1.0E-12, 'at P2 during the dwell');
            ASSERT_NEAR(C.Pos.Z, 0.72, 1.0E-12);
            ASSERT_EQ(C.Vel.X, 0.0);
        END_IF;
        IF C.Stage = 4 THEN SawBack := TRUE; END_IF;
    END_WHILE;
    ASSERT_TRUE(SawDwell2 AND SawBack);
    ASSERT_TRUE(C.Done);
    ASSERT_EQ(C.CyclesDone, 2);
    ASSERT_NEAR(C.Pos.X, 0.1, 1.0E-12);
    ASSERT_NEAR(C.Pos.Y, 0.05, 1.0E-12);
    ASSERT_NEAR(C.Pos.Z, 0.75, 1.0E-12);
    (* 0.3 + 2 * (0.2 + 0.05 + 0.25 + 0.05) s, one call per ms *)
    ASSERT_NEAR(INT_TO_LREAL(N), 1400.0, 6.0);
END_TEST

TEST 'FB_PickPlaceCycle: a stop during a dwell is at once at rest; Cycles = 0 runs until stopped'
    VAR C : FB_PickPlaceCycle; I : INT; END_VAR
    C(Start := TRUE, StartPos := F_Vec3(0.1, 0.0, 0.75), P1 := F_Vec3(0.1, 0.0, 0.75), P2 := F_Vec3(-0.1, 0.0, 0.75),
      Height := 0.02, TGo := 0.1, TBack := 0.1, Dwell := 0.5, Cycles := 0, ApproachTime := 0.3, CycleTime := 0.001);
    ASSERT_EQ(C.Stage, 2, 'already at P1: no approach');
    FOR I := 1 TO 3000 DO C(Start := TRUE); END_FOR;
    ASSERT_TRUE(C.Busy, 'Cycles = 0: no end');
    ASSERT_GE(C.CyclesDone, 2);
    WHILE (C.Stage <> 3) AND (C.Stage <> 5) DO C(Start := TRUE); END_WHILE;
    C(Start := TRUE, Stop := TRUE);
    ASSERT_TRUE(C.Stopped);
    ASSERT_FALSE(C.Busy OR C.Done);
    ASSERT_EQ(C.Vel.X, 0.0);
END_TEST

TEST 'FB_JointHoming: search down to the switch, back to the index, RefCount from the probe'
    VAR H : FB_JointHoming; Q, K : LREAL; I : INT; Counts : DINT; Latched : BOOL; NegSw : BOOL; MinQ : LREAL; END_VAR
    K := 6.283185307179586 / 2097152.0;
    Q := 0.1;
    MinQ := 1.0;
    FOR I := 1 TO 20000 DO
        NegSw := Q <= -0.65;
        Counts := LREAL_TO_DINT(Q / K);
        H(Start := TRUE, Q := Q, Counts := Counts, NegLimit := NegSw, ProbeLatched := Latched, ProbeCount := LREAL_TO_DINT(-0.45 / K),
          SearchVelocity := 0.2, IndexVelocity := 0.1, Acc := 2.0, SearchRange := 3.0, IndexRange := 0.6);
        Q := Q + H.Vel * 0.001;
        MinQ := MIN(MinQ, Q);
        (* the probe stores the first mark crossed upwards while armed *)
        IF H.ArmProbe AND (Q >= -0.45) THEN Latched := TRUE; END_IF;
        IF NOT H.ArmProbe THEN Latched := FALSE; END_IF;
        IF H.Done OR H.Error THEN EXIT; END_IF;
    END_FOR;
    ASSERT_TRUE(H.Done);
    ASSERT_FALSE(H.Error);
    ASSERT_EQ(H.RefCount, LREAL_TO_DINT(-0.45 / K));
    ASSERT_LT(MinQ, -0.65);
    ASSERT_NEAR(MinQ, -0.65 - 0.2 * 0.2 / (2.0 * 2.0), 2.0E-3, 'braked on the switch with Acc');
    ASSERT_GT(Q, -0.45, 'past the index');
    ASSERT_EQ(H.Vel, 0.0, 'at rest');
END_TEST

TEST 'FB_JointHoming: no switch within SearchRange / no index within IndexRange -> ErrHomingFailed; Stop aborts'
    VAR H : FB_JointHoming; Q : LREAL; I : INT; END_VAR
    Q := 0.0;
    FOR I := 1 TO 20000 DO
        H(Start := TRUE, Q := Q, NegLimit := FALSE, SearchVelocity := 0.2, IndexVelocity := 0.1, Acc := 2.0,
          SearchRange := 0.5, IndexRange := 0.3);
        Q := Q + H.Vel * 0.001;
        IF H.Error THEN EXIT; END_IF;
    END_FOR;
    ASSERT_TRUE(H.Error);
    ASSERT_EQ(H.ErrorID, ErrHomingFailed);
    ASSERT_NEAR(Q, -0.5, 1.0E-3);
    (* on the switch from the start, but no index: reversal then failure after IndexRange *)
    H(Start := FALSE);
    Q := -0.7;
    FOR I := 1 TO 20000 DO
        H(Start := TRUE, Q := Q, NegLimit := Q <= -0.65, ProbeLatched := FALSE);
        Q := Q + H.Vel * 0.001;
        IF H.Error THEN EXIT; END_IF;
    END_FOR;
    ASSERT_TRUE(H.Error);
    ASSERT_NEAR(Q, -0.4, 1.0E-3);
    (* stop *)
    H(Start := FALSE);
    Q := 0.0;
    FOR I := 1 TO 300 DO
        H(Start := TRUE, Q := Q, NegLimit := FALSE, Stop := FALSE, SearchRange := 3.0);
        Q := Q + H.Vel * 0.001;
    END_FOR;
    ASSERT_TRUE(H.Busy);
    FOR I := 1 TO 200 DO
        H(Start := TRUE, Q := Q, Stop := TRUE);
        Q := Q + H.Vel * 0.001;
    END_FOR;
    ASSERT_TRUE(H.Aborted);
    ASSERT_FALSE(H.Busy OR H.Done OR H.Error);
    ASSERT_EQ(H.Vel, 0.0);
END_TEST
