(* ===========================================================================
   FakeCia402.st - test support for tests/plc: a scripted CiA 402 drive and an
   ideal three-axis "robot" written in ST, so that the PLC blocks can be
   tested through their inputs and outputs without a plant model.

   FB_FakeCia402Drive: the standard device state machine driven by the
   controlword (commands decoded from bits 0..3 and the 0 -> 1 edge of bit
   7), statusword patterns with extra bits set (remote, voltage enabled) so
   that the masks are exercised, modes of operation display following 0x6060,
   InitCycles in Not ready to switch on after power-on, quick stop option 2
   (QuickStopCycles in Quick stop active, then Switch on disabled) or 6
   (stays), fault injection (Fault reaction active for one cycle, then
   Fault; a persistent fault cannot be reset), and an encoder / switch /
   index model of the joint angle Theta set by the test: counts =
   CountOffset + ROUND(Theta / k), k = 2*pi/(16*131072); negative switch for
   Theta <= NegSwitch, positive for Theta >= PosSwitch; index marks at
   IndexAngle + n*2*pi/16, index signal high for 2048 counts above a mark;
   touch probe 1 (0x60B8 bit 0 enable, bit 4 positive edge) stores the count
   of the first mark crossed upwards.  Stuck = TRUE ignores every command.
   AppliedTorque is the target torque the power stage would apply (per mille,
   0 outside Operation enabled / CST).
   =========================================================================== *)
FUNCTION_BLOCK FB_FakeCia402Drive
VAR_INPUT
    Rx              : ST_Cia402Out;   (* RxPDO from the PLC *)
    Theta           : LREAL;          (* true joint angle, rad *)
    InjectFault     : BOOL;           (* rising edge: drive fault *)
    Persistent      : BOOL;           (* the injected fault cannot be reset while TRUE *)
    Stuck           : BOOL;           (* ignore every command *)
    QuickStopOption : INT := 2;       (* 2: QSA then SOD, 6: stay in QSA *)
    QuickStopCycles : INT := 3;       (* cycles of braking (option 2) *)
    InitCycles      : INT := 2;       (* cycles in Not ready after power-on *)
    CountOffset     : DINT := 1000000; (* count at Theta = 0 *)
    IndexAngle      : LREAL := -0.45; (* an index mark, rad *)
    NegSwitch       : LREAL := -0.65; (* rad *)
    PosSwitch       : LREAL := 1.65;  (* rad *)
    ErrorCode       : WORD := WORD#16#2310;  (* 0x603F of an injected fault *)
    CycleTime       : LREAL := 0.001; (* s *)
END_VAR
VAR_OUTPUT
    Tx            : ST_Cia402In;    (* TxPDO to the PLC *)
    State         : E_Cia402State;  (* true drive state *)
    AppliedTorque : INT;            (* torque of the power stage, per mille *)
    Transitions   : INT;            (* state changes so far *)
    ResetEdges    : INT;            (* fault reset edges seen *)
END_VAR
VAR
    Cycles     : INT;
    PrevCw     : WORD;
    FaultTrig  : R_TRIG;
    QsCount    : INT;
    FaultLatched : BOOL;
    Mode       : SINT;
    K          : LREAL;
    PrevTheta  : LREAL;
    PrevCounts : DINT;
    Started    : BOOL;
    NewState   : E_Cia402State;
    Cw         : WORD;
    Edge7      : BOOL;
    Pitch      : LREAL;
    U, UPrev   : LREAL;
    NMark      : DINT;
    NPrev      : DINT;
    MarkTheta  : LREAL;
    TpStatus   : WORD;
    TpValue    : DINT;
    Counts     : DINT;
    Sw         : WORD;
END_VAR
VAR CONSTANT
    TwoPi : LREAL := 6.28318530717958647692;
END_VAR

K := TwoPi / (16.0 * 131072.0);
Pitch := TwoPi / 16.0;
IF NOT Started THEN
    Started := TRUE;
    State := Cia402NotReady;
    PrevTheta := Theta;
    PrevCounts := CountOffset + LREAL_TO_DINT(Theta / K);
END_IF;
FaultTrig(CLK := InjectFault);
IF FaultTrig.Q THEN
    FaultLatched := TRUE;
END_IF;
Cw := Rx.Controlword;
Edge7 := ((Cw AND WORD#16#0080) <> WORD#0) AND ((PrevCw AND WORD#16#0080) = WORD#0);
PrevCw := Cw;
IF Edge7 THEN
    ResetEdges := ResetEdges + 1;
END_IF;
IF Rx.ModesOfOperation = SINT#10 THEN
    Mode := SINT#10;
END_IF;

NewState := State;
IF NOT Stuck THEN
    Cycles := Cycles + 1;
    IF FaultLatched AND (State <> Cia402Fault) AND (State <> Cia402FaultReactionActive) THEN
        NewState := Cia402FaultReactionActive;
    ELSE
        CASE State OF
            Cia402NotReady:
                IF Cycles > InitCycles THEN
                    NewState := Cia402SwitchOnDisabled;
                END_IF;
            Cia402SwitchOnDisabled:
                IF (Cw AND WORD#16#0087) = WORD#16#0006 THEN
                    NewState := Cia402ReadyToSwitchOn;     (* 2 shutdown *)
                END_IF;
            Cia402ReadyToSwitchOn:
                IF (Cw AND WORD#16#0082) = WORD#0 OR (Cw AND WORD#16#0086) = WORD#16#0002 THEN
                    NewState := Cia402SwitchOnDisabled;    (* 7 *)
                ELSIF (Cw AND WORD#16#008F) = WORD#16#0007 THEN
                    NewState := Cia402SwitchedOn;          (* 3 switch on *)
                END_IF;
            Cia402SwitchedOn:
                IF (Cw AND WORD#16#0082) = WORD#0 OR (Cw AND WORD#16#0086) = WORD#16#0002 THEN
                    NewState := Cia402SwitchOnDisabled;    (* 10 *)
                ELSIF (Cw AND WORD#16#0087) = WORD#16#0006 THEN
                    NewState := Cia402ReadyToSwitchOn;     (* 6 *)
                ELSIF (Cw AND WORD#16#008F) = WORD#16#000F THEN
                    NewState := Cia402OperationEnabled;    (* 4 enable operation *)
                END_IF;
            Cia402OperationEnabled:
                IF (Cw AND WORD#16#0082) = WORD#0 THEN
                    NewState := Cia402SwitchOnDisabled;    (* 9 *)
                ELSIF (Cw AND WORD#16#0086) = WORD#16#0002 THEN
                    NewState := Cia402QuickStopActive;     (* 11 *)
                    QsCount := 0;
                ELSIF (Cw AND WORD#16#0087) = WORD#16#0006 THEN
                    NewState := Cia402ReadyToSwitchOn;     (* 8 *)
                ELSIF (Cw AND WORD#16#008F) = WORD#16#0007 THEN
                    NewState := Cia402SwitchedOn;          (* 5 *)
                END_IF;
            Cia402QuickStopActive:
                QsCount := QsCount + 1;
                IF (Cw AND WORD#16#0082) = WORD#0 THEN
                    NewState := Cia402SwitchOnDisabled;    (* 12 disable voltage *)
                ELSIF (QuickStopOption = 2) AND (QsCount >= QuickStopCycles) THEN
                    NewState := Cia402SwitchOnDisabled;    (* 12 stop finished *)
                ELSIF (QuickStopOption = 6) AND ((Cw AND WORD#16#008F) = WORD#16#000F) THEN
                    NewState := Cia402OperationEnabled;    (* 16 *)
                END_IF;
            Cia402FaultReactionActive:
                NewState := Cia402Fault;                   (* 14 *)
            Cia402Fault:
                IF Edge7 AND NOT Persistent THEN
                    NewState := Cia402SwitchOnDisabled;    (* 15 *)
                    FaultLatched := FALSE;
                END_IF;
        END_CASE;
    END_IF;
END_IF;
IF NewState <> State THEN
    Transitions := Transitions + 1;
END_IF;
State := NewState;

(* encoder, switches, index, touch probe *)
Counts := CountOffset + LREAL_TO_DINT(Theta / K);
U := (Theta - IndexAngle) / Pitch;
NMark := LREAL_TO_DINT(U);
IF DINT_TO_LREAL(NMark) > U THEN
    NMark := NMark - 1;
END_IF;
UPrev := (PrevTheta - IndexAngle) / Pitch;
NPrev := LREAL_TO_DINT(UPrev);
IF DINT_TO_LREAL(NPrev) > UPrev THEN
    NPrev := NPrev - 1;
END_IF;
MarkTheta := IndexAngle + DINT_TO_LREAL(NMark) * Pitch;
IF (Rx.TouchProbeFunction AND WORD#16#0001) = WORD#0 THEN
    TpStatus := WORD#0;
ELSE
    TpStatus := TpStatus OR WORD#16#0001;
    IF ((Rx.TouchProbeFunction AND WORD#16#0010) <> WORD#0) AND (NMark > NPrev)
       AND ((TpStatus AND WORD#16#0002) = WORD#0) THEN
        TpValue := CountOffset + LREAL_TO_DINT(MarkTheta / K);
        TpStatus := TpStatus OR WORD#16#0002;
    END_IF;
END_IF;

CASE State OF
    Cia402NotReady:           Sw := WORD#16#0000;
    Cia402SwitchOnDisabled:   Sw := WORD#16#0250;
    Cia402ReadyToSwitchOn:    Sw := WORD#16#0231;
    Cia402SwitchedOn:         Sw := WORD#16#0233;
    Cia402OperationEnabled:   Sw := WORD#16#1237;
    Cia402QuickStopActive:    Sw := WORD#16#0217;
    Cia402FaultReactionActive: Sw := WORD#16#021F;
    Cia402Fault:              Sw := WORD#16#0218;
END_CASE;
Tx.Statusword := Sw;
Tx.ModesDisplay := Mode;
Tx.PositionActual := Counts;
Tx.VelocityActual := LREAL_TO_DINT(DINT_TO_LREAL(Counts - PrevCounts) / CycleTime);
Tx.TorqueActual := AppliedTorque;
IF (State = Cia402Fault) OR (State = Cia402FaultReactionActive) THEN
    Tx.ErrorCode := ErrorCode;
ELSE
    Tx.ErrorCode := WORD#0;
END_IF;
Tx.DigitalInputs := DWORD#0;
IF Theta <= NegSwitch THEN
    Tx.DigitalInputs := Tx.DigitalInputs OR DWORD#16#00000001;
END_IF;
IF Theta >= PosSwitch THEN
    Tx.DigitalInputs := Tx.DigitalInputs OR DWORD#16#00000002;
END_IF;
IF (Theta - MarkTheta) < 2048.0 * K THEN
    Tx.DigitalInputs := Tx.DigitalInputs OR DWORD#16#00000004;
END_IF;
Tx.TouchProbeStatus := TpStatus;
Tx.TouchProbePos := TpValue;
IF (State = Cia402OperationEnabled) AND (Mode = SINT#10) THEN
    AppliedTorque := Rx.TargetTorque;
ELSE
    AppliedTorque := 0;
END_IF;
PrevTheta := Theta;
PrevCounts := Counts;
END_FUNCTION_BLOCK

(* ===========================================================================
   FB_FakeRobot - three fake drives and an ideal mechanism: while a drive
   is in Operation enabled with CST its joint follows the PLC's
   commanded joint angle exactly, one cycle late (Theta += CmdQ - Q: the
   difference of the PLC's own readings, so the PLC's encoder reference does
   not matter); without torque the joint stays where it is (no gravity).
   Call it once per cycle after the PLC: Rx1..3 are the PLC's RxPDOs, CmdQ
   and Q the kernel's commanded and measured joint angles.
   =========================================================================== *)
FUNCTION_BLOCK FB_FakeRobot
VAR_INPUT
    Rx1, Rx2, Rx3 : ST_Cia402Out;  (* RxPDOs *)
    CmdQ          : T_Joint3;      (* commanded joint angles (PLC frame), rad *)
    Q             : T_Joint3;      (* measured joint angles (PLC frame), rad *)
    Follow        : BOOL := TRUE;  (* joints follow the command, - *)
END_VAR
VAR_OUTPUT
    Tx1, Tx2, Tx3 : ST_Cia402In;   (* TxPDOs *)
END_VAR
VAR
    D1 : FB_FakeCia402Drive;  (* drive 1 (white-box access from the tests) *)
    D2 : FB_FakeCia402Drive;  (* drive 2 *)
    D3 : FB_FakeCia402Drive;  (* drive 3 *)
    Theta      : T_Joint3;            (* true joint angles, rad *)
END_VAR
IF Follow THEN
    IF (D1.State = Cia402OperationEnabled) AND (D1.Tx.ModesDisplay = SINT#10) THEN
        Theta[1] := Theta[1] + (CmdQ[1] - Q[1]);
    END_IF;
    IF (D2.State = Cia402OperationEnabled) AND (D2.Tx.ModesDisplay = SINT#10) THEN
        Theta[2] := Theta[2] + (CmdQ[2] - Q[2]);
    END_IF;
    IF (D3.State = Cia402OperationEnabled) AND (D3.Tx.ModesDisplay = SINT#10) THEN
        Theta[3] := Theta[3] + (CmdQ[3] - Q[3]);
    END_IF;
END_IF;
D1(Rx := Rx1, Theta := Theta[1]);
D2(Rx := Rx2, Theta := Theta[2], CountOffset := -2000000);
D3(Rx := Rx3, Theta := Theta[3], CountOffset := 2147400000);   (* the counter wraps above 0.25 rad *)
Tx1 := D1.Tx;
Tx2 := D2.Tx;
Tx3 := D3.Tx;
END_FUNCTION_BLOCK
