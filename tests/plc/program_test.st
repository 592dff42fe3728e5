(* tests/plc: the programs of the CONFIGURATION C_DeltaPlc as the runtime
   runs them: PRG_Motion every 1 ms, PRG_Planning every 10 ms, the I/O image
   in the located globals (here filled by a fake fieldbus from the scripted
   drives of FakeCia402.st), the host exchange in G_HostCmd / G_HostStatus,
   the plan handshake G_PlanRequest / G_PlanResult with the real
   FB_TimeOptimalPickPlace. *)

(* the fieldbus: RxPDOs from the output globals to the fake drives, TxPDOs
   back into the input globals *)
FUNCTION_BLOCK FB_FakeBus
VAR_INPUT
    CmdQ : T_Joint3;  (* commanded joints of PRG_Motion's group, rad *)
    Q    : T_Joint3;  (* measured joints, rad *)
END_VAR
VAR_EXTERNAL
    G_Drive1Statusword : WORD;   G_Drive1ModesDisplay : SINT;  G_Drive1Position : DINT;
    G_Drive1Velocity : DINT;     G_Drive1TorqueActual : INT;   G_Drive1ErrorCode : WORD;
    G_Drive1DigitalInputs : DWORD;  G_Drive1ProbeStatus : WORD;  G_Drive1ProbePosition : DINT;
    G_Drive2Statusword : WORD;   G_Drive2ModesDisplay : SINT;  G_Drive2Position : DINT;
    G_Drive2Velocity : DINT;     G_Drive2TorqueActual : INT;   G_Drive2ErrorCode : WORD;
    G_Drive2DigitalInputs : DWORD;  G_Drive2ProbeStatus : WORD;  G_Drive2ProbePosition : DINT;
    G_Drive3Statusword : WORD;   G_Drive3ModesDisplay : SINT;  G_Drive3Position : DINT;
    G_Drive3Velocity : DINT;     G_Drive3TorqueActual : INT;   G_Drive3ErrorCode : WORD;
    G_Drive3DigitalInputs : DWORD;  G_Drive3ProbeStatus : WORD;  G_Drive3ProbePosition : DINT;
    G_Drive1Controlword : WORD;  G_Drive1Modes : SINT;  G_Drive1TargetTorque : INT;  G_Drive1ProbeFunction : WORD;
    G_Drive2Controlword : WORD;  G_Drive2Modes : SINT;  G_Drive2TargetTorque : INT;  G_Drive2ProbeFunction : WORD;
    G_Drive3Controlword : WORD;  G_Drive3Modes : SINT;  G_Drive3TargetTorque : INT;  G_Drive3ProbeFunction : WORD;
END_VAR
VAR
    Robot : FB_FakeRobot;
    Rx1, Rx2, Rx3 : ST_Cia402Out;
END_VAR
Rx1.Controlword := G_Drive1Controlword;  Rx1.ModesOfOperation := G_Drive1Modes;
Rx1.TargetTorque := G_Drive1TargetTorque;  Rx1.TouchProbeFunction := G_Drive1ProbeFunction;
Rx2.Controlword := G_Drive2Controlword;  Rx2.ModesOfOperation := G_Drive2Modes;
Rx2.TargetTorque := G_Drive2TargetTorque;  Rx2.TouchProbeFunction := G_Drive2ProbeFunction;
Rx3.Controlword := G_Drive3Controlword;  Rx3.ModesOfOperation := G_Drive3Modes;
Rx3.TargetTorque := G_Drive3TargetTorque;  Rx3.TouchProbeFunction := G_Drive3ProbeFunction;
Robot(Rx1 := Rx1, Rx2 := Rx2, Rx3 := Rx3, CmdQ := CmdQ, Q := Q);
G_Drive1Statusword := Robot.Tx1.Statusword;  G_Drive1ModesDisplay := Robot.Tx1.ModesDisplay;
G_Drive1Position := Robot.Tx1.PositionActual;  G_Drive1Velocity := Robot.Tx1.VelocityActual;
G_Drive1TorqueActual := Robot.Tx1.TorqueActual;  G_Drive1ErrorCode := Robot.Tx1.ErrorCode;
G_Drive1DigitalInputs := Robot.Tx1.DigitalInputs;  G_Drive1ProbeStatus := Robot.Tx1.TouchProbeStatus;
G_Drive1ProbePosition := Robot.Tx1.TouchProbePos;
G_Drive2Statusword := Robot.Tx2.Statusword;  G_Drive2ModesDisplay := Robot.Tx2.ModesDisplay;
G_Drive2Position := Robot.Tx2.PositionActual;  G_Drive2Velocity := Robot.Tx2.VelocityActual;
G_Drive2TorqueActual := Robot.Tx2.TorqueActual;  G_Drive2ErrorCode := Robot.Tx2.ErrorCode;
G_Drive2DigitalInputs := Robot.Tx2.DigitalInputs;  G_Drive2ProbeStatus := Robot.Tx2.TouchProbeStatus;
G_Drive2ProbePosition := Robot.Tx2.TouchProbePos;
G_Drive3Statusword := Robot.Tx3.Statusword;  G_Drive3ModesDisplay := Robot.Tx3.ModesDisplay;
G_Drive3Position := Robot.Tx3.PositionActual;  G_Drive3Velocity := Robot.Tx3.VelocityActual;
G_Drive3TorqueActual := Robot.Tx3.TorqueActual;  G_Drive3ErrorCode := Robot.Tx3.ErrorCode;
G_Drive3DigitalInputs := Robot.Tx3.DigitalInputs;  G_Drive3ProbeStatus := Robot.Tx3.TouchProbeStatus;
G_Drive3ProbePosition := Robot.Tx3.TouchProbePos;
END_FUNCTION_BLOCK

SETUP
    VAR Motion : PRG_Motion; Planning : PRG_Planning; Bus : FB_FakeBus;
        NoCmd : ST_HostCommand; NoReq : ST_PlanRequest; NoRes : ST_PlanResult; J : INT; END_VAR
    (* the globals outlive a test: back to their power-on values *)
    G_HostCmd := NoCmd;
    G_PlanRequest := NoReq;
    G_PlanResult := NoRes;
    G_ConfigSet := FALSE;
    G_EStopOk := TRUE;
    G_HostAlive := FALSE;
    G_Drive1Statusword := WORD#0;  G_Drive2Statusword := WORD#0;  G_Drive3Statusword := WORD#0;
    G_Drive1Controlword := WORD#0;  G_Drive2Controlword := WORD#0;  G_Drive3Controlword := WORD#0;
    G_Drive1TargetTorque := 0;  G_Drive2TargetTorque := 0;  G_Drive3TargetTorque := 0;
    Bus.Robot.Theta[1] := -0.55;
    Bus.Robot.Theta[2] := -0.55;
    Bus.Robot.Theta[3] := -0.55;
END_SETUP

TEST 'first cycle: the configuration is set, the outputs are the safe all-zero image'
    Motion();
    ASSERT_TRUE(G_ConfigSet);
    ASSERT_NEAR(G_Config.Geo.ActiveArm, 0.347, 1.0E-15);
    ASSERT_NEAR(Motion.Group.Config.Origin.Z, 0.7, 1.0E-15);
    ASSERT_TRUE(G_HostStatus.State = GroupDisabled);
    ASSERT_EQ(G_Drive1Controlword, WORD#0);
    ASSERT_EQ(G_Drive2TargetTorque, 0);
    ASSERT_EQ(G_Drive3Modes, SINT#10);
    ASSERT_EQ(G_HostStatus.MotionCycles, 1);
END_TEST

TEST 'host: power and homing through G_HostCmd, e-stop through %IX96.0 stops the torque in the same cycle'
    (* the fake joints follow the command, not the torque: no standing-count torque check *)
    G_Config := F_GroupConfigThesis(0.001);
    G_Config.StillTorqueMax := 1.0E3;
    G_ConfigSet := TRUE;
    G_HostCmd.Power := TRUE;
    FOR J := 1 TO 30 DO
        Motion();
        Bus(CmdQ := Motion.Group.CmdQ, Q := Motion.Group.Q);
    END_FOR;
    ASSERT_TRUE(G_HostStatus.PowerOn);
    ASSERT_TRUE(G_HostStatus.DriveState2 = Cia402OperationEnabled);
    ASSERT_EQ(G_Drive1Controlword, WORD#16#000F);
    G_HostCmd.Home := TRUE;
    FOR J := 1 TO 20000 DO
        Motion();
        Bus(CmdQ := Motion.Group.CmdQ, Q := Motion.Group.Q);
        IF G_HostStatus.Ready THEN EXIT; END_IF;
    END_FOR;
    ASSERT_TRUE(G_HostStatus.Ready);
    ASSERT_TRUE(G_HostStatus.Phase = PhaseReady);
    ASSERT_NEAR(G_HostStatus.Pos.Z, 0.7, 1.0E-4);
    G_HostCmd.Home := FALSE;
    Motion();
    Bus(CmdQ := Motion.Group.CmdQ, Q := Motion.Group.Q);
    G_EStopOk := FALSE;
    Motion();
    ASSERT_EQ(G_Drive1TargetTorque, 0);
    ASSERT_EQ(G_Drive2TargetTorque, 0);
    ASSERT_EQ(G_Drive3TargetTorque, 0);
    ASSERT_EQ(G_Drive1Controlword, WORD#16#0002);
    ASSERT_EQ(G_Drive3Controlword, WORD#16#0002);
    ASSERT_TRUE(G_HostStatus.State = GroupErrorStop);
    ASSERT_TRUE(G_HostStatus.EStop);
    ASSERT_TRUE(G_HostStatus.ErrorID = ErrEStop);
    (* a reset while pressed is refused and reported *)
    G_HostCmd.Reset := TRUE;
    Motion();
    Motion();
    ASSERT_TRUE(G_HostStatus.CmdErrorID = ErrEStopActive);
END_TEST

TEST 'automatic cycle with the time-optimal plan from PRG_Planning (10 ms task)'
    VAR K : INT; Ticks : INT; END_VAR
    (* the fake joints follow the command, not the torque: no standing-count torque check *)
    G_Config := F_GroupConfigThesis(0.001);
    G_Config.StillTorqueMax := 1.0E3;
    G_ConfigSet := TRUE;
    G_HostCmd.Power := TRUE;
    G_HostCmd.Home := TRUE;
    Motion();
    ASSERT_TRUE(G_HostStatus.CmdErrorID = ErrNotPowered, 'homing before the drives are enabled is refused');
    G_HostCmd.Home := FALSE;
    FOR J := 1 TO 30 DO
        Motion();
        Bus(CmdQ := Motion.Group.CmdQ, Q := Motion.Group.Q);
    END_FOR;
    G_HostCmd.Home := TRUE;
    FOR J := 1 TO 20000 DO
        Motion();
        Bus(CmdQ := Motion.Group.CmdQ, Q := Motion.Group.Q);
        IF G_HostStatus.Ready THEN EXIT; END_IF;
    END_FOR;
    ASSERT_TRUE(G_HostStatus.Ready);
    G_HostCmd.Home := FALSE;
    G_HostCmd.P1 := F_Vec3(0.15, 0.0, 0.75);
    G_HostCmd.P2 := F_Vec3(-0.15, 0.0, 0.75);
    G_HostCmd.Height := 0.025;
    G_HostCmd.Dwell := 0.05;
    G_HostCmd.Cycles := 1;
    G_HostCmd.Auto := TRUE;
    Ticks := 0;
    FOR J := 1 TO 10000 DO
        Motion();
        Bus(CmdQ := Motion.Group.CmdQ, Q := Motion.Group.Q);
        IF (J MOD 10) = 0 THEN
            Planning();
        END_IF;
        IF G_HostStatus.Phase = PhasePlanning THEN
            Ticks := Ticks + 1;
        END_IF;
        IF Motion.MoveCmd.Done THEN EXIT; END_IF;
    END_FOR;
    ASSERT_TRUE(Motion.MoveCmd.Done, 'one round trip');
    ASSERT_EQ(G_PlanResult.Id, G_PlanRequest.Id, 'the plan answered the request');
    ASSERT_TRUE(G_PlanResult.Valid);
    ASSERT_GT(Ticks, 20, 'planning took several 10 ms cycles (bounded work per cycle)');
    ASSERT_GT(G_PlanResult.TGo, 0.1);
    ASSERT_LT(G_PlanResult.TGo, 0.6);
    ASSERT_GT(G_PlanResult.AfGo, 0.1);
    ASSERT_LT(G_PlanResult.AfGo, 0.9);
    ASSERT_GT(G_PlanResult.TBack, 0.1);
    ASSERT_NEAR(G_HostStatus.PlanT, G_PlanResult.TGo, 1.0E-15, 'the motion uses the plan');
    ASSERT_NEAR(G_HostStatus.PlanAf, G_PlanResult.AfGo, 1.0E-15);
    ASSERT_EQ(G_HostStatus.CyclesDone, 1);
    ASSERT_NEAR(G_HostStatus.CmdPos.X, 0.15, 1.0E-9);
END_TEST

TEST 'jog dead-man: once the host sends a heartbeat, a stale one stops the jog'
    VAR K : INT; Beat : UDINT; END_VAR
    (* the fake joints follow the command, not the torque: no standing-count torque check *)
    G_Config := F_GroupConfigThesis(0.001);
    G_Config.StillTorqueMax := 1.0E3;
    G_ConfigSet := TRUE;
    G_HostCmd.Power := TRUE;
    FOR J := 1 TO 30 DO
        Motion();
        Bus(CmdQ := Motion.Group.CmdQ, Q := Motion.Group.Q);
    END_FOR;
    G_HostCmd.JogMode := JogJoint;
    G_HostCmd.JogAxis := 1;
    G_HostCmd.JogVelocity := 0.1;
    G_HostCmd.Jog := TRUE;
    FOR J := 1 TO 500 DO
        IF J < 200 THEN
            G_HostCmd.Heartbeat := G_HostCmd.Heartbeat + 1;   (* the host is alive for 0.2 s *)
        END_IF;
        Motion();
        Bus(CmdQ := Motion.Group.CmdQ, Q := Motion.Group.Q);
        IF (J MOD 10) = 0 THEN
            Planning();
        END_IF;
    END_FOR;
    ASSERT_TRUE(G_HostStatus.State = GroupMoving, 'jogging within the heartbeat timeout');
    ASSERT_TRUE(G_HostAlive);
    FOR J := 1 TO 1200 DO
        Motion();
        Bus(CmdQ := Motion.Group.CmdQ, Q := Motion.Group.Q);
        IF (J MOD 10) = 0 THEN
            Planning();
        END_IF;
    END_FOR;
    ASSERT_FALSE(G_HostAlive);
    ASSERT_TRUE(G_HostStatus.State = GroupStandby, 'the jog ramped down and ended');
END_TEST
