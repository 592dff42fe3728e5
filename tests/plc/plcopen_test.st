(* tests/plc: PLCopen behaviour of the group blocks (FB_GroupHome,
   FB_GroupStop, FB_GroupReset, FB_GroupPower, FB_MovePickPlace, FB_Jog)
   through their inputs and outputs.  The kernel is played by the test
   (FB_ScriptKernel answers the mailbox as FB_DeltaGroup would), so each rule
   is checked on the block alone: rising edge, exclusivity of Busy / Done /
   Error / CommandAborted, outputs held one cycle after Execute falls,
   abort by another command, validation with the group left untouched. *)

(* at most one of the four PLCopen status outputs *)
FUNCTION F_Exclusive : BOOL
VAR_INPUT
    Busy, Done, Error, Aborted : BOOL;
END_VAR
F_Exclusive := (BOOL_TO_INT(Busy) + BOOL_TO_INT(Done) + BOOL_TO_INT(Error) + BOOL_TO_INT(Aborted)) <= 1;
END_FUNCTION

(* a group in a given state, thesis configuration, at the origin *)
FUNCTION F_TestGroup : ST_AxesGroup
VAR_INPUT
    State : E_GroupState;
    Homed : BOOL;
    Ready : BOOL;
END_VAR
VAR
    G : ST_AxesGroup;
END_VAR
G.Config := F_GroupConfigThesis(0.001);
G.State := State;
G.Homed := Homed;
G.Ready := Ready;
G.CmdPos := F_Vec3(0.0, 0.0, 0.7);
F_TestGroup := G;
END_FUNCTION

(* the kernel's mailbox answers, scripted: Take accepts (Accept) or rejects
   the posted command; Finish / FailNow end the active one *)
FUNCTION_BLOCK FB_ScriptKernel
VAR_IN_OUT
    G : ST_AxesGroup;
END_VAR
VAR_INPUT
    Accept  : BOOL := TRUE;
    Finish  : BOOL;
    FailNow : BOOL;
    Why     : E_MotionError;
END_VAR
IF G.CmdSeq <> G.TakenSeq THEN
    G.TakenSeq := G.CmdSeq;
    IF Accept THEN
        G.ActiveSeq := G.CmdSeq;
    ELSE
        G.RejectSeq := G.CmdSeq;
        G.RejectID := Why;
    END_IF;
END_IF;
IF Finish AND (G.ActiveSeq <> 0) THEN
    G.DoneSeq := G.ActiveSeq;
    G.ActiveSeq := 0;
END_IF;
IF FailNow AND (G.ActiveSeq <> 0) THEN
    G.FailSeq := G.ActiveSeq;
    G.FailID := Why;
    G.ActiveSeq := 0;
END_IF;
END_FUNCTION_BLOCK

TEST 'FB_GroupHome: edge posts, Busy -> Active -> Done held while Execute, one cycle after it falls'
    VAR G : ST_AxesGroup; H : FB_GroupHome; K : FB_ScriptKernel; I : INT; END_VAR
    G := F_TestGroup(GroupStandby, FALSE, FALSE);
    H(AxesGroup := G, Execute := FALSE);
    ASSERT_FALSE(H.Busy OR H.Done OR H.Error OR H.CommandAborted, 'idle');
    ASSERT_EQ(G.CmdSeq, 0);
    H(AxesGroup := G, Execute := TRUE, ForceSearch := TRUE);
    ASSERT_TRUE(H.Busy);
    ASSERT_FALSE(H.Active, 'not taken yet');
    ASSERT_EQ(G.CmdSeq, 1, 'posted');
    ASSERT_TRUE(G.Cmd.Kind = CmdHome);
    ASSERT_TRUE(G.Cmd.ForceSearch, 'inputs latched into the command');
    K(G := G);
    FOR I := 1 TO 5 DO
        H(AxesGroup := G, Execute := TRUE, ForceSearch := FALSE);
        ASSERT_TRUE(H.Busy AND H.Active);
        ASSERT_TRUE(F_Exclusive(H.Busy, H.Done, H.Error, H.CommandAborted));
    END_FOR;
    ASSERT_EQ(G.CmdSeq, 1, 'Execute held: no new command');
    K(G := G, Finish := TRUE);
    FOR I := 1 TO 10 DO
        H(AxesGroup := G, Execute := TRUE);
        ASSERT_TRUE(H.Done, 'held while Execute stays TRUE');
        ASSERT_FALSE(H.Busy OR H.Active);
    END_FOR;
    H(AxesGroup := G, Execute := FALSE);
    ASSERT_TRUE(H.Done, 'held for the call in which Execute is seen FALSE');
    H(AxesGroup := G, Execute := FALSE);
    ASSERT_FALSE(H.Done, 'then cleared');
    ASSERT_FALSE(H.Busy OR H.Error OR H.CommandAborted);
END_TEST

TEST 'FB_GroupHome: a falling Execute does not cancel; Done then shows for exactly one call'
    VAR G : ST_AxesGroup; H : FB_GroupHome; K : FB_ScriptKernel; END_VAR
    G := F_TestGroup(GroupStandby, TRUE, TRUE);
    H(AxesGroup := G, Execute := TRUE);
    K(G := G);
    H(AxesGroup := G, Execute := FALSE);
    ASSERT_TRUE(H.Busy, 'still running after Execute fell');
    H(AxesGroup := G, Execute := FALSE);
    ASSERT_TRUE(H.Busy);
    K(G := G, Finish := TRUE);
    H(AxesGroup := G, Execute := FALSE);
    ASSERT_TRUE(H.Done, 'completion seen with Execute FALSE');
    H(AxesGroup := G, Execute := FALSE);
    ASSERT_FALSE(H.Done, 'shown for one call only');
END_TEST

TEST 'FB_GroupHome: refused outside GroupStandby with the state ErrorID, nothing posted, held one cycle'
    VAR G, G0 : ST_AxesGroup; H : FB_GroupHome; I : INT; END_VAR
    G := F_TestGroup(GroupDisabled, FALSE, FALSE);
    G0 := G;
    H(AxesGroup := G, Execute := TRUE);
    ASSERT_TRUE(H.Error);
    ASSERT_TRUE(H.ErrorID = ErrNotPowered);
    ASSERT_FALSE(H.Busy OR H.Done OR H.CommandAborted);
    ASSERT_EQ(G.CmdSeq, G0.CmdSeq, 'nothing posted');
    ASSERT_TRUE(G.State = G0.State);
    FOR I := 1 TO 3 DO
        H(AxesGroup := G, Execute := TRUE);
        ASSERT_TRUE(H.Error, 'held while Execute');
    END_FOR;
    H(AxesGroup := G, Execute := FALSE);
    ASSERT_TRUE(H.Error);
    ASSERT_TRUE(H.ErrorID = ErrNotPowered);
    H(AxesGroup := G, Execute := FALSE);
    ASSERT_FALSE(H.Error);
    ASSERT_TRUE(H.ErrorID = MotionOk, 'ErrorID cleared with Error');
    G.State := GroupErrorStop;
    H(AxesGroup := G, Execute := TRUE);
    ASSERT_TRUE(H.ErrorID = ErrGroupErrorStop);
    H(AxesGroup := G, Execute := FALSE);
    H(AxesGroup := G, Execute := FALSE);
    G.State := GroupMoving;
    H(AxesGroup := G, Execute := TRUE);
    ASSERT_TRUE(H.ErrorID = ErrGroupBusy);
    ASSERT_EQ(G.CmdSeq, G0.CmdSeq, 'still nothing posted');
    H(AxesGroup := G, Execute := FALSE);
    H(AxesGroup := G, Execute := FALSE);
    G.State := GroupHoming;
    H(AxesGroup := G, Execute := TRUE);
    ASSERT_TRUE(H.ErrorID = ErrGroupBusy, 'no second homing while homing');
END_TEST

TEST 'kernel refusal and failure end a command with Error and the ErrorID of the kernel'
    VAR G : ST_AxesGroup; H : FB_GroupHome; K : FB_ScriptKernel; END_VAR
    G := F_TestGroup(GroupStandby, FALSE, FALSE);
    H(AxesGroup := G, Execute := TRUE);
    K(G := G, Accept := FALSE, Why := ErrGroupErrorStop);
    H(AxesGroup := G, Execute := TRUE);
    ASSERT_TRUE(H.Error);
    ASSERT_TRUE(H.ErrorID = ErrGroupErrorStop);
    ASSERT_FALSE(H.Busy);
    H(AxesGroup := G, Execute := FALSE);
    H(AxesGroup := G, Execute := FALSE);
    ASSERT_FALSE(H.Error);
    H(AxesGroup := G, Execute := TRUE);
    K(G := G, Accept := TRUE);
    H(AxesGroup := G, Execute := TRUE);
    ASSERT_TRUE(H.Active);
    K(G := G, FailNow := TRUE, Why := ErrHomingFailed);
    H(AxesGroup := G, Execute := TRUE);
    ASSERT_TRUE(H.Error);
    ASSERT_TRUE(H.ErrorID = ErrHomingFailed);
    ASSERT_TRUE(F_Exclusive(H.Busy, H.Done, H.Error, H.CommandAborted));
END_TEST

TEST 'FB_GroupStop aborts FB_MovePickPlace: CommandAborted (held one cycle), stop Done, StopHold follows Execute'
    VAR G : ST_AxesGroup; Mv : FB_MovePickPlace; St : FB_GroupStop; K : FB_ScriptKernel;
        P1, P2 : ST_Vec3; I : INT; END_VAR
    G := F_TestGroup(GroupStandby, TRUE, TRUE);
    P1 := F_Vec3(0.15, 0.0, 0.75);
    P2 := F_Vec3(-0.15, 0.0, 0.75);
    Mv(AxesGroup := G, Execute := TRUE, P1 := P1, P2 := P2, Height := 0.025, Dwell := 0.05);
    ASSERT_TRUE(Mv.Busy);
    ASSERT_TRUE(G.Cmd.Kind = CmdMovePickPlace);
    ASSERT_NEAR(G.Cmd.P2.X, -0.15, 1.0E-15);
    K(G := G);
    G.State := GroupMoving;
    Mv(AxesGroup := G, Execute := TRUE);
    ASSERT_TRUE(Mv.Active);
    St(AxesGroup := G, Execute := TRUE, StopTime := 0.3);
    ASSERT_TRUE(St.Busy);
    ASSERT_TRUE(G.StopHold);
    ASSERT_NEAR(G.Cmd.StopTime, 0.3, 1.0E-15);
    K(G := G);
    Mv(AxesGroup := G, Execute := TRUE);
    St(AxesGroup := G, Execute := TRUE);
    ASSERT_TRUE(Mv.CommandAborted, 'the stop took the group');
    ASSERT_FALSE(Mv.Busy OR Mv.Done OR Mv.Error OR Mv.Active);
    ASSERT_TRUE(St.Busy AND St.Active);
    FOR I := 1 TO 3 DO
        Mv(AxesGroup := G, Execute := TRUE);
        ASSERT_TRUE(Mv.CommandAborted, 'held while Execute');
    END_FOR;
    Mv(AxesGroup := G, Execute := FALSE);
    ASSERT_TRUE(Mv.CommandAborted, 'held one call after Execute fell');
    Mv(AxesGroup := G, Execute := FALSE);
    ASSERT_FALSE(Mv.CommandAborted);
    K(G := G, Finish := TRUE);
    St(AxesGroup := G, Execute := TRUE);
    ASSERT_TRUE(St.Done);
    ASSERT_TRUE(G.StopHold, 'the group stays in GroupStopping while Execute');
    St(AxesGroup := G, Execute := FALSE);
    ASSERT_TRUE(St.Done);
    ASSERT_FALSE(G.StopHold);
    St(AxesGroup := G, Execute := FALSE);
    ASSERT_FALSE(St.Done);
    ASSERT_FALSE(G.StopHold);
END_TEST

TEST 'two commands posted in one cycle: the first is CommandAborted once the kernel takes the second'
    VAR G : ST_AxesGroup; J : FB_Jog; St : FB_GroupStop; K : FB_ScriptKernel; END_VAR
    G := F_TestGroup(GroupStandby, TRUE, TRUE);
    J(AxesGroup := G, Execute := TRUE, Mode := JogJoint, Axis := 2, Velocity := 0.1);
    St(AxesGroup := G, Execute := TRUE);
    ASSERT_TRUE(J.Busy AND St.Busy);
    ASSERT_EQ(G.CmdSeq, 2);
    K(G := G);
    J(AxesGroup := G, Execute := TRUE);
    St(AxesGroup := G, Execute := TRUE);
    ASSERT_TRUE(J.CommandAborted);
    ASSERT_TRUE(St.Active);
END_TEST

TEST 'outputs stay exclusive through a scripted life cycle of every Execute block'
    VAR G : ST_AxesGroup; H : FB_GroupHome; J : FB_Jog; Mv : FB_MovePickPlace; St : FB_GroupStop;
        ResetFb : FB_GroupReset; K : FB_ScriptKernel; I : INT; Ex : BOOL; Ok : BOOL; END_VAR
    G := F_TestGroup(GroupStandby, TRUE, TRUE);
    Ok := TRUE;
    FOR I := 0 TO 199 DO
        (* a command every 10 cycles, Execute pulses of 3 cycles, answers in between *)
        Ex := (I MOD 10) < 3;
        CASE (I / 10) MOD 5 OF
            0: H(AxesGroup := G, Execute := Ex);
            1: J(AxesGroup := G, Execute := Ex, Mode := JogCartesian, Axis := 3, Velocity := -0.01);
            2: Mv(AxesGroup := G, Execute := Ex, P1 := F_Vec3(0.1, 0.0, 0.75), P2 := F_Vec3(-0.1, 0.0, 0.75), Height := 0.02);
            3: St(AxesGroup := G, Execute := Ex);
            4: ResetFb(AxesGroup := G, Execute := Ex);
        END_CASE;
        IF (I MOD 10) = 5 THEN
            K(G := G, Finish := (I / 10) MOD 2 = 0, FailNow := (I / 10) MOD 2 = 1, Why := ErrEStop);
        ELSE
            K(G := G);
        END_IF;
        Ok := Ok AND F_Exclusive(H.Busy, H.Done, H.Error, H.CommandAborted)
                 AND F_Exclusive(J.Busy, J.Done, J.Error, J.CommandAborted)
                 AND F_Exclusive(Mv.Busy, Mv.Done, Mv.Error, Mv.CommandAborted)
                 AND F_Exclusive(St.Busy, St.Done, St.Error, St.CommandAborted)
                 AND F_Exclusive(ResetFb.Busy, ResetFb.Done, ResetFb.Error, FALSE)
                 AND NOT (H.Active AND NOT H.Busy) AND NOT (Mv.Active AND NOT Mv.Busy);
    END_FOR;
    ASSERT_TRUE(Ok);
    ASSERT_GT(G.DoneSeq, 0, 'some commands finished');
    ASSERT_GT(G.FailSeq, 0, 'some failed');
END_TEST

TEST 'FB_GroupReset: only from GroupErrorStop, not while the e-stop is pressed'
    VAR G : ST_AxesGroup; R : FB_GroupReset; K : FB_ScriptKernel; END_VAR
    G := F_TestGroup(GroupStandby, TRUE, TRUE);
    R(AxesGroup := G, Execute := TRUE);
    ASSERT_TRUE(R.Error);
    ASSERT_TRUE(R.ErrorID = ErrWrongState);
    ASSERT_EQ(G.CmdSeq, 0);
    R(AxesGroup := G, Execute := FALSE);
    R(AxesGroup := G, Execute := FALSE);
    G.State := GroupErrorStop;
    G.EStop := TRUE;
    R(AxesGroup := G, Execute := TRUE);
    ASSERT_TRUE(R.Error);
    ASSERT_TRUE(R.ErrorID = ErrEStopActive);
    ASSERT_EQ(G.CmdSeq, 0);
    R(AxesGroup := G, Execute := FALSE);
    R(AxesGroup := G, Execute := FALSE);
    G.EStop := FALSE;
    R(AxesGroup := G, Execute := TRUE);
    ASSERT_TRUE(R.Busy);
    ASSERT_TRUE(G.Cmd.Kind = CmdReset);
    K(G := G);
    K(G := G, Finish := TRUE);
    R(AxesGroup := G, Execute := TRUE);
    ASSERT_TRUE(R.Done);
END_TEST

TEST 'FB_GroupPower: Enable is a level, Status mirrors the group, Error on drive problems'
    VAR G : ST_AxesGroup; P : FB_GroupPower; END_VAR
    G := F_TestGroup(GroupDisabled, FALSE, FALSE);
    P(AxesGroup := G, Enable := TRUE);
    ASSERT_TRUE(G.PowerRequest);
    ASSERT_TRUE(P.Busy AND P.Valid);
    ASSERT_FALSE(P.Status);
    G.State := GroupStandby;
    G.PowerOn := TRUE;
    P(AxesGroup := G, Enable := TRUE);
    ASSERT_TRUE(P.Status);
    ASSERT_FALSE(P.Busy OR P.Error);
    G.State := GroupErrorStop;
    G.PowerOn := FALSE;
    G.ErrorID := ErrDriveFault;
    P(AxesGroup := G, Enable := TRUE);
    ASSERT_TRUE(P.Error);
    ASSERT_TRUE(P.ErrorID = ErrDriveFault);
    G.ErrorID := ErrFollowingError;
    P(AxesGroup := G, Enable := TRUE);
    ASSERT_FALSE(P.Error, 'not a power problem');
    P(AxesGroup := G, Enable := FALSE);
    ASSERT_FALSE(G.PowerRequest);
    ASSERT_FALSE(P.Valid OR P.Busy OR P.Error);
END_TEST

TEST 'FB_Jog: validation and JogHold'
    VAR G, G0 : ST_AxesGroup; J : FB_Jog; K : FB_ScriptKernel; Zero, Nan : LREAL; END_VAR
    Zero := 0.0;
    Nan := Zero / Zero;
    G := F_TestGroup(GroupStandby, FALSE, FALSE);
    G0 := G;
    J(AxesGroup := G, Execute := TRUE, Mode := JogJoint, Axis := 0, Velocity := 0.1);
    ASSERT_TRUE(J.ErrorID = ErrInvalidAxis);
    J(AxesGroup := G, Execute := FALSE);
    J(AxesGroup := G, Execute := FALSE);
    J(AxesGroup := G, Execute := TRUE, Mode := JogJoint, Axis := 4, Velocity := 0.1);
    ASSERT_TRUE(J.ErrorID = ErrInvalidAxis);
    J(AxesGroup := G, Execute := FALSE);
    J(AxesGroup := G, Execute := FALSE);
    J(AxesGroup := G, Execute := TRUE, Mode := JogJoint, Axis := 1, Velocity := Nan);
    ASSERT_TRUE(J.ErrorID = ErrNotFinite);
    J(AxesGroup := G, Execute := FALSE);
    J(AxesGroup := G, Execute := FALSE);
    J(AxesGroup := G, Execute := TRUE, Mode := JogJoint, Axis := 1, Velocity := 0.0);
    ASSERT_TRUE(J.ErrorID = ErrVelocityOutOfRange);
    J(AxesGroup := G, Execute := FALSE);
    J(AxesGroup := G, Execute := FALSE);
    J(AxesGroup := G, Execute := TRUE, Mode := JogJoint, Axis := 1, Velocity := -0.51);
    ASSERT_TRUE(J.ErrorID = ErrVelocityOutOfRange, 'above JogJointVelMax');
    J(AxesGroup := G, Execute := FALSE);
    J(AxesGroup := G, Execute := FALSE);
    J(AxesGroup := G, Execute := TRUE, Mode := JogCartesian, Axis := 1, Velocity := 0.1);
    ASSERT_TRUE(J.ErrorID = ErrNotHomed, 'Cartesian jog needs a homed group');
    J(AxesGroup := G, Execute := FALSE);
    J(AxesGroup := G, Execute := FALSE);
    G.Homed := TRUE;
    J(AxesGroup := G, Execute := TRUE, Mode := JogCartesian, Axis := 1, Velocity := 0.1);
    ASSERT_TRUE(J.ErrorID = ErrNotReady, 'and Ready');
    J(AxesGroup := G, Execute := FALSE);
    J(AxesGroup := G, Execute := FALSE);
    ASSERT_EQ(G.CmdSeq, G0.CmdSeq, 'no refused jog was posted');
    ASSERT_FALSE(G.JogHold);
    (* a joint jog before homing is allowed *)
    G.Homed := FALSE;
    J(AxesGroup := G, Execute := TRUE, Mode := JogJoint, Axis := 3, Velocity := -0.2);
    ASSERT_TRUE(J.Busy);
    ASSERT_TRUE(G.JogHold);
    ASSERT_EQ(G.Cmd.JogAxis, 3);
    ASSERT_NEAR(G.Cmd.JogVelocity, -0.2, 1.0E-15);
    K(G := G);
    J(AxesGroup := G, Execute := FALSE);
    ASSERT_FALSE(G.JogHold, 'Execute fell: the group ramps down');
    ASSERT_TRUE(J.Busy);
    K(G := G, Finish := TRUE);
    J(AxesGroup := G, Execute := FALSE);
    ASSERT_TRUE(J.Done);
END_TEST

TEST 'FB_GroupStop: refused in GroupDisabled and GroupErrorStop, and with a bad StopTime'
    VAR G : ST_AxesGroup; S : FB_GroupStop; Zero : LREAL; END_VAR
    Zero := 0.0;
    G := F_TestGroup(GroupDisabled, FALSE, FALSE);
    S(AxesGroup := G, Execute := TRUE);
    ASSERT_TRUE(S.ErrorID = ErrNotPowered);
    S(AxesGroup := G, Execute := FALSE);
    S(AxesGroup := G, Execute := FALSE);
    G.State := GroupErrorStop;
    S(AxesGroup := G, Execute := TRUE);
    ASSERT_TRUE(S.ErrorID = ErrGroupErrorStop);
    S(AxesGroup := G, Execute := FALSE);
    S(AxesGroup := G, Execute := FALSE);
    G.State := GroupMoving;
    S(AxesGroup := G, Execute := TRUE, StopTime := Zero / Zero);
    ASSERT_TRUE(S.ErrorID = ErrInvalidParameter);
    S(AxesGroup := G, Execute := FALSE);
    S(AxesGroup := G, Execute := FALSE);
    S(AxesGroup := G, Execute := TRUE, StopTime := 2.5);
    ASSERT_TRUE(S.ErrorID = ErrInvalidParameter, 'above StopTimeMax');
    ASSERT_EQ(G.CmdSeq, 0);
    ASSERT_FALSE(G.StopHold);
    S(AxesGroup := G, Execute := FALSE);
    S(AxesGroup := G, Execute := FALSE);
    G.State := GroupStopping;
    S(AxesGroup := G, Execute := TRUE, StopTime := 0.0);
    ASSERT_TRUE(S.Busy, 'a stop while stopping is accepted');
END_TEST

TEST 'FB_MovePickPlace: state checks (busy, not homed, not ready), group unchanged'
    VAR G, G0 : ST_AxesGroup; Mv : FB_MovePickPlace; P1, P2 : ST_Vec3; END_VAR
    P1 := F_Vec3(0.15, 0.0, 0.75);
    P2 := F_Vec3(-0.15, 0.0, 0.75);
    G := F_TestGroup(GroupMoving, TRUE, TRUE);
    G0 := G;
    Mv(AxesGroup := G, Execute := TRUE, P1 := P1, P2 := P2, Height := 0.025);
    ASSERT_TRUE(Mv.ErrorID = ErrGroupBusy);
    Mv(AxesGroup := G, Execute := FALSE);
    Mv(AxesGroup := G, Execute := FALSE);
    G.State := GroupStandby;
    G.Homed := FALSE;
    G.Ready := FALSE;
    Mv(AxesGroup := G, Execute := TRUE, P1 := P1, P2 := P2, Height := 0.025);
    ASSERT_TRUE(Mv.ErrorID = ErrNotHomed);
    Mv(AxesGroup := G, Execute := FALSE);
    Mv(AxesGroup := G, Execute := FALSE);
    G.Homed := TRUE;
    Mv(AxesGroup := G, Execute := TRUE, P1 := P1, P2 := P2, Height := 0.025);
    ASSERT_TRUE(Mv.ErrorID = ErrNotReady);
    ASSERT_EQ(G.CmdSeq, G0.CmdSeq);
    ASSERT_EQ(G.TakenSeq, G0.TakenSeq);
END_TEST

TEST 'a second FB_GroupStop takes over StopHold; the aborted first one does not release it'
    VAR G : ST_AxesGroup; S1 : FB_GroupStop; S2 : FB_GroupStop; K : FB_ScriptKernel; END_VAR
    G := F_TestGroup(GroupMoving, TRUE, TRUE);
    S1(AxesGroup := G, Execute := TRUE);
    K(G := G);
    S2(AxesGroup := G, Execute := TRUE);
    K(G := G);
    (* S2 is called first in this cycle, S1 (now aborted) after it *)
    S2(AxesGroup := G, Execute := TRUE);
    S1(AxesGroup := G, Execute := TRUE);
    ASSERT_TRUE(S1.CommandAborted);
    ASSERT_TRUE(S2.Busy);
    ASSERT_TRUE(G.StopHold, 'still held by S2');
    K(G := G, Finish := TRUE);
    S2(AxesGroup := G, Execute := FALSE);
    S1(AxesGroup := G, Execute := FALSE);
    ASSERT_TRUE(S2.Done);
    ASSERT_FALSE(G.StopHold, 'released by S2');
END_TEST
