(* ===========================================================================
   PlcTypes.st - data types of the deltaplc PLC application (plc/).

   The application is the controller program of thesis ch. 4 (start-up state
   machine of fig. 4-6, DIGEST section 1) organised as a PLCopen axes group
   (PLCopen Motion Control Part 1 / Part 4 conventions) on three CiA 402
   drives in cyclic synchronous torque mode (IEC 61800-7-201).
   Units: SI (m, rad, s, N*m) unless a name says counts or per mille.
   The ordinal of an enumeration value (0, 1, 2 ... in declaration order, the
   default of CODESYS and matiec) is what the host sees; plc/README.md lists
   them.
   =========================================================================== *)

TYPE
    (* PLCopen group states (Part 4 state diagram) *)
    E_GroupState :
    (
        GroupDisabled,   (* drives not enabled, no torque *)
        GroupStandby,    (* enabled and holding, no command running *)
        GroupHoming,     (* FB_GroupHome running: reference search and move to the origin *)
        GroupMoving,     (* FB_MovePickPlace or FB_Jog running *)
        GroupStopping,   (* FB_GroupStop: controlled stop on the path, then held while Execute *)
        GroupErrorStop   (* e-stop or fault: drives quick-stopped, torque 0; FB_GroupReset leaves it *)
    );

    (* Phase of the start-up / operating state machine (fig. 4-6), finer than
       E_GroupState; shown to the host *)
    E_RobotPhase :
    (
        PhasePowerUp,       (* power on, state unknown: drives disabled *)
        PhaseEnabling,      (* CiA 402 sequence shutdown -> switch on -> enable operation *)
        PhaseJointHold,     (* every joint held by its single-axis PID (not at the origin) *)
        PhaseHomingSearch,  (* jog each arm towards its negative (lower) limit switch *)
        PhaseHomingIndex,   (* back off the switch to the encoder index, apply the offset *)
        PhaseToOrigin,      (* joint-space move to the robot origin [0, 0, 0.700] m *)
        PhaseReady,         (* computed torque at standstill: ready for manual / auto *)
        PhaseManual,        (* FB_Jog: jog a joint or the platform in x / y / z *)
        PhasePlanning,      (* FB_MovePickPlace: waiting for the time-optimal plan *)
        PhaseAuto,          (* FB_MovePickPlace: pick-and-place cycle with dwell *)
        PhaseStopping,      (* controlled stop on the path *)
        PhaseEStop,         (* e-stop: quick stop, torque off *)
        PhaseFault,         (* fault: quick stop, torque off, waiting for a reset *)
        PhaseResetting      (* FB_GroupReset: drive fault reset, re-enable *)
    );

    (* Controller driving the joints *)
    E_CtrlMode :
    (
        CtrlOff,            (* no torque *)
        CtrlJointPid,       (* FB_DeltaCascade3, joint space (start-up, homing) *)
        CtrlComputedTorque  (* FB_ComputedTorque, task space (after the origin) *)
    );

    (* CiA 402 drive states, decoded from the statusword 0x6041 *)
    E_Cia402State :
    (
        Cia402NotReady,             (* Not ready to switch on (also: no valid pattern) *)
        Cia402SwitchOnDisabled,     (* Switch on disabled *)
        Cia402ReadyToSwitchOn,      (* Ready to switch on *)
        Cia402SwitchedOn,           (* Switched on *)
        Cia402OperationEnabled,     (* Operation enabled *)
        Cia402QuickStopActive,      (* Quick stop active *)
        Cia402FaultReactionActive,  (* Fault reaction active *)
        Cia402Fault                 (* Fault *)
    );

    (* ErrorID of every block of the application (plc/README.md) *)
    E_MotionError :
    (
        MotionOk,                (* 0 no error *)
        ErrWrongState,           (* 1 command not allowed in the group's state *)
        ErrNotPowered,           (* 2 group disabled: FB_GroupPower first *)
        ErrGroupErrorStop,       (* 3 group in GroupErrorStop: FB_GroupReset first *)
        ErrGroupBusy,            (* 4 another command is running (homing / moving / stopping) *)
        ErrNotHomed,             (* 5 the joints are not referenced: FB_GroupHome first *)
        ErrNotReady,             (* 6 not under computed torque at a known pose: FB_GroupHome first *)
        ErrNotFinite,            (* 7 a command input is NaN, infinite or beyond 1.0E6 *)
        ErrTargetUnreachable,    (* 8 a target / path point outside the workspace (F_DeltaIk KinUnreachable) *)
        ErrOutsideWorkspace,     (* 9 a target / path point outside the configured box or joint range *)
        ErrNearSingular,         (* 10 a target / path point too close to a singular pose *)
        ErrHeightOutOfRange,     (* 11 pick-and-place lift outside [HeightMin, HeightMax] *)
        ErrPeriodOutOfRange,     (* 12 motion time not 0 and outside [MotionTimeMin, MotionTimeMax] *)
        ErrDwellOutOfRange,      (* 13 dwell outside [0, DwellMax] *)
        ErrPointsTooClose,       (* 14 pick and place points closer than PointDistMin *)
        ErrInvalidParameter,     (* 15 another parameter out of range (cycles, stop time, ...) *)
        ErrInvalidAxis,          (* 16 jog axis not 1..3 *)
        ErrVelocityOutOfRange,   (* 17 jog velocity 0 or above the jog limit *)
        ErrPlanFailed,           (* 18 the time-optimal planner failed (infeasible, ...) *)
        ErrPlanTimeout,          (* 19 no plan within PlanTimeout *)
        ErrPeriodTooShort,       (* 20 motion time below the time-optimal one (torque limit) *)
        ErrEStop,                (* 21 e-stop pressed *)
        ErrEStopActive,          (* 22 reset refused: the e-stop is still pressed *)
        ErrDriveFault,           (* 23 a drive reports Fault (0x6041 bit 3) *)
        ErrDriveEnableTimeout,   (* 24 a drive did not reach Operation enabled in time *)
        ErrDriveDisabled,        (* 25 a drive left Operation enabled unexpectedly *)
        ErrResetFailed,          (* 26 a drive fault could not be reset in time *)
        ErrLimitSwitch,          (* 27 a limit switch became active outside the reference search *)
        ErrFollowingError,       (* 28 tracking error above its limit *)
        ErrControllerFault,      (* 29 the controller block refused (E_CtrlError) *)
        ErrTorqueNotFinite,      (* 30 a non-finite torque reached the safety stage (0 was sent) *)
        ErrHomingFailed,         (* 31 limit switch or index not found within the search range *)
        ErrInvalidConfig,        (* 32 ST_GroupConfig unusable *)
        ErrEncoderImplausible    (* 33 a count step faster than the motor can turn, or no count while the setpoint travels *)
    );

    (* Command kinds of the group mailbox *)
    E_GroupCmd :
    (
        CmdNone,          (* no command *)
        CmdHome,          (* FB_GroupHome *)
        CmdStop,          (* FB_GroupStop *)
        CmdReset,         (* FB_GroupReset *)
        CmdMovePickPlace, (* FB_MovePickPlace *)
        CmdJog            (* FB_Jog *)
    );

    (* Motion stage of FB_DeltaGroup (what the joints are doing) *)
    E_GroupMotion :
    (
        MoIdle,    (* holding *)
        MoSearch,  (* homing: switch and index search *)
        MoOrigin,  (* move to the origin *)
        MoJog,     (* jog *)
        MoPlan,    (* waiting for the plan *)
        MoCycle    (* pick-and-place cycle *)
    );

    (* What FB_Jog moves *)
    E_JogMode :
    (
        JogJoint,     (* one joint, Axis 1..3, velocity in rad/s *)
        JogCartesian  (* the platform along x / y / z (Axis 1 / 2 / 3), velocity in m/s *)
    );

    (* CiA 402 TxPDO of one drive (inputs of the PLC) *)
    ST_Cia402In :
    STRUCT
        Statusword       : WORD;  (* 0x6041 statusword, - *)
        ModesDisplay     : SINT;  (* 0x6061 modes of operation display (10 = CST), - *)
        PositionActual   : DINT;  (* 0x6064 position actual value, counts (motor shaft) *)
        VelocityActual   : DINT;  (* 0x606C velocity actual value, counts/s *)
        TorqueActual     : INT;   (* 0x6077 torque actual value, per mille of rated torque *)
        ErrorCode        : WORD;  (* 0x603F error code, - *)
        DigitalInputs    : DWORD; (* 0x60FD: bit 0 negative limit, bit 1 positive limit, bit 2 home (index) *)
        TouchProbeStatus : WORD;  (* 0x60B9 touch probe status: bit 0 enabled, bit 1 positive edge stored *)
        TouchProbePos    : DINT;  (* 0x60BA touch probe 1 positive-edge position, counts *)
    END_STRUCT;

    (* CiA 402 RxPDO of one drive (outputs of the PLC); all zero = torque off *)
    ST_Cia402Out :
    STRUCT
        Controlword        : WORD;  (* 0x6040 controlword, - *)
        ModesOfOperation   : SINT;  (* 0x6060 modes of operation (10 = cyclic synchronous torque), - *)
        TargetTorque       : INT;   (* 0x6071 target torque, per mille of rated torque *)
        TouchProbeFunction : WORD;  (* 0x60B8 touch probe function, - *)
    END_STRUCT;

    (* What the PLC reads from one drive, in joint units (F_Cia402Measure) *)
    ST_AxisMeasure :
    STRUCT
        State        : E_Cia402State;  (* decoded drive state, - *)
        Enabled      : BOOL;           (* Operation enabled and modes of operation display = 10 (CST), - *)
        Fault        : BOOL;           (* Fault or Fault reaction active, - *)
        Q            : LREAL;          (* joint angle, rad *)
        Qd           : LREAL;          (* joint velocity from 0x606C, rad/s *)
        Counts       : DINT;           (* 0x6064, counts *)
        TorqueActual : LREAL;          (* 0x6077 in joint units, N*m *)
        NegLimit     : BOOL;           (* negative (lower) limit switch, 0x60FD bit 0, - *)
        PosLimit     : BOOL;           (* positive limit switch, 0x60FD bit 1, - *)
        Index        : BOOL;           (* home / index signal, 0x60FD bit 2, - *)
        ProbeStored  : BOOL;           (* 0x60B9 bit 1: touch probe 1 stored a positive edge, - *)
        ProbeCount   : DINT;           (* 0x60BA, counts *)
        ErrorCode    : WORD;           (* 0x603F, - *)
    END_STRUCT;

    (* Scaling of one drive (motor encoder, reducer, rated torque) *)
    ST_AxisScaling :
    STRUCT
        CountsPerRev : LREAL := 131072.0;  (* encoder counts per MOTOR revolution, counts *)
        GearRatio    : LREAL := 16.0;      (* reducer, motor turns per joint turn, - *)
        RatedTorque  : LREAL := 36.358;    (* rated torque at the JOINT (0x6076 x gear ratio), N*m *)
        MaxPermille  : LREAL := 1500.0;    (* largest target torque sent, per mille (1.5 x rated) *)
        Direction    : LREAL := 1.0;       (* +1 or -1: joint angle sign per count, - *)
    END_STRUCT;

    (* Command of the group mailbox (written by the PLCopen blocks) *)
    ST_GroupCommand :
    STRUCT
        Kind        : E_GroupCmd;  (* command kind, - *)
        P1          : ST_Vec3;     (* pick point, m *)
        P2          : ST_Vec3;     (* place point, m *)
        Height      : LREAL;       (* lift of the elliptical path, m *)
        MotionTime  : LREAL;       (* one stroke, s (0 = time-optimal) *)
        Dwell       : LREAL;       (* rest at each end, s *)
        Cycles      : DINT;        (* round trips (0 = until stopped), - *)
        JogMode     : E_JogMode;   (* joint or Cartesian jog, - *)
        JogAxis     : INT;         (* joint 1..3 or x / y / z = 1 / 2 / 3, - *)
        JogVelocity : LREAL;       (* signed jog velocity, rad/s or m/s *)
        StopTime    : LREAL;       (* time of the controlled stop, s *)
        ForceSearch : BOOL;        (* homing: repeat the switch / index search even if homed, - *)
    END_STRUCT;

    (* Configuration of the group (limits, controllers, homing); fill it
       with F_GroupConfigThesis and adapt *)
    ST_GroupConfig :
    STRUCT
        Geo               : ST_DeltaGeometry;      (* robot geometry (tables 3-1, 3-2), m *)
        CtrlMass          : ST_DeltaMass;          (* the controller's model parameters *)
        Gains             : ST_JointCascadeGains;  (* single-axis PID cascade (thesis 5.2) *)
        Scaling           : ST_AxisScaling;        (* the three drives (same type) *)
        CycleTime         : LREAL;   (* period of the motion task, s *)
        CtcKp             : LREAL;   (* computed torque position gain, 1/s^2 *)
        CtcKv             : LREAL;   (* computed torque velocity gain, 1/s *)
        CtcMinParallel    : LREAL;   (* FB_ComputedTorque refusal threshold, - *)
        CtcMinSerial      : LREAL;   (* FB_ComputedTorque refusal threshold, - *)
        TorqueMax         : LREAL;   (* final safety clamp of every joint torque, N*m *)
        RadiusMax         : LREAL;   (* workspace: largest SQRT(x^2 + y^2), m *)
        ZMin              : LREAL;   (* workspace: smallest z (z points down), m *)
        ZMax              : LREAL;   (* workspace: largest z, m *)
        JointMin          : LREAL;   (* soft joint limit, negative side, rad *)
        JointMax          : LREAL;   (* soft joint limit, positive side, rad *)
        MinParallel       : LREAL;   (* command validation: least ParallelMeasure, - *)
        MinSerial         : LREAL;   (* command validation: least SerialMeasure, - *)
        HeightMin         : LREAL;   (* pick-and-place lift range, m *)
        HeightMax         : LREAL;   (* m *)
        MotionTimeMin     : LREAL;   (* given motion time range, s *)
        MotionTimeMax     : LREAL;   (* s *)
        DwellMax          : LREAL;   (* s *)
        PointDistMin      : LREAL;   (* least distance between pick and place, m *)
        PathSamples       : INT;     (* path points checked per stroke, - *)
        JerkFactor        : LREAL;   (* a of the modified sine (thesis 3.4.2), - *)
        UseFriction       : BOOL;    (* plan with the friction model, - *)
        PlanVelMax        : LREAL;   (* joint speed bound of the plan (eq. 3-65), rad/s *)
        PlanAccMax        : LREAL;   (* joint acceleration bound of the plan, rad/s^2 *)
        PlanMargin        : LREAL;   (* relative derating of the plan's bounds, - *)
        PlanStepsPerCall  : INT;     (* planner work per planning-task cycle, - *)
        PlanTimeout       : LREAL;   (* s *)
        ApproachVelocity  : LREAL;   (* mean speed of the move to the pick point, m/s *)
        ApproachTimeMin   : LREAL;   (* s *)
        JogJointVelMax    : LREAL;   (* rad/s *)
        JogJointAcc       : LREAL;   (* rad/s^2 *)
        JogCartVelMax     : LREAL;   (* m/s *)
        JogCartAcc        : LREAL;   (* m/s^2 *)
        StopTimeDefault   : LREAL;   (* controlled stop when FB_GroupStop.StopTime = 0, s *)
        StopTimeMax       : LREAL;   (* s *)
        SearchVelocity    : LREAL;   (* homing: speed towards the negative switch, rad/s *)
        IndexVelocity     : LREAL;   (* homing: speed back to the index, rad/s *)
        HomingAcc         : LREAL;   (* homing ramps, rad/s^2 *)
        SearchRange       : LREAL;   (* homing: largest travel to the switch, rad *)
        IndexRange        : LREAL;   (* homing: largest travel to the index, rad *)
        HomeIndexAngle    : T_Joint3; (* joint angle of the first index mark above the negative switch (calibration), rad *)
        UseTouchProbe     : BOOL;    (* capture the index with touch probe 1 (else the 0x60FD bit 2 edge), - *)
        Origin            : ST_Vec3; (* robot origin of fig. 4-6, m *)
        OriginJointVel    : LREAL;   (* mean joint speed of the move to the origin, rad/s *)
        OriginTimeMin     : LREAL;   (* s *)
        MaxPosError       : LREAL;   (* following error limit, computed torque, m *)
        MaxJointError     : LREAL;   (* following error limit, joint PID, rad *)
        StandstillVel     : LREAL;   (* |qd| below which a joint counts as standing, rad/s *)
        EnableTimeout     : LREAL;   (* CiA 402 enable sequence, s *)
        ResetTimeout      : LREAL;   (* fault reset and re-enable, s *)
        VelFromPosition   : BOOL;    (* joint velocity from the position difference instead of 0x606C, - *)
        JointSpeedMax     : LREAL;   (* fastest a joint can turn: motor maximum speed / reducer, rad/s *)
        EncoderStepFactor : LREAL;   (* a count step per cycle above JointSpeedMax * CycleTime * this is implausible, - *)
        FrozenTravelMax   : LREAL;   (* setpoint travel against the measured joint allowed with no count changing, rad *)
        StillTorqueMax    : LREAL;   (* torque change against the torque at the last count change that a standing joint may hold, N*m *)
        StillTorqueTime   : LREAL;   (* how long it may hold it with no count changing, s *)
    END_STRUCT;

    (* The axes group: what the PLCopen blocks and the group kernel
       FB_DeltaGroup share (passed VAR_IN_OUT, PLCopen AXES_GROUP_REF).
       Mailbox: a block that accepts a command writes Cmd and increments
       CmdSeq; the kernel takes it (TakenSeq), makes it active (ActiveSeq) or
       rejects it (RejectSeq / RejectID), and ends it with DoneSeq or FailSeq /
       FailID; a command that is no longer active without either was aborted. *)
    ST_AxesGroup :
    STRUCT
        Config       : ST_GroupConfig;  (* configuration (set before the first cycle) *)
        (* status, written by FB_DeltaGroup *)
        State        : E_GroupState;    (* PLCopen group state, - *)
        Phase        : E_RobotPhase;    (* fig. 4-6 phase, - *)
        Ctrl         : E_CtrlMode;      (* active controller, - *)
        PowerOn      : BOOL;            (* all drives in Operation enabled, torque applied, - *)
        Homed        : BOOL;            (* joints referenced, - *)
        Ready        : BOOL;            (* computed torque at a known pose (moves allowed), - *)
        ErrorID      : E_MotionError;   (* reason of GroupErrorStop, - *)
        EStop        : BOOL;            (* e-stop pressed (input of this cycle), - *)
        ErrorAxis    : INT;             (* drive of a drive error (0: none), - *)
        DriveError   : WORD;            (* its 0x603F error code, - *)
        Q            : T_Joint3;        (* measured joint angles, rad *)
        Qd           : T_Joint3;        (* measured joint velocities, rad/s *)
        Pos          : ST_Vec3;         (* measured platform position (when homed), m *)
        CmdPos       : ST_Vec3;         (* commanded platform position (when Ready), m *)
        CmdQ         : T_Joint3;        (* commanded joint angles, rad *)
        Torque       : T_Joint3;        (* joint torques sent (after the safety stage), N*m *)
        Standstill   : BOOL;            (* the setpoint is at rest, - *)
        AtLimit      : BOOL;            (* a jog is held at a workspace / joint limit, - *)
        CyclesDone   : DINT;            (* pick-and-place round trips completed, - *)
        PlanAf       : LREAL;           (* asymmetry of the go stroke in use, - *)
        PlanT        : LREAL;           (* duration of one stroke in use, s *)
        (* requests, written by the PLCopen blocks *)
        PowerRequest : BOOL;            (* FB_GroupPower.Enable, - *)
        StopHold     : BOOL;            (* FB_GroupStop.Execute of the active stop, - *)
        JogHold      : BOOL;            (* FB_Jog.Execute of the active jog, - *)
        CmdSeq       : UDINT;           (* number of the last command posted, - *)
        Cmd          : ST_GroupCommand; (* the last command posted *)
        (* mailbox answers, written by FB_DeltaGroup *)
        TakenSeq     : UDINT;           (* last command taken, - *)
        ActiveSeq    : UDINT;           (* command executing (0: none), - *)
        DoneSeq      : UDINT;           (* last command finished, - *)
        RejectSeq    : UDINT;           (* last command refused by the kernel, - *)
        RejectID     : E_MotionError;   (* its reason, - *)
        FailSeq      : UDINT;           (* last command ended by an error, - *)
        FailID       : E_MotionError;   (* its reason, - *)
    END_STRUCT;

    (* Request of a time-optimal plan, motion task -> planning task *)
    ST_PlanRequest :
    STRUCT
        Id       : UDINT;   (* request number (0: none), - *)
        P1       : ST_Vec3; (* pick point, m *)
        P2       : ST_Vec3; (* place point, m *)
        Height   : LREAL;   (* lift, m *)
        FixedAf  : BOOL;    (* TRUE: Af = 0.5, T only (a given motion time is checked against it), - *)
    END_STRUCT;

    (* Result of a plan, planning task -> motion task; Id is written last *)
    ST_PlanResult :
    STRUCT
        Id        : UDINT;        (* request answered, - *)
        Valid     : BOOL;         (* both strokes planned, - *)
        ErrorID   : E_PlanError;  (* planner error when not Ok, - *)
        AfGo      : LREAL;        (* asymmetry P1 -> P2, - *)
        TGo       : LREAL;        (* smallest duration P1 -> P2, s *)
        AfBack    : LREAL;        (* asymmetry P2 -> P1, - *)
        TBack     : LREAL;        (* smallest duration P2 -> P1, s *)
    END_STRUCT;

    (* Commands of the host (HMI, fig. 4-8), written online *)
    ST_HostCommand :
    STRUCT
        Power       : BOOL;        (* system start: enable the drives (level), - *)
        Home        : BOOL;        (* home / return to the origin (Execute), - *)
        ForceSearch : BOOL;        (* homing repeats the reference search, - *)
        Auto        : BOOL;        (* start the automatic pick-and-place (Execute), - *)
        Stop        : BOOL;        (* controlled stop (Execute), - *)
        Reset       : BOOL;        (* fault reset (Execute), - *)
        Jog         : BOOL;        (* jog while TRUE (Execute), - *)
        JogMode     : E_JogMode;   (* joint or Cartesian, - *)
        JogAxis     : INT;         (* 1..3, - *)
        JogVelocity : LREAL;       (* rad/s or m/s *)
        P1          : ST_Vec3;     (* taught pick point, m *)
        P2          : ST_Vec3;     (* taught place point, m *)
        Height      : LREAL;       (* lift, m *)
        MotionTime  : LREAL;       (* stroke time (0 = time-optimal), s *)
        Dwell       : LREAL;       (* dwell at each end, s *)
        Cycles      : DINT;        (* round trips (0 = until stopped), - *)
        StopTime    : LREAL;       (* controlled stop time (0 = default), s *)
        Heartbeat   : UDINT;       (* incremented by the host, - *)
    END_STRUCT;

    (* Status for the host *)
    ST_HostStatus :
    STRUCT
        State        : E_GroupState;   (* group state, - *)
        Phase        : E_RobotPhase;   (* fig. 4-6 phase, - *)
        PowerOn      : BOOL;           (* drives enabled, - *)
        Homed        : BOOL;           (* referenced, - *)
        Ready        : BOOL;           (* computed torque at a known pose, - *)
        ErrorID      : E_MotionError;  (* group error (GroupErrorStop), - *)
        CmdErrorID   : E_MotionError;  (* last refused / failed host command, - *)
        EStop        : BOOL;           (* e-stop pressed, - *)
        Pos          : ST_Vec3;        (* measured platform position, m *)
        CmdPos       : ST_Vec3;        (* commanded platform position, m *)
        Q            : T_Joint3;       (* joint angles, rad *)
        Torque       : T_Joint3;       (* joint torques sent, N*m *)
        DriveState1  : E_Cia402State;  (* drive 1, - *)
        DriveState2  : E_Cia402State;  (* drive 2, - *)
        DriveState3  : E_Cia402State;  (* drive 3, - *)
        CyclesDone   : DINT;           (* round trips completed, - *)
        PlanAf       : LREAL;          (* asymmetry in use, - *)
        PlanT        : LREAL;          (* stroke time in use, s *)
        MotionCycles : UDINT;          (* motion task cycles, - *)
        HostAlive    : BOOL;           (* host heartbeat seen within the timeout, - *)
    END_STRUCT;
    (* What the controller keeps over a warm restart (VAR_GLOBAL RETAIN G_Retain in DeltaPlc.st):
       the taught points and host-set parameters of the last accepted automatic command, the pick
       count and the operating time.  Not the homing reference: incremental encoders need homing
       after every power-up. *)
    ST_RetainData :
    STRUCT
        Taught        : BOOL;      (* P1 .. Cycles hold an accepted command, - *)
        P1            : ST_Vec3;   (* taught pick point, m *)
        P2            : ST_Vec3;   (* taught place point, m *)
        Height        : LREAL;     (* lift, m *)
        MotionTime    : LREAL;     (* stroke time (0 = time-optimal), s *)
        Dwell         : LREAL;     (* dwell at each end, s *)
        Cycles        : DINT;      (* round trips (0 = until stopped), - *)
        TotalPicks    : UDINT;     (* round trips completed since commissioning, - *)
        OperatingTime : TIME;      (* time with the drives enabled, s *)
    END_STRUCT;

END_TYPE
