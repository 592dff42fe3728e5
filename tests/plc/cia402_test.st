(* tests/plc: CiA 402 handling in ST (FB_Cia402Drive, F_Cia402State,
   F_Cia402Measure, F_TorqueToPermille, F_JointAngle) against the scripted
   fake drive of FakeCia402.st. *)

TEST 'F_Cia402State decodes every state with the 0x4F / 0x6F masks, extra bits ignored'
    ASSERT_TRUE(F_Cia402State(WORD#16#0000) = Cia402NotReady);
    ASSERT_TRUE(F_Cia402State(WORD#16#0040) = Cia402SwitchOnDisabled);
    ASSERT_TRUE(F_Cia402State(WORD#16#FE70) = Cia402SwitchOnDisabled, 'bit 5 and high bits do not matter');
    ASSERT_TRUE(F_Cia402State(WORD#16#0021) = Cia402ReadyToSwitchOn);
    ASSERT_TRUE(F_Cia402State(WORD#16#0231) = Cia402ReadyToSwitchOn);
    ASSERT_TRUE(F_Cia402State(WORD#16#0023) = Cia402SwitchedOn);
    ASSERT_TRUE(F_Cia402State(WORD#16#0027) = Cia402OperationEnabled);
    ASSERT_TRUE(F_Cia402State(WORD#16#1637) = Cia402OperationEnabled);
    ASSERT_TRUE(F_Cia402State(WORD#16#0007) = Cia402QuickStopActive);
    ASSERT_TRUE(F_Cia402State(WORD#16#000F) = Cia402FaultReactionActive);
    ASSERT_TRUE(F_Cia402State(WORD#16#002F) = Cia402FaultReactionActive);
    ASSERT_TRUE(F_Cia402State(WORD#16#0008) = Cia402Fault);
    ASSERT_TRUE(F_Cia402State(WORD#16#0228) = Cia402Fault);
    ASSERT_TRUE(F_Cia402State(WORD#16#0001) = Cia402NotReady, 'no valid pattern');
    ASSERT_TRUE(F_Cia402State(WORD#16#0063) = Cia402NotReady, 'bit 6 with switched on is not a state');
END_TEST

TEST 'F_TorqueToPermille scales, clamps, and gives 0 for NaN, infinity and bad scaling'
    VAR S : ST_AxisScaling; Zero : LREAL; Nan : LREAL; Inf : LREAL; END_VAR
    Zero := 0.0;
    Nan := Zero / Zero;
    Inf := 1.0 / Zero;
    ASSERT_EQ(F_TorqueToPermille(36.358, S), 1000);
    ASSERT_EQ(F_TorqueToPermille(-18.179, S), -500);
    ASSERT_EQ(F_TorqueToPermille(1.0, S), 28, '1 N*m = 27.5 per mille, rounded');
    ASSERT_EQ(F_TorqueToPermille(100.0, S), 1500, 'clamped to MaxPermille');
    ASSERT_EQ(F_TorqueToPermille(-100.0, S), -1500);
    ASSERT_EQ(F_TorqueToPermille(Nan, S), 0);
    ASSERT_EQ(F_TorqueToPermille(Inf, S), 0);
    ASSERT_EQ(F_TorqueToPermille(-Inf, S), 0);
    S.RatedTorque := 0.0;
    ASSERT_EQ(F_TorqueToPermille(10.0, S), 0, 'rated torque 0');
    S.RatedTorque := Nan;
    ASSERT_EQ(F_TorqueToPermille(10.0, S), 0, 'rated torque NaN');
    S.RatedTorque := 1.0;
    S.MaxPermille := 1.0E5;
    ASSERT_EQ(F_TorqueToPermille(1.0E3, S), 32767, 'INT range');
END_TEST

TEST 'F_JointAngle: 131072 counts per motor turn, 16:1, reference, wrap of the DINT counter'
    VAR S : ST_AxisScaling; Q : LREAL; END_VAR
    Q := F_JointAngle(DINT#131072 * 16, 0, 0.0, S);
    ASSERT_NEAR(Q, 6.283185307179586, 1.0E-12, 'one joint turn');
    Q := F_JointAngle(1000, 1000, -0.45, S);
    ASSERT_NEAR(Q, -0.45, 1.0E-15, 'at the reference');
    (* 2147483600 -> -2147483600 is +96 counts across the wrap *)
    Q := F_JointAngle(DINT#-2147483600, DINT#2147483600, 0.0, S);
    ASSERT_NEAR(Q, 96.0 * 6.283185307179586 / 2097152.0, 1.0E-12);
    S.Direction := -1.0;
    Q := F_JointAngle(DINT#2097152, 0, 0.0, S);
    ASSERT_NEAR(Q, -6.283185307179586, 1.0E-12, 'direction');
END_TEST

TEST 'F_Cia402Measure reads switches, index, probe and units'
    VAR In : ST_Cia402In; S : ST_AxisScaling; M : ST_AxisMeasure; END_VAR
    In.Statusword := WORD#16#1237;
    In.ModesDisplay := SINT#10;
    In.PositionActual := 2097152;
    In.VelocityActual := -2097152;
    In.TorqueActual := -500;
    In.DigitalInputs := DWORD#16#00000005;
    In.TouchProbeStatus := WORD#16#0003;
    In.TouchProbePos := 77;
    M := F_Cia402Measure(In, S, 0, 0.0);
    ASSERT_TRUE(M.Enabled);
    ASSERT_FALSE(M.Fault);
    ASSERT_NEAR(M.Q, 6.283185307179586, 1.0E-12);
    ASSERT_NEAR(M.Qd, -6.283185307179586, 1.0E-12);
    ASSERT_NEAR(M.TorqueActual, -18.179, 1.0E-12);
    ASSERT_TRUE(M.NegLimit);
    ASSERT_FALSE(M.PosLimit);
    ASSERT_TRUE(M.Index);
    ASSERT_TRUE(M.ProbeStored);
    ASSERT_EQ(M.ProbeCount, 77);
    In.ModesDisplay := SINT#8;
    M := F_Cia402Measure(In, S, 0, 0.0);
    ASSERT_FALSE(M.Enabled, 'Operation enabled in another mode than CST applies no torque of ours');
END_TEST

(* the PLC drive block and the fake drive, one exchange per cycle *)
FUNCTION_BLOCK FB_DriveLoop
VAR_INPUT
    Enable, QuickStop, FaultReset, ArmProbe : BOOL;
    Torque : LREAL;
END_VAR
VAR
    Plc  : FB_Cia402Drive;
    Fake : FB_FakeCia402Drive;
END_VAR
Plc(Enable := Enable, QuickStop := QuickStop, FaultReset := FaultReset, ArmProbe := ArmProbe,
    TorqueCmd := Torque, In := Fake.Tx);
Fake(Rx := Plc.Out);
END_FUNCTION_BLOCK

TEST 'enable sequence: shutdown -> switch on -> enable operation, torque only when enabled'
    VAR L : FB_DriveLoop; I : INT; Seen06, Seen07, Seen0F : BOOL; TorqueEarly : BOOL; END_VAR
    L.Torque := 10.0;
    L.Enable := FALSE;
    L();
    L();
    L();
    ASSERT_TRUE(L.Fake.State = Cia402SwitchOnDisabled, 'the drive finished its initialisation');
    ASSERT_EQ(L.Plc.Out.Controlword, WORD#16#0000, 'disabled: disable voltage');
    ASSERT_EQ(L.Plc.Out.TargetTorque, 0);
    L.Enable := TRUE;
    FOR I := 1 TO 10 DO
        L();
        IF L.Plc.Out.Controlword = WORD#16#0006 THEN Seen06 := TRUE; END_IF;
        IF L.Plc.Out.Controlword = WORD#16#0007 THEN
            Seen07 := TRUE;
            ASSERT_TRUE(Seen06, 'switch on after shutdown');
        END_IF;
        IF L.Plc.Out.Controlword = WORD#16#000F THEN
            Seen0F := TRUE;
            ASSERT_TRUE(Seen07, 'enable operation after switch on');
        END_IF;
        IF (L.Plc.Out.TargetTorque <> 0) AND NOT L.Plc.Enabled THEN TorqueEarly := TRUE; END_IF;
    END_FOR;
    ASSERT_TRUE(Seen06 AND Seen07 AND Seen0F);
    ASSERT_FALSE(TorqueEarly, 'no torque before Operation enabled');
    ASSERT_TRUE(L.Fake.State = Cia402OperationEnabled);
    ASSERT_TRUE(L.Plc.Enabled);
    ASSERT_EQ(L.Plc.Out.ModesOfOperation, SINT#10);
    ASSERT_EQ(L.Plc.Out.TargetTorque, 275, '10 N*m of 36.358 N*m');
    ASSERT_EQ(L.Fake.AppliedTorque, 275);
    ASSERT_FALSE(L.Plc.Error);
    (* disable *)
    L.Enable := FALSE;
    L();
    ASSERT_EQ(L.Plc.Out.Controlword, WORD#16#0000);
    ASSERT_EQ(L.Plc.Out.TargetTorque, 0, 'torque removed in the cycle Enable falls');
    L();
    ASSERT_TRUE(L.Fake.State = Cia402SwitchOnDisabled);
END_TEST

TEST 'enable waits while the drive is not ready to switch on'
    VAR L : FB_DriveLoop; I : INT; END_VAR
    L.Fake.InitCycles := 20;
    L.Enable := TRUE;
    FOR I := 1 TO 15 DO
        L();
        ASSERT_EQ(L.Plc.Out.Controlword, WORD#16#0000, 'nothing to command in Not ready');
        ASSERT_FALSE(L.Plc.Enabled);
    END_FOR;
    FOR I := 1 TO 12 DO
        L();
    END_FOR;
    ASSERT_TRUE(L.Plc.Enabled);
END_TEST

TEST 'quick stop: 0x0002 at once, no torque in the same cycle; option 2 ends in Switch on disabled'
    VAR L : FB_DriveLoop; I : INT; END_VAR
    L.Enable := TRUE;
    L.Torque := -5.0;
    FOR I := 1 TO 10 DO L(); END_FOR;
    ASSERT_TRUE(L.Plc.Enabled);
    ASSERT_TRUE(L.Plc.Out.TargetTorque < 0);
    L.QuickStop := TRUE;
    L();
    ASSERT_EQ(L.Plc.Out.Controlword, WORD#16#0002);
    ASSERT_EQ(L.Plc.Out.TargetTorque, 0);
    ASSERT_FALSE(L.Plc.TorqueAllowed);
    ASSERT_TRUE(L.Fake.State = Cia402QuickStopActive);
    FOR I := 1 TO 5 DO L(); END_FOR;
    ASSERT_TRUE(L.Fake.State = Cia402SwitchOnDisabled);
    ASSERT_EQ(L.Plc.Out.Controlword, WORD#16#0002, 'quick stop held while requested');
    ASSERT_FALSE(L.Plc.Error, 'no enable timeout during a quick stop');
    (* release: the sequence runs again *)
    L.QuickStop := FALSE;
    FOR I := 1 TO 6 DO L(); END_FOR;
    ASSERT_TRUE(L.Plc.Enabled);
END_TEST

TEST 'quick stop option 6: released by disable voltage, then enabled again'
    VAR L : FB_DriveLoop; I : INT; END_VAR
    L.Fake.QuickStopOption := 6;
    L.Enable := TRUE;
    FOR I := 1 TO 10 DO L(); END_FOR;
    L.QuickStop := TRUE;
    FOR I := 1 TO 10 DO L(); END_FOR;
    ASSERT_TRUE(L.Fake.State = Cia402QuickStopActive, 'option 6 holds');
    L.QuickStop := FALSE;
    L();
    ASSERT_EQ(L.Plc.Out.Controlword, WORD#16#0000, 'leave Quick stop active with disable voltage');
    FOR I := 1 TO 6 DO L(); END_FOR;
    ASSERT_TRUE(L.Plc.Enabled);
END_TEST

TEST 'fault: no torque, fault reset makes the 0 -> 1 edge of bit 7, then the drive is enabled again'
    VAR L : FB_DriveLoop; I : INT; Low, High : BOOL; END_VAR
    L.Enable := TRUE;
    L.Torque := 3.0;
    FOR I := 1 TO 10 DO L(); END_FOR;
    ASSERT_TRUE(L.Plc.Enabled);
    L.Fake.InjectFault := TRUE;
    L();
    L();
    L();
    ASSERT_TRUE(L.Fake.State = Cia402Fault);
    ASSERT_TRUE(L.Plc.Fault);
    ASSERT_FALSE(L.Plc.Enabled);
    ASSERT_EQ(L.Plc.Out.TargetTorque, 0);
    ASSERT_EQ(L.Plc.Out.Controlword AND WORD#16#0080, WORD#0, 'no reset without FaultReset');
    FOR I := 1 TO 20 DO L(); END_FOR;
    ASSERT_TRUE(L.Fake.State = Cia402Fault, 'a fault stays until reset');
    ASSERT_EQ(L.Fake.ResetEdges, 0);
    L.Fake.InjectFault := FALSE;
    L.FaultReset := TRUE;
    FOR I := 1 TO 3 DO
        L();
        IF L.Plc.Out.Controlword = WORD#16#0000 THEN Low := TRUE; END_IF;
        IF L.Plc.Out.Controlword = WORD#16#0080 THEN
            High := TRUE;
            ASSERT_TRUE(Low, 'bit 7 low before it rises');
        END_IF;
    END_FOR;
    ASSERT_TRUE(Low AND High);
    ASSERT_EQ(L.Fake.ResetEdges, 1);
    ASSERT_FALSE(L.Plc.Fault);
    L.FaultReset := FALSE;
    FOR I := 1 TO 6 DO L(); END_FOR;
    ASSERT_TRUE(L.Plc.Enabled, 'enabled again after the reset');
    ASSERT_EQ(L.Plc.Out.TargetTorque, 83);
END_TEST

TEST 'a persistent fault: the reset edge is repeated every 10 cycles'
    VAR L : FB_DriveLoop; I : INT; END_VAR
    L.Enable := TRUE;
    FOR I := 1 TO 10 DO L(); END_FOR;
    L.Fake.Persistent := TRUE;
    L.Fake.InjectFault := TRUE;
    L();
    L();
    L.FaultReset := TRUE;
    FOR I := 1 TO 35 DO L(); END_FOR;
    ASSERT_TRUE(L.Plc.Fault);
    ASSERT_EQ(L.Fake.ResetEdges, 4, 'edges at cycles 2, 12, 22, 32');
    L.Fake.Persistent := FALSE;
    FOR I := 1 TO 10 DO L(); END_FOR;
    ASSERT_FALSE(L.Plc.Fault, 'reset once the cause is gone');
END_TEST

TEST 'enable timeout when the drive does not follow; cleared when Enable falls'
    VAR L : FB_DriveLoop; I : INT; END_VAR
    L();
    L();
    L();
    L.Fake.Stuck := TRUE;
    L.Enable := TRUE;
    FOR I := 1 TO 995 DO L(); END_FOR;
    ASSERT_FALSE(L.Plc.Error, 'within EnableTimeout = 1 s');
    FOR I := 1 TO 10 DO L(); END_FOR;
    ASSERT_TRUE(L.Plc.Error);
    ASSERT_TRUE(L.Plc.ErrorID = ErrDriveEnableTimeout);
    L.Enable := FALSE;
    L();
    ASSERT_FALSE(L.Plc.Error);
    ASSERT_TRUE(L.Plc.ErrorID = MotionOk);
END_TEST

TEST 'touch probe: function 0x0015 while armed, latch reported only while armed'
    VAR L : FB_DriveLoop; I : INT; END_VAR
    L.Enable := TRUE;
    FOR I := 1 TO 10 DO L(); END_FOR;
    ASSERT_EQ(L.Plc.Out.TouchProbeFunction, WORD#0);
    L.ArmProbe := TRUE;
    L();
    ASSERT_EQ(L.Plc.Out.TouchProbeFunction, WORD#16#0015);
    L.Fake.Theta := -0.46;
    L();
    L.Fake.Theta := -0.44;   (* crosses the mark at -0.45 upwards *)
    L();
    L();
    ASSERT_TRUE(L.Plc.ProbeLatched);
    ASSERT_EQ(L.Plc.Meas.ProbeCount, L.Fake.CountOffset + LREAL_TO_DINT(-0.45 / (6.283185307179586 / 2097152.0)));
    L.ArmProbe := FALSE;
    L();
    ASSERT_FALSE(L.Plc.ProbeLatched);
    L();
    ASSERT_EQ(L.Fake.Tx.TouchProbeStatus, WORD#0, 'disarmed: the drive clears the status');
END_TEST
