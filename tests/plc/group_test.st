(* tests/plc: the group kernel FB_DeltaGroup with the PLCopen blocks, closed
   over three scripted CiA 402 drives and an ideal mechanism (FakeCia402.st):
   the start-up of fig. 4-6 (enable, joint hold, homing, origin, computed
   torque), jog, pick-and-place with a scripted plan, stop on the path,
   e-stop from every state (torque off within one cycle), fault and reset,
   supervision, and commands refused in the wrong state with the group
   going on with what it did. *)

FUNCTION_BLOCK FB_Rig
VAR_INPUT
    N         : INT := 1;  (* cycles per call *)
    DoReady   : BOOL;      (* macro: power on and home until Ready (clears itself) *)
    DoRelease : BOOL;      (* macro: release the e-stop and reset (clears itself) *)
END_VAR
VAR_OUTPUT
    EStopReaction : BOOL;  (* the cycle just run had quick stop and torque 0 on every drive, GroupErrorStop *)
    ReadyOk       : BOOL;  (* result of DoReady *)
    ResetOk       : BOOL;  (* result of DoRelease *)
END_VAR
VAR
    G      : ST_AxesGroup;
    K      : FB_DeltaGroup;
    R      : FB_FakeRobot;
    Power  : FB_GroupPower;
    Home   : FB_GroupHome;
    MoveCmd : FB_MovePickPlace;
    Jog    : FB_Jog;
    Stop   : FB_GroupStop;
    Reset  : FB_GroupReset;
    EStopOk : BOOL := TRUE;
    PowerOn, HomeEx, ForceSearch, MoveEx, JogEx, StopEx, ResetEx : BOOL;
    JogMode : E_JogMode;
    JogAxis : INT := 1;
    JogVel  : LREAL := 0.1;
    P1, P2  : ST_Vec3;
    Height  : LREAL := 0.025;
    MotionTime, Dwell : LREAL;
    Cycles  : DINT;
    StopTime : LREAL;
    Plan    : ST_PlanResult;
    AutoPlan : BOOL := TRUE;   (* answer plan requests at once *)
    PlanValid : BOOL := TRUE;
    PlanTGo : LREAL := 0.3;
    PlanAfGo : LREAL := 0.62;
    Init    : BOOL;
    Count   : UDINT;           (* cycles run *)
    MaxTorqueOut : INT;        (* largest |0x6071| sent *)
    I, M : INT;
    Cyc     : INT;
END_VAR
IF NOT Init THEN
    Init := TRUE;
    G.Config := F_GroupConfigThesis(0.001);
    (* the fake joints follow the command, not the torque: the standing-count
       torque check means nothing here (its own test turns it back on) *)
    G.Config.StillTorqueMax := 1.0E3;
    P1 := F_Vec3(0.15, 0.0, 0.75);
    P2 := F_Vec3(-0.15, 0.0, 0.75);
END_IF;
(* macros: how many cycles to run *)
M := 0;
IF DoReady THEN
    DoReady := FALSE;
    M := 1;
    PowerOn := TRUE;
    HomeEx := FALSE;
    Cyc := 15000;
ELSIF DoRelease THEN
    DoRelease := FALSE;
    M := 2;
    EStopOk := TRUE;
    HomeEx := FALSE;
    MoveEx := FALSE;
    JogEx := FALSE;
    StopEx := FALSE;
    ResetEx := FALSE;
    Cyc := 3000;
ELSE
    Cyc := MAX(N, INT#1);
END_IF;
FOR I := 1 TO Cyc DO
    IF (M = 1) AND (I = 20) THEN
        HomeEx := TRUE;
    ELSIF (M = 2) AND (I = 4) THEN
        ResetEx := TRUE;
    END_IF;
    Power(AxesGroup := G, Enable := PowerOn);
    Home(AxesGroup := G, Execute := HomeEx, ForceSearch := ForceSearch);
    MoveCmd(AxesGroup := G, Execute := MoveEx, P1 := P1, P2 := P2, Height := Height, MotionTime := MotionTime,
         Dwell := Dwell, Cycles := Cycles);
    Jog(AxesGroup := G, Execute := JogEx, Mode := JogMode, Axis := JogAxis, Velocity := JogVel);
    Stop(AxesGroup := G, Execute := StopEx, StopTime := StopTime);
    Reset(AxesGroup := G, Execute := ResetEx);
    K(Group := G, EStopOk := EStopOk, In1 := R.Tx1, In2 := R.Tx2, In3 := R.Tx3, PlanResult := Plan);
    R(Rx1 := K.Out1, Rx2 := K.Out2, Rx3 := K.Out3, CmdQ := G.CmdQ, Q := G.Q);
    IF AutoPlan AND (K.PlanRequest.Id <> 0) AND (K.PlanRequest.Id <> Plan.Id) THEN
        Plan.Valid := PlanValid;
        Plan.AfGo := PlanAfGo;
        Plan.TGo := PlanTGo;
        Plan.AfBack := 1.0 - PlanAfGo;
        Plan.TBack := PlanTGo;
        Plan.Id := K.PlanRequest.Id;
    END_IF;
    MaxTorqueOut := MAX(MaxTorqueOut, ABS(K.Out1.TargetTorque), ABS(K.Out2.TargetTorque), ABS(K.Out3.TargetTorque));
    Count := Count + 1;
    EStopReaction := (K.Out1.TargetTorque = 0) AND (K.Out2.TargetTorque = 0) AND (K.Out3.TargetTorque = 0)
        AND (K.Out1.Controlword = WORD#16#0002) AND (K.Out2.Controlword = WORD#16#0002)
        AND (K.Out3.Controlword = WORD#16#0002)
        AND (G.Torque[1] = 0.0) AND (G.Torque[2] = 0.0) AND (G.Torque[3] = 0.0)
        AND (G.State = GroupErrorStop) AND K.TorqueOff;
    IF (M = 1) AND (I > 20) AND Home.Done THEN
        EXIT;
    ELSIF (M = 2) AND (I > 4) AND (Reset.Done OR Reset.Error) THEN
        EXIT;
    END_IF;
END_FOR;
IF M = 1 THEN
    ReadyOk := Home.Done AND G.Ready AND (G.State = GroupStandby);
    HomeEx := FALSE;
ELSIF M = 2 THEN
    ResetOk := Reset.Done;
    ResetEx := FALSE;
END_IF;
END_FUNCTION_BLOCK

(* a rig with faster homing settings, the arms starting near the switches *)
SETUP
    VAR F : FB_Rig; I : INT; Zero : LREAL; END_VAR
    Zero := 0.0;
    F.R.Theta[1] := -0.55;
    F.R.Theta[2] := -0.50;
    F.R.Theta[3] := -0.60;
    F(N := 1);
    F.G.Config.SearchVelocity := 0.5;
    F.G.Config.IndexVelocity := 0.3;
    F.G.Config.HomingAcc := 10.0;
    F.G.Config.OriginJointVel := 1.0;
    F.G.Config.OriginTimeMin := 0.3;
    F.G.Config.ApproachVelocity := 0.5;
    F.G.Config.ApproachTimeMin := 0.2;
END_SETUP

TEST 'start-up (fig. 4-6): power on -> CiA 402 enable -> joint hold; nothing moves'
    VAR Rig : FB_Rig; Saw06, Saw07 : BOOL; END_VAR
    Rig.R.Theta[1] := 0.3;
    Rig(N := 5);
    ASSERT_TRUE(Rig.G.State = GroupDisabled);
    ASSERT_TRUE(Rig.G.Phase = PhasePowerUp);
    ASSERT_EQ(Rig.K.Out1.Controlword, WORD#0);
    ASSERT_EQ(Rig.MaxTorqueOut, 0);
    Rig.PowerOn := TRUE;
    FOR I := 1 TO 20 DO
        Rig(N := 1);
        IF Rig.K.Out2.Controlword = WORD#16#0006 THEN Saw06 := TRUE; END_IF;
        IF Rig.K.Out2.Controlword = WORD#16#0007 THEN Saw07 := TRUE; END_IF;
        IF Rig.G.State = GroupDisabled THEN
            ASSERT_TRUE(Rig.G.Phase = PhaseEnabling);
            ASSERT_TRUE(Rig.Power.Busy);
        END_IF;
    END_FOR;
    ASSERT_TRUE(Saw06 AND Saw07, 'shutdown and switch on were sent');
    ASSERT_TRUE(Rig.G.State = GroupStandby);
    ASSERT_TRUE(Rig.G.Phase = PhaseJointHold);
    ASSERT_TRUE(Rig.G.Ctrl = CtrlJointPid);
    ASSERT_TRUE(Rig.Power.Status);
    ASSERT_TRUE(Rig.G.PowerOn);
    ASSERT_FALSE(Rig.G.Homed OR Rig.G.Ready);
    ASSERT_TRUE(Rig.R.D1.State = Cia402OperationEnabled);
    ASSERT_TRUE(Rig.R.D3.State = Cia402OperationEnabled);
    ASSERT_EQ(Rig.K.Out3.Controlword, WORD#16#000F);
    ASSERT_NEAR(Rig.R.Theta[1], 0.3, 1.0E-9, 'held where it was');
    ASSERT_NEAR(Rig.G.Q[1], 0.0, 1.0E-5, 'before homing the angles are relative to the enable');
END_TEST

TEST 'homing with the default configuration: switch, index, offset, origin, computed torque, Ready'
    VAR Rig : FB_Rig; SawSearch, SawIndex, SawOrigin, Down : BOOL; MinTheta : LREAL; J : DINT; END_VAR
    Rig.PowerOn := TRUE;
    Rig(N := 20);
    Rig.HomeEx := TRUE;
    MinTheta := 10.0;
    FOR J := 1 TO 20000 DO
        Rig(N := 1);
        IF Rig.G.Phase = PhaseHomingSearch THEN SawSearch := TRUE; END_IF;
        IF Rig.G.Phase = PhaseHomingIndex THEN SawIndex := TRUE; END_IF;
        IF Rig.G.Phase = PhaseToOrigin THEN SawOrigin := TRUE; END_IF;
        MinTheta := MIN(MinTheta, Rig.R.Theta[2]);
        IF Rig.Home.Done THEN EXIT; END_IF;
        ASSERT_TRUE(Rig.Home.Busy, 'Busy until Done');
    END_FOR;
    ASSERT_TRUE(Rig.Home.Done, 'homing finished');
    ASSERT_TRUE(SawSearch AND SawIndex AND SawOrigin, 'the three phases of fig. 4-6');
    ASSERT_LT(MinTheta, -0.65, 'the arm reached its negative (lower) limit switch');
    ASSERT_GT(MinTheta, -0.70, 'and stopped right after it');
    ASSERT_TRUE(Rig.G.Homed AND Rig.G.Ready);
    ASSERT_TRUE(Rig.G.State = GroupStandby);
    ASSERT_TRUE(Rig.G.Phase = PhaseReady);
    ASSERT_TRUE(Rig.G.Ctrl = CtrlComputedTorque);
    (* the offset: the PLC's angles are now the true ones (quantisation 3 urad) *)
    ASSERT_NEAR(Rig.G.Q[1], Rig.R.Theta[1], 1.0E-5);
    ASSERT_NEAR(Rig.G.Q[2], Rig.R.Theta[2], 1.0E-5);
    ASSERT_NEAR(Rig.G.Q[3], Rig.R.Theta[3], 1.0E-5);
    ASSERT_NEAR(Rig.R.Theta[1], 0.17741940890290725, 1.0E-4, 'IK of the origin');
    ASSERT_NEAR(Rig.G.Pos.X, 0.0, 1.0E-4);
    ASSERT_NEAR(Rig.G.Pos.Y, 0.0, 1.0E-4);
    ASSERT_NEAR(Rig.G.Pos.Z, 0.7, 1.0E-4, 'at the robot origin [0, 0, 0.700] m');
    ASSERT_NEAR(Rig.G.CmdPos.Z, 0.7, 1.0E-12);
    Rig.HomeEx := FALSE;
    Rig(N := 2);
    ASSERT_FALSE(Rig.Home.Done);
    (* stays put under computed torque *)
    Rig(N := 500);
    ASSERT_NEAR(Rig.G.Pos.Z, 0.7, 1.0E-4);
    ASSERT_TRUE(Rig.G.State = GroupStandby);
END_TEST

TEST 'homing with the index from 0x60FD bit 2 (no touch probe) gives the same reference within one cycle of travel'
    F.G.Config.UseTouchProbe := FALSE;
    F.PowerOn := TRUE;
    F(N := 20);
    F.HomeEx := TRUE;
    FOR I := 1 TO 10000 DO
        F(N := 1);
        IF F.Home.Done THEN EXIT; END_IF;
    END_FOR;
    ASSERT_TRUE(F.Home.Done);
    ASSERT_EQ(F.K.Out1.TouchProbeFunction, WORD#0, 'the probe was not used');
    (* the edge is seen up to one cycle late: <= IndexVelocity * 1 ms *)
    ASSERT_NEAR(F.G.Q[1], F.R.Theta[1], 0.3 * 0.001 + 1.0E-5);
    ASSERT_NEAR(F.G.Q[2], F.R.Theta[2], 0.3 * 0.001 + 1.0E-5);
    ASSERT_TRUE(F.G.Ready);
END_TEST

TEST 'homing fails without a switch within SearchRange: GroupErrorStop, ErrHomingFailed, FB Error'
    F.R.D1.NegSwitch := -5.0;   (* the switch of arm 1 is broken *)
    F.G.Config.SearchRange := 0.5;
    F.PowerOn := TRUE;
    F(N := 20);
    F.HomeEx := TRUE;
    FOR I := 1 TO 5000 DO
        F(N := 1);
        IF F.Home.Error THEN EXIT; END_IF;
    END_FOR;
    ASSERT_TRUE(F.Home.Error);
    ASSERT_EQ(F.Home.ErrorID, ErrHomingFailed);
    ASSERT_TRUE(F.G.State = GroupErrorStop);
    ASSERT_FALSE(F.G.Homed);
    ASSERT_EQ(F.K.Out1.TargetTorque, 0);
END_TEST


TEST 'Cartesian jog moves the platform along z only, ramps, stops when Execute falls, holds at ZMax'
    VAR Z0 : LREAL; END_VAR
    F(DoReady := TRUE);
    ASSERT_TRUE(F.ReadyOk);
    F.JogMode := JogCartesian;
    F.JogAxis := 3;
    F.JogVel := 0.1;
    F.JogEx := TRUE;
    Z0 := F.G.CmdPos.Z;
    F(N := 1);
    ASSERT_TRUE(F.G.State = GroupMoving);
    ASSERT_TRUE(F.G.Phase = PhaseManual);
    F(N := 500);
    (* ramp 0.1 s at 1 m/s^2, then 0.1 m/s *)
    ASSERT_NEAR(F.G.CmdPos.Z - Z0, 0.1 * 0.5 - 0.005, 2.0E-4);
    ASSERT_NEAR(F.G.CmdPos.X, 0.0, 1.0E-12, 'x untouched');
    ASSERT_NEAR(F.G.Pos.Z, F.G.CmdPos.Z, 1.0E-3, 'the platform follows');
    F.JogEx := FALSE;
    F(N := 1);
    ASSERT_TRUE(F.Jog.Busy, 'ramping down');
    F(N := 150);
    ASSERT_TRUE(F.G.State = GroupStandby);
    Z0 := F.G.CmdPos.Z;
    F(N := 10);
    ASSERT_EQ(F.G.CmdPos.Z, Z0, 'at rest');
    (* to the limit: ZMax = 0.9 m *)
    F.JogEx := TRUE;
    F.JogVel := 0.25;
    F(N := 2000);
    ASSERT_TRUE(F.Jog.AtLimit);
    ASSERT_TRUE(F.Jog.Busy, 'holding, not an error');
    ASSERT_LE(F.G.CmdPos.Z, 0.9);
    ASSERT_GT(F.G.CmdPos.Z, 0.899);
    ASSERT_TRUE(F.G.State = GroupMoving);
END_TEST

TEST 'joint jog under computed torque follows the joint; the counter of drive 3 wraps on the way'
    VAR Q30 : LREAL; END_VAR
    F(DoReady := TRUE);
    ASSERT_TRUE(F.ReadyOk);
    F.JogMode := JogJoint;
    F.JogAxis := 3;
    F.JogVel := 0.2;
    Q30 := F.G.Q[3];
    F.JogEx := TRUE;
    F(N := 600);
    F.JogEx := FALSE;
    F(N := 300);
    ASSERT_TRUE(F.Jog.Done OR (F.G.State = GroupStandby));
    ASSERT_GT(F.G.Q[3] - Q30, 0.09);
    ASSERT_LT(F.R.D3.Tx.PositionActual, 0, 'the DINT counter wrapped');
    ASSERT_NEAR(F.G.Q[3], F.R.Theta[3], 1.0E-5, 'the angle is continuous across the wrap');
    ASSERT_NEAR(F.G.Q[1], 0.17741940890290725, 1.0E-4, 'the other joints stayed');
    ASSERT_TRUE(F.G.Ready);
END_TEST

TEST 'joint jog before homing, and never further into an active limit switch'
    F.PowerOn := TRUE;
    F(N := 20);
    F.JogMode := JogJoint;
    F.JogAxis := 1;
    F.JogVel := -0.3;
    F.JogEx := TRUE;
    F(N := 2000);
    ASSERT_TRUE(F.Jog.AtLimit, 'held at the switch');
    ASSERT_LE(F.R.Theta[1], -0.65);
    ASSERT_GT(F.R.Theta[1], -0.66);
    ASSERT_TRUE(F.G.State = GroupMoving, 'no error: the switch was expected');
    F.JogEx := FALSE;
    F(N := 5);
    F.JogVel := 0.3;
    F.JogEx := TRUE;
    F(N := 300);
    ASSERT_GT(F.R.Theta[1], -0.60, 'away from the switch');
END_TEST

TEST 'pick-and-place: plan request, approach, strokes on the ellipse with dwell, Done after the cycles'
    VAR SawPlan, SawAuto, Lifted : BOOL; MinZ, Dx, MaxStep : LREAL; Prev : ST_Vec3; J : INT; END_VAR
    F(DoReady := TRUE);
    ASSERT_TRUE(F.ReadyOk);
    F.Dwell := 0.05;
    F.Cycles := 2;
    F.AutoPlan := FALSE;
    F.MoveEx := TRUE;
    F(N := 1);
    ASSERT_TRUE(F.MoveCmd.Busy);
    F(N := 5);
    ASSERT_TRUE(F.G.Phase = PhasePlanning);
    ASSERT_NEQ(F.K.PlanRequest.Id, 0);
    ASSERT_NEAR(F.K.PlanRequest.P2.X, -0.15, 1.0E-15);
    ASSERT_FALSE(F.K.PlanRequest.FixedAf, 'time-optimal');
    ASSERT_NEAR(F.G.CmdPos.Z, 0.7, 1.0E-12, 'waits at the origin');
    F.AutoPlan := TRUE;
    MinZ := 1.0;
    MaxStep := 0.0;
    Prev := F.G.CmdPos;
    FOR J := 1 TO 5000 DO
        F(N := 1);
        IF F.G.Phase = PhaseAuto THEN SawAuto := TRUE; END_IF;
        IF F.G.Phase = PhasePlanning THEN SawPlan := TRUE; END_IF;
        Dx := F_Vec3Norm(F_Vec3Sub(F.G.CmdPos, Prev));
        MaxStep := MAX(MaxStep, Dx);
        Prev := F.G.CmdPos;
        IF F.G.CyclesDone >= 1 THEN
            MinZ := MIN(MinZ, F.G.CmdPos.Z);
        END_IF;
        IF F.MoveCmd.Done THEN EXIT; END_IF;
    END_FOR;
    ASSERT_TRUE(F.MoveCmd.Done);
    ASSERT_TRUE(SawAuto);
    ASSERT_EQ(F.MoveCmd.CyclesDone, 2);
    ASSERT_NEAR(F.G.PlanAf, 0.62, 1.0E-12, 'the plan in use');
    ASSERT_NEAR(F.G.CmdPos.X, 0.15, 1.0E-9, 'ends at P1');
    ASSERT_NEAR(F.G.CmdPos.Z, 0.75, 1.0E-9);
    ASSERT_NEAR(MinZ, 0.725, 1.0E-4, 'the lift of 25 mm towards the base');
    (* modified sine, 0.3 m in 0.3 s: peak speed about Ca/pi * 1.03 m/s ~ 1.8 m/s *)
    (* the speed along the ellipse is at most A*Ca/T (|dP/ds| <= pi*A, ds/dt <= Ca/(pi*T)),
       A = 0.15 m, Ca = 5.21457 (a = 0.125), T = 0.3 s: 2.607 m/s *)
    ASSERT_LE(MaxStep, 0.0026073, 'continuous setpoint (m per 1 ms)');
    ASSERT_GT(MaxStep, 0.0023);
    ASSERT_NEAR(F.G.Pos.X, 0.15, 1.0E-3, 'the platform followed');
    F.MoveEx := FALSE;
    F(N := 2);
    ASSERT_TRUE(F.G.State = GroupStandby);
    ASSERT_TRUE(F.G.Ready);
END_TEST

TEST 'a given motion time shorter than the time-optimal one is refused (ErrPeriodTooShort), the robot waits'
    F(DoReady := TRUE);
    ASSERT_TRUE(F.ReadyOk);
    F.MotionTime := 0.2;   (* the planner says 0.3 s *)
    F.MoveEx := TRUE;
    F(N := 5);
    ASSERT_TRUE(F.MoveCmd.Error);
    ASSERT_EQ(F.MoveCmd.ErrorID, ErrPeriodTooShort);
    ASSERT_TRUE(F.K.PlanRequest.FixedAf);
    ASSERT_TRUE(F.G.State = GroupStandby);
    ASSERT_NEAR(F.G.CmdPos.Z, 0.7, 1.0E-12, 'did not move');
    F.MoveEx := FALSE;
    F(N := 3);
    F.PlanValid := FALSE;
    F.MotionTime := 0.0;
    F.MoveEx := TRUE;
    F(N := 5);
    ASSERT_EQ(F.MoveCmd.ErrorID, ErrPlanFailed);
    ASSERT_TRUE(F.G.State = GroupStandby);
    F.MoveEx := FALSE;
    F(N := 3);
    F.AutoPlan := FALSE;
    F.MoveEx := TRUE;
    F(N := 5100);
    ASSERT_EQ(F.MoveCmd.ErrorID, ErrPlanTimeout);
    ASSERT_NEAR(F.G.CmdPos.Z, 0.7, 1.0E-12);
END_TEST

TEST 'FB_GroupStop during a stroke: CommandAborted, braking ON the ellipse, Done at rest, Standby after Execute'
    VAR J : INT; Ex, Ez, V, VPrev : LREAL; OnPath : BOOL; Prev : ST_Vec3; Stopped : BOOL; N : INT; END_VAR
    F(DoReady := TRUE);
    ASSERT_TRUE(F.ReadyOk);
    F.Cycles := 0;
    F.MoveEx := TRUE;
    (* wait for the first go stroke, 0.12 s into it *)
    FOR J := 1 TO 3000 DO
        F(N := 1);
        IF F.K.Cycle.Stage = 2 THEN EXIT; END_IF;
    END_FOR;
    F(N := 120);
    ASSERT_EQ(F.K.Cycle.Stage, 2);
    F.StopEx := TRUE;
    F.StopTime := 0.2;
    F(N := 1);
    Prev := F.G.CmdPos;
    OnPath := TRUE;
    VPrev := 10.0;
    FOR J := 1 TO 400 DO
        F(N := 1);
        IF J = 1 THEN
            ASSERT_TRUE(F.MoveCmd.CommandAborted, 'the move was aborted by the stop');
            ASSERT_TRUE(F.G.State = GroupStopping);
            ASSERT_FALSE(F.Stop.Error);
            ASSERT_FALSE(F.Stop.Done);
            ASSERT_TRUE(F.Stop.Busy);
        END_IF;
        (* the path P1 -> P2 in y = 0: (x/0.15)^2 + ((z - 0.75)/0.025)^2 = 1 *)
        Ex := F.G.CmdPos.X / 0.15;
        Ez := (F.G.CmdPos.Z - 0.75) / 0.025;
        IF ABS(Ex * Ex + Ez * Ez - 1.0) > 1.0E-9 THEN OnPath := FALSE; END_IF;
        V := F_Vec3Norm(F_Vec3Sub(F.G.CmdPos, Prev)) / 0.001;
        Prev := F.G.CmdPos;
        IF F.Stop.Done AND NOT Stopped THEN
            Stopped := TRUE;
            N := J;
        END_IF;
        ASSERT_LE(V, 2.6073, 'never faster than the path at full speed');
        IF J = 1 THEN
            VPrev := V;
        ELSIF J = 120 THEN
            ASSERT_LT(V, 0.5 * VPrev, 'braking');
        END_IF;
    END_FOR;
    ASSERT_TRUE(OnPath, 'the stop stays on the path');
    ASSERT_TRUE(Stopped);
    ASSERT_LE(N, 205, 'at rest within StopTime');
    ASSERT_LT(V, 1.0E-12, 'at rest');
    ASSERT_TRUE(F.G.State = GroupStopping, 'held while Execute');
    ASSERT_GT(F.G.CmdPos.Z, 0.7);
    F.StopEx := FALSE;
    F(N := 2);
    ASSERT_TRUE(F.G.State = GroupStandby);
    ASSERT_TRUE(F.G.Ready);
    F.MoveEx := FALSE;
    F(N := 2);
    ASSERT_FALSE(F.MoveCmd.CommandAborted);
END_TEST

TEST 'commands in the wrong state are refused with the ErrorID and the running motion goes on'
    VAR Z1 : LREAL; END_VAR
    F(DoReady := TRUE);
    ASSERT_TRUE(F.ReadyOk);
    F.JogMode := JogCartesian;
    F.JogAxis := 3;
    F.JogVel := 0.05;
    F.JogEx := TRUE;
    F(N := 200);
    ASSERT_TRUE(F.G.State = GroupMoving);
    F.HomeEx := TRUE;
    F.MoveEx := TRUE;
    F.ResetEx := TRUE;
    F(N := 1);
    ASSERT_EQ(F.Home.ErrorID, ErrGroupBusy);
    ASSERT_EQ(F.MoveCmd.ErrorID, ErrGroupBusy);
    ASSERT_EQ(F.Reset.ErrorID, ErrWrongState);
    Z1 := F.G.CmdPos.Z;
    F(N := 100);
    ASSERT_TRUE(F.Jog.Busy AND F.Jog.Active, 'the jog goes on');
    ASSERT_TRUE(F.G.State = GroupMoving);
    ASSERT_NEAR(F.G.CmdPos.Z - Z1, 0.005, 1.0E-6, '0.05 m/s for 0.1 s');
END_TEST

TEST 'power off while jogging: CommandAborted, drives disabled, GroupDisabled'
    F(DoReady := TRUE);
    F.JogMode := JogJoint;
    F.JogAxis := 2;
    F.JogEx := TRUE;
    F(N := 50);
    F.PowerOn := FALSE;
    F(N := 1);
    ASSERT_TRUE(F.G.State = GroupDisabled);
    ASSERT_EQ(F.K.Out2.Controlword, WORD#0);
    ASSERT_EQ(F.K.Out2.TargetTorque, 0);
    F(N := 1);
    ASSERT_TRUE(F.Jog.CommandAborted);
    ASSERT_FALSE(F.G.Ready);
    ASSERT_TRUE(F.G.Homed, 'the encoder reference survives a power off of the stage');
END_TEST



TEST 'e-stop from every state: quick stop and torque 0 in the same cycle, GroupErrorStop, reset'
    VAR J : INT; END_VAR
    (* GroupDisabled, not powered *)
    F(N := 5);
    F.EStopOk := FALSE;
    F(N := 1);
    ASSERT_TRUE(F.EStopReaction, 'from GroupDisabled');
    ASSERT_EQ(F.G.ErrorID, ErrEStop);
    ASSERT_TRUE(F.G.Phase = PhaseEStop);
    F(DoRelease := TRUE);
    ASSERT_TRUE(F.ResetOk);
    ASSERT_TRUE(F.G.State = GroupDisabled, 'reset without power: GroupDisabled');
    (* during the enable sequence *)
    F.PowerOn := TRUE;
    F(N := 2);
    ASSERT_TRUE(F.G.Phase = PhaseEnabling);
    F.EStopOk := FALSE;
    F(N := 1);
    ASSERT_TRUE(F.EStopReaction, 'from the enable sequence');
    F(DoRelease := TRUE);
    ASSERT_TRUE(F.ResetOk);
    ASSERT_TRUE(F.G.State = GroupStandby);
    ASSERT_TRUE(F.G.Phase = PhaseJointHold);
    (* GroupStandby, joint hold *)
    F(N := 10);
    F.EStopOk := FALSE;
    F(N := 1);
    ASSERT_TRUE(F.EStopReaction, 'from the joint hold');
    F(DoRelease := TRUE);
    ASSERT_TRUE(F.ResetOk);
    (* GroupHoming, reference search *)
    F.HomeEx := TRUE;
    F(N := 50);
    ASSERT_TRUE(F.G.State = GroupHoming);
    F.EStopOk := FALSE;
    F(N := 1);
    ASSERT_TRUE(F.EStopReaction, 'from the reference search');
    F(N := 1);
    ASSERT_TRUE(F.Home.Error);
    ASSERT_EQ(F.Home.ErrorID, ErrEStop);
    ASSERT_FALSE(F.G.Homed, 'an interrupted search leaves the group not homed');
    F(DoRelease := TRUE);
    ASSERT_TRUE(F.ResetOk);
    (* GroupHoming, move to the origin *)
    F.HomeEx := TRUE;
    FOR J := 1 TO 10000 DO
        F(N := 1);
        IF F.G.Phase = PhaseToOrigin THEN EXIT; END_IF;
    END_FOR;
    F(N := 20);
    ASSERT_TRUE(F.G.Phase = PhaseToOrigin);
    F.EStopOk := FALSE;
    F(N := 1);
    ASSERT_TRUE(F.EStopReaction, 'from the move to the origin');
    F(DoRelease := TRUE);
    ASSERT_TRUE(F.ResetOk);
    ASSERT_TRUE(F.G.Homed AND NOT F.G.Ready, 'homed, but not at a known pose under computed torque');
    (* GroupStandby, Ready (return to origin first: homing without a search) *)
    F(DoReady := TRUE);
    ASSERT_TRUE(F.ReadyOk);
    F.EStopOk := FALSE;
    F(N := 1);
    ASSERT_TRUE(F.EStopReaction, 'from Ready');
    F(DoRelease := TRUE);
    F(DoReady := TRUE);
    ASSERT_TRUE(F.ReadyOk);
    (* GroupMoving, jog *)
    F.JogMode := JogCartesian;
    F.JogAxis := 1;
    F.JogEx := TRUE;
    F(N := 100);
    F.EStopOk := FALSE;
    F(N := 1);
    ASSERT_TRUE(F.EStopReaction, 'from a jog');
    F(DoRelease := TRUE);
    F(DoReady := TRUE);
    ASSERT_TRUE(F.ReadyOk);
    (* GroupMoving, planning *)
    F.AutoPlan := FALSE;
    F.MoveEx := TRUE;
    F(N := 10);
    ASSERT_TRUE(F.G.Phase = PhasePlanning);
    F.EStopOk := FALSE;
    F(N := 1);
    ASSERT_TRUE(F.EStopReaction, 'while planning');
    F.AutoPlan := TRUE;
    F(DoRelease := TRUE);
    F(DoReady := TRUE);
    ASSERT_TRUE(F.ReadyOk);
    (* GroupMoving, automatic cycle *)
    F.MoveEx := TRUE;
    F(N := 600);
    ASSERT_TRUE(F.G.Phase = PhaseAuto);
    F.EStopOk := FALSE;
    F(N := 1);
    ASSERT_TRUE(F.EStopReaction, 'from the automatic cycle');
    F(N := 1);
    ASSERT_EQ(F.MoveCmd.ErrorID, ErrEStop);
    F(DoRelease := TRUE);
    F(DoReady := TRUE);
    ASSERT_TRUE(F.ReadyOk);
    (* GroupStopping *)
    F.MoveEx := TRUE;
    F(N := 600);
    F.StopEx := TRUE;
    F(N := 50);
    ASSERT_TRUE(F.G.State = GroupStopping);
    F.EStopOk := FALSE;
    F(N := 1);
    ASSERT_TRUE(F.EStopReaction, 'from GroupStopping');
    F(DoRelease := TRUE);
    (* GroupErrorStop after a fault *)
    F.R.D1.InjectFault := TRUE;
    F(N := 3);
    ASSERT_TRUE(F.G.State = GroupErrorStop);
    F.EStopOk := FALSE;
    F(N := 1);
    ASSERT_EQ(F.K.Out2.Controlword, WORD#16#0002);
    ASSERT_EQ(F.K.Out3.TargetTorque, 0);
    ASSERT_TRUE(F.K.TorqueOff);
    ASSERT_EQ(F.MaxTorqueOut > 0, TRUE, 'torque was sent in the operating states');
END_TEST

TEST 'drive fault: GroupErrorStop with the axis and 0x603F, the others quick-stopped; reset re-enables'
        F(DoReady := TRUE);
    ASSERT_TRUE(F.ReadyOk);
    F.R.D2.InjectFault := TRUE;
    F(N := 1);
    F(N := 1);
    ASSERT_TRUE(F.G.State = GroupErrorStop);
    ASSERT_TRUE(F.EStopReaction = FALSE, 'drive 2 is in Fault: its controlword is not a quick stop');
    ASSERT_EQ(F.G.ErrorID, ErrDriveFault);
    ASSERT_EQ(F.G.ErrorAxis, 2);
    ASSERT_EQ(F.G.DriveError, WORD#16#2310);
    F(N := 1);
    ASSERT_TRUE(F.Power.Error);
    ASSERT_EQ(F.Power.ErrorID, ErrDriveFault);
    ASSERT_EQ(F.K.Out1.Controlword, WORD#16#0002);
    ASSERT_EQ(F.K.Out1.TargetTorque, 0);
    ASSERT_TRUE(F.G.Phase = PhaseFault);
    F(N := 10);
    ASSERT_TRUE(F.R.D2.State = Cia402Fault);
    (* commands other than the reset are refused *)
    F.HomeEx := TRUE;
    F(N := 1);
    ASSERT_EQ(F.Home.ErrorID, ErrGroupErrorStop);
    F.HomeEx := FALSE;
    F.R.D2.InjectFault := FALSE;
    F(DoRelease := TRUE);
    ASSERT_TRUE(F.ResetOk);
    ASSERT_GE(F.R.D2.ResetEdges, 1);
    ASSERT_TRUE(F.G.State = GroupStandby);
    ASSERT_TRUE(F.G.Homed AND NOT F.G.Ready);
    ASSERT_EQ(F.G.ErrorID, MotionOk);
    ASSERT_TRUE(F.R.D2.State = Cia402OperationEnabled);
    (* back to Ready: return to the origin without a new search *)
    F(DoReady := TRUE);
    ASSERT_TRUE(F.ReadyOk);
END_TEST

TEST 'an encoder fault loses the reference; a persistent fault makes the reset fail (ErrResetFailed)'
        F(DoReady := TRUE);
    F.R.D3.ErrorCode := WORD#16#7305;
    F.R.D3.Persistent := TRUE;
    F.R.D3.InjectFault := TRUE;
    F(N := 3);
    ASSERT_EQ(F.G.ErrorID, ErrDriveFault);
    ASSERT_FALSE(F.G.Homed);
    F(DoRelease := TRUE);
    ASSERT_FALSE(F.ResetOk);
    ASSERT_EQ(F.Reset.ErrorID, ErrResetFailed);
    ASSERT_TRUE(F.G.State = GroupErrorStop);
    ASSERT_EQ(F.K.Out3.TargetTorque, 0);
END_TEST

TEST 'supervision: following error, limit switch, controller refusal with a NaN gain -> GroupErrorStop, torque 0'
    VAR J : INT; END_VAR
    F(DoReady := TRUE);
    (* the mechanism stops following, its encoders alive (one count back and
       forth every cycle): following error under computed torque; the reference
       is not trusted any more (issue 14), the reset leaves the group not homed *)
    F.R.Follow := FALSE;
    F.JogMode := JogCartesian;
    F.JogAxis := 1;
    F.JogVel := 0.2;
    F.JogEx := TRUE;
    FOR J := 1 TO 1000 DO
        IF (J MOD 2) = 0 THEN
            F.R.Theta[1] := F.R.Theta[1] + 4.0E-6;
            F.R.Theta[2] := F.R.Theta[2] + 4.0E-6;
            F.R.Theta[3] := F.R.Theta[3] + 4.0E-6;
        ELSE
            F.R.Theta[1] := F.R.Theta[1] - 4.0E-6;
            F.R.Theta[2] := F.R.Theta[2] - 4.0E-6;
            F.R.Theta[3] := F.R.Theta[3] - 4.0E-6;
        END_IF;
        F(N := 1);
        IF F.G.State = GroupErrorStop THEN EXIT; END_IF;
    END_FOR;
    ASSERT_EQ(F.G.ErrorID, ErrFollowingError);
    ASSERT_EQ(F.K.Out1.TargetTorque, 0);
    ASSERT_FALSE(F.G.Homed, 'a following error clears Homed');
    F(N := 1);
    ASSERT_EQ(F.Jog.ErrorID, ErrFollowingError);
    F.R.Follow := TRUE;
    F.JogEx := FALSE;
    F(DoRelease := TRUE);
    ASSERT_TRUE(F.ResetOk);
    ASSERT_FALSE(F.G.Homed OR F.G.Ready, 'still not homed after the reset');
    F(DoReady := TRUE);
    ASSERT_TRUE(F.ReadyOk, 'a new reference search');
    ASSERT_TRUE(F.G.Homed);
    (* a limit switch outside the reference search *)
    F(N := 10);
    F.R.Theta[2] := 1.7;
    F(N := 1);
    ASSERT_TRUE(F.G.State = GroupStandby, 'seen in the next exchange');
    F(N := 1);
    ASSERT_EQ(F.G.ErrorID, ErrLimitSwitch);
    ASSERT_EQ(F.G.ErrorAxis, 2);
    ASSERT_TRUE(F.EStopReaction);
    F.R.Theta[2] := 0.3;
    F(DoRelease := TRUE);
    ASSERT_TRUE(F.ResetOk);
    (* a NaN gain: the cascade refuses, nothing non-finite reaches 0x6071 *)
    F(N := 10);
    F.G.Config.Gains.VelKp := Zero / Zero;
    F(N := 1);
    ASSERT_EQ(F.G.ErrorID, ErrControllerFault);
    ASSERT_EQ(F.K.Out1.TargetTorque, 0);
    ASSERT_EQ(F.K.Out2.TargetTorque, 0);
    ASSERT_EQ(F.K.Out3.TargetTorque, 0);
    ASSERT_EQ(F.G.Torque[1], 0.0);
END_TEST

TEST 'a count that stands while the setpoint runs (a dead encoder): ErrEncoderImplausible within FrozenTravelMax, long before the following error; Homed cleared'
    VAR J : INT; X0 : LREAL; END_VAR
    F(DoReady := TRUE);
    ASSERT_TRUE(F.ReadyOk);
    X0 := F.G.CmdPos.X;
    F.R.Follow := FALSE;
    F.JogMode := JogCartesian;
    F.JogAxis := 1;
    F.JogVel := 0.2;
    F.JogEx := TRUE;
    FOR J := 1 TO 1000 DO
        F(N := 1);
        IF F.G.State = GroupErrorStop THEN EXIT; END_IF;
    END_FOR;
    ASSERT_EQ(F.G.ErrorID, ErrEncoderImplausible);
    ASSERT_TRUE(F.EStopReaction, 'quick stop and torque 0 in the cycle that sees it');
    ASSERT_LT(ABS(F.G.CmdPos.X - X0), 0.005, 'the setpoint ran less than 5 mm (the following error allows 20 mm)');
    ASSERT_FALSE(F.G.Homed, 'the reference is not trusted any more');
    F.R.Follow := TRUE;
    F.JogEx := FALSE;
    F(DoRelease := TRUE);
    ASSERT_TRUE(F.ResetOk);
    ASSERT_FALSE(F.G.Homed);
END_TEST

TEST 'a count step beyond the motor speed (lost pulses, a glitch): ErrEncoderImplausible in the next exchange, Homed cleared; a step the motor can make is motion'
    VAR J : INT; END_VAR
    F(DoReady := TRUE);
    ASSERT_TRUE(F.ReadyOk);
    (* 40 mrad in 1 ms is 40 rad/s: below 1.2 x 39.27 rad/s (6000 r/min / 16), possible *)
    F.R.Theta[1] := F.R.Theta[1] + 0.040;
    F(N := 3);
    ASSERT_TRUE(F.G.State = GroupStandby, 'a step the motor can make');
    ASSERT_TRUE(F.G.Homed);
    F(N := 200);
    (* 50 mrad in one cycle is 50 rad/s: no motor of this robot turns that fast *)
    F.R.Theta[2] := F.R.Theta[2] - 0.050;
    FOR J := 1 TO 3 DO
        F(N := 1);
        IF F.G.State = GroupErrorStop THEN EXIT; END_IF;
    END_FOR;
    ASSERT_LE(J, 2, 'seen in the next exchange');
    ASSERT_EQ(F.G.ErrorID, ErrEncoderImplausible);
    ASSERT_EQ(F.G.ErrorAxis, 2);
    ASSERT_TRUE(F.EStopReaction);
    ASSERT_FALSE(F.G.Homed);
END_TEST
