(* ===========================================================================
   F_Cia402Measure - what the PLC reads from one drive's TxPDO, in joint
   units: the decoded state, the joint angle (F_JointAngle), the velocity
   (0x606C), the torque (0x6077, per mille of the rated torque), the digital
   inputs 0x60FD (bit 0 negative limit, bit 1 positive limit, bit 2 home /
   index) and touch probe 1.
   =========================================================================== *)
FUNCTION F_Cia402Measure : ST_AxisMeasure
VAR_INPUT
    In       : ST_Cia402In;     (* TxPDO of the drive *)
    Scaling  : ST_AxisScaling;  (* encoder, reducer and torque scaling *)
    RefCount : DINT;            (* encoder count of the joint reference, counts *)
    RefAngle : LREAL;           (* joint angle at RefCount, rad *)
END_VAR
VAR
    M : ST_AxisMeasure;
END_VAR
M.State := F_Cia402State(In.Statusword);
M.Fault := (M.State = Cia402Fault) OR (M.State = Cia402FaultReactionActive);
M.Enabled := (M.State = Cia402OperationEnabled) AND (In.ModesDisplay = SINT#10);
M.Counts := In.PositionActual;
M.Q := F_JointAngle(In.PositionActual, RefCount, RefAngle, Scaling);
M.Qd := DINT_TO_LREAL(In.VelocityActual) * F_JointPerCount(Scaling);
M.TorqueActual := INT_TO_LREAL(In.TorqueActual) * 0.001 * Scaling.RatedTorque;
M.NegLimit := (In.DigitalInputs AND DWORD#16#00000001) <> DWORD#0;
M.PosLimit := (In.DigitalInputs AND DWORD#16#00000002) <> DWORD#0;
M.Index := (In.DigitalInputs AND DWORD#16#00000004) <> DWORD#0;
M.ProbeStored := (In.TouchProbeStatus AND WORD#16#0002) <> WORD#0;
M.ProbeCount := In.TouchProbePos;
M.ErrorCode := In.ErrorCode;
F_Cia402Measure := M;
END_FUNCTION

(* ===========================================================================
   FB_Cia402Drive - one CiA 402 drive (IEC 61800-7-201) in cyclic synchronous
   torque mode (CST, modes of operation 10), called once per motion cycle.

   Controlword 0x6040 from the requests (standard device control commands):
     QuickStop            -> 16#0002 Quick stop (OE -> Quick stop active,
                             other states -> Switch on disabled), held
     Fault / Fault react. -> with FaultReset: 16#0000 for one cycle, then
                             16#0080 (the 0 -> 1 edge of bit 7) for
                             ResetPulseCycles - 1 cycles, repeated while the
                             drive stays in Fault; without FaultReset 16#0000
     NOT Enable           -> 16#0000 Disable voltage (torque off)
     Enable, by state:       Switch on disabled -> 16#0006 Shutdown,
                             Ready to switch on -> 16#0007 Switch on,
                             Switched on / Operation enabled -> 16#000F
                             Enable operation, Quick stop active -> 16#0000
                             (leave it, then the sequence again),
                             Not ready -> 16#0000 (wait)
   Modes of operation 0x6060 is always 10.  Target torque 0x6071 =
   F_TorqueToPermille(TorqueCmd) only while Enable, Enabled, no quick stop and no
   fault (TorqueAllowed), else 0.
   Enabled = Operation enabled AND modes of operation display = 10.
   Touch probe 1 (0x60B8) = 16#0015 (enable, trigger on the encoder zero
   impulse, store the positive edge, first event) while ArmProbe.
   Error ErrDriveEnableTimeout when Enable has not given Enabled within
   EnableTimeout (no quick stop, no fault); cleared when Enable falls.
   =========================================================================== *)
FUNCTION_BLOCK FB_Cia402Drive
VAR_INPUT
    Enable        : BOOL;            (* TRUE: bring the drive to Operation enabled; FALSE: disable voltage, - *)
    QuickStop     : BOOL;            (* TRUE: quick stop command (overrides Enable), - *)
    FaultReset    : BOOL;            (* TRUE: reset a drive fault (the bit 7 edge is made here), - *)
    ArmProbe      : BOOL;            (* TRUE: touch probe 1 armed on the encoder index, - *)
    TorqueCmd     : LREAL;           (* joint torque to apply, N*m *)
    In            : ST_Cia402In;     (* TxPDO of the drive *)
    Scaling       : ST_AxisScaling;  (* encoder, reducer and torque scaling *)
    RefCount      : DINT;            (* encoder count of the joint reference, counts *)
    RefAngle      : LREAL;           (* joint angle at RefCount, rad *)
    CycleTime     : LREAL := 0.001;  (* period of the calls, s *)
    EnableTimeout : LREAL := 1.0;    (* time allowed for the enable sequence, s *)
END_VAR
VAR_OUTPUT
    Out           : ST_Cia402Out;    (* RxPDO of the drive *)
    Meas          : ST_AxisMeasure;  (* F_Cia402Measure of In *)
    State         : E_Cia402State;   (* decoded drive state, - *)
    Enabled       : BOOL;            (* Operation enabled in CST: the torque is applied, - *)
    Fault         : BOOL;            (* Fault or Fault reaction active, - *)
    TorqueAllowed : BOOL;            (* Enabled, no quick stop, no fault: TargetTorque may be non-zero, - *)
    ProbeLatched  : BOOL;            (* touch probe 1 stored a positive edge while armed, - *)
    Error         : BOOL;            (* enable timeout, - *)
    ErrorID       : E_MotionError;   (* ErrDriveEnableTimeout or MotionOk, - *)
END_VAR
VAR
    ResetCount  : INT;    (* cycles of the fault reset pulse, - *)
    EnableTime  : LREAL;  (* time since the enable request without success, s *)
END_VAR
VAR CONSTANT
    ResetPulseCycles : INT := 10;  (* period of the fault reset pulse, cycles *)
END_VAR

Meas := F_Cia402Measure(In, Scaling, RefCount, RefAngle);
State := Meas.State;
Fault := Meas.Fault;
Enabled := Meas.Enabled;
ProbeLatched := ArmProbe AND Meas.ProbeStored;

(* controlword *)
IF Fault THEN
    IF FaultReset THEN
        IF ResetCount = 0 THEN
            Out.Controlword := WORD#16#0000;
        ELSE
            Out.Controlword := WORD#16#0080;
        END_IF;
        ResetCount := ResetCount + 1;
        IF ResetCount >= ResetPulseCycles THEN
            ResetCount := 0;
        END_IF;
    ELSE
        ResetCount := 0;
        Out.Controlword := WORD#16#0000;
    END_IF;
ELSE
    ResetCount := 0;
    IF QuickStop THEN
        Out.Controlword := WORD#16#0002;
    ELSIF NOT Enable THEN
        Out.Controlword := WORD#16#0000;
    ELSE
        CASE State OF
            Cia402SwitchOnDisabled:
                Out.Controlword := WORD#16#0006;
            Cia402ReadyToSwitchOn:
                Out.Controlword := WORD#16#0007;
            Cia402SwitchedOn, Cia402OperationEnabled:
                Out.Controlword := WORD#16#000F;
        ELSE
            Out.Controlword := WORD#16#0000;
        END_CASE;
    END_IF;
END_IF;
Out.ModesOfOperation := SINT#10;
IF ArmProbe THEN
    Out.TouchProbeFunction := WORD#16#0015;
ELSE
    Out.TouchProbeFunction := WORD#16#0000;
END_IF;

(* target torque: only in Operation enabled without a quick stop *)
TorqueAllowed := Enable AND Enabled AND NOT QuickStop AND NOT Fault;
IF TorqueAllowed THEN
    Out.TargetTorque := F_TorqueToPermille(TorqueCmd, Scaling);
ELSE
    Out.TargetTorque := 0;
END_IF;

(* enable supervision *)
IF Enable AND NOT QuickStop AND NOT Fault AND NOT Enabled THEN
    EnableTime := EnableTime + CycleTime;
ELSE
    EnableTime := 0.0;
END_IF;
IF NOT Enable THEN
    Error := FALSE;
    ErrorID := MotionOk;
ELSIF EnableTime > EnableTimeout THEN
    Error := TRUE;
    ErrorID := ErrDriveEnableTimeout;
END_IF;
END_FUNCTION_BLOCK
