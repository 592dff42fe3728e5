(* ===========================================================================
   FB_DeltaGroup - the group kernel of the Delta robot, called once per
   motion cycle (1 ms, thesis ch. 4: read the state, compute the control
   output from the plan, plan the next point).  It owns the three CiA 402
   drives, the start-up state machine of fig. 4-6, the setpoint generators,
   the controllers and the final safety stage; the PLCopen blocks
   (FB_GroupPower, FB_GroupHome, FB_GroupStop, FB_GroupReset,
   FB_MovePickPlace, FB_Jog) only post commands into Group and report what
   the kernel answers (mailbox: see ST_AxesGroup).

   States (E_GroupState) and what drives the joints:
     GroupDisabled   drives disabled (0x6040 = 0), no torque.  PowerRequest:
                     CiA 402 enable sequence (FB_Cia402Drive); all three in
                     Operation enabled -> GroupStandby holding every joint
                     where it is with the single-axis PID (FB_DeltaCascade3,
                     bumpless); the pose is unknown.
     GroupStandby    hold: joint PID at the joint setpoint, or, when Ready,
                     computed torque (FB_ComputedTorque) at the task setpoint.
     GroupHoming     FB_GroupHome: (if not homed or ForceSearch) all arms
                     search their negative switch and the index
                     (FB_JointHoming, joint PID), the offset is applied
                     (RefCount at HomeIndexAngle), then a joint-space move to
                     IK(Origin) -> computed torque at Origin: Ready.  Homed
                     and not forced: straight to the origin (in task space
                     under computed torque when Ready).
     GroupMoving     FB_Jog (joint or Cartesian, held while JogHold) or
                     FB_MovePickPlace (plan request -> FB_PickPlaceCycle).
     GroupStopping   FB_GroupStop: the running motion brakes on its path
                     (FB_TimeScale, StopTime) or by its ramp (jog, homing);
                     at rest the stop is Done; Standby once StopHold falls.
     GroupErrorStop  e-stop, drive fault, drive dropped out, limit switch,
                     following error, an implausible encoder (a count step
                     beyond the motor's speed, a count standing while the
                     setpoint travels), controller refusal, non-finite torque:
                     quick stop (0x6040 = 2) to every drive and torque 0 in
                     the same cycle; FB_GroupReset resets the drive faults,
                     re-enables (when PowerRequest) and returns to Standby
                     (joint PID, not Ready) or Disabled.
   Every torque passes FB_TorqueSafety (clamp, NaN -> 0, TorqueOff).
   =========================================================================== *)
FUNCTION_BLOCK FB_DeltaGroup
VAR_IN_OUT
    Group : ST_AxesGroup;  (* the axes group (configuration, status, mailbox) *)
END_VAR
VAR_INPUT
    EStopOk    : BOOL;           (* e-stop circuit closed (TRUE = not pressed), - *)
    In1        : ST_Cia402In;    (* TxPDO of drive 1 *)
    In2        : ST_Cia402In;    (* TxPDO of drive 2 *)
    In3        : ST_Cia402In;    (* TxPDO of drive 3 *)
    PlanResult : ST_PlanResult;  (* answer of the planning task *)
END_VAR
VAR_OUTPUT
    Out1        : ST_Cia402Out;    (* RxPDO of drive 1 *)
    Out2        : ST_Cia402Out;    (* RxPDO of drive 2 *)
    Out3        : ST_Cia402Out;    (* RxPDO of drive 3 *)
    PlanRequest : ST_PlanRequest;  (* request to the planning task *)
    TorqueOff   : BOOL;            (* the safety stage forced 0 in this cycle, - *)
END_VAR
VAR
    Drive1 : FB_Cia402Drive;  (* drive of arm 1 *)
    Drive2 : FB_Cia402Drive;  (* drive of arm 2 *)
    Drive3 : FB_Cia402Drive;  (* drive of arm 3 *)
    Home1  : FB_JointHoming;  (* reference search of joint 1 *)
    Home2  : FB_JointHoming;  (* reference search of joint 2 *)
    Home3  : FB_JointHoming;  (* reference search of joint 3 *)
    Cascade  : FB_DeltaCascade3;   (* single-axis PID of the three joints *)
    Ctc      : FB_ComputedTorque;  (* task-space computed torque *)
    Safety   : FB_TorqueSafety;    (* final safety stage *)
    Cycle    : FB_PickPlaceCycle;  (* automatic cycle *)
    OrgScale : FB_TimeScale;       (* time base of the move to the origin *)
    M        : ARRAY[1..3] OF ST_AxisMeasure;  (* this cycle's measurements *)
    RefCount : ARRAY[1..3] OF DINT;   (* joint references, counts *)
    RefAngle : T_Joint3;              (* joint angle at RefCount, rad *)
    RefInit  : BOOL;                  (* references initialised at the first call, - *)
    QPrev    : T_Joint3;              (* joint angles of the previous cycle, rad *)
    Q, Qd    : T_Joint3;              (* measured joints, rad, rad/s *)
    QSet     : T_Joint3;              (* joint setpoint, rad *)
    QdSet    : T_Joint3;              (* joint velocity setpoint, rad/s *)
    XSet     : ST_Vec3;               (* task setpoint, m *)
    XdSet    : ST_Vec3;               (* m/s *)
    XddSet   : ST_Vec3;               (* m/s^2 *)
    TauCmd   : T_Joint3;              (* controller output, N*m *)
    TauPrev  : T_Joint3;              (* torque sent last cycle (bumpless starts), N*m *)
    Motion   : E_GroupMotion;         (* motion stage, MoIdle initially *)
    DriveEnable : BOOL;               (* enable request to the drives, - *)
    ResetActive : BOOL;               (* FB_GroupReset running, - *)
    ResetTime   : LREAL;              (* s *)
    StopReq     : BOOL;               (* controlled stop running / held, - *)
    StopSeq     : UDINT;              (* the stop command, - *)
    StopT       : LREAL;              (* its stop time, s *)
    StopDone    : BOOL;               (* the stop reported Done, - *)
    OrgTask     : BOOL;               (* origin move in task space (computed torque), - *)
    OrgQ0, OrgQ1 : T_Joint3;          (* joint-space origin move, rad *)
    OrgPath     : ST_EllipsePath;     (* task-space origin move (straight line) *)
    OrgT        : LREAL;              (* its duration, s *)
    JogMode     : E_JogMode;
    JogAxis     : INT;
    JogVel      : LREAL;              (* commanded jog velocity, rad/s or m/s *)
    JogV        : LREAL;              (* ramped jog velocity, rad/s or m/s *)
    JogQ        : T_Joint3;           (* joint jog setpoint under computed torque, rad *)
    MoveCmd     : ST_GroupCommand;    (* the pick-and-place command running *)
    PlanId      : UDINT;              (* last plan request, - *)
    PlanWait    : LREAL;              (* s *)
    CycleStart  : ST_Vec3;            (* start of the approach, m *)
    AfGo, TGo, AfBack, TBack : LREAL; (* the plan in use *)
    ApprT       : LREAL;              (* approach duration, s *)
    PrevNeg, PrevPos : ARRAY[1..3] OF BOOL;  (* limit switches last cycle, - *)
    CfgOk       : BOOL;               (* configuration checked valid, - *)
    CountsPrev  : ARRAY[1..3] OF DINT;  (* 0x6064 of the previous cycle, counts *)
    PrevEnabled : BOOL;               (* all drives were enabled in the previous cycle, - *)
    StillCount  : ARRAY[1..3] OF DINT;  (* count since which the joint has not moved, counts *)
    StillTravel : T_Joint3;           (* setpoint travel against the joint since then, rad *)
    ErrPrev     : T_Joint3;           (* QSet - Q of the previous cycle, rad *)
    StillTorque : T_Joint3;           (* torque a standing joint should need: the model's, or the last at a count change, N*m *)
    QdPrev      : T_Joint3;           (* Qd of the previous cycle, rad/s *)
    StillTime   : T_Joint3;           (* time the torque has differed from it by StillTorqueMax, s *)
    PrevSupervised : BOOL;            (* operating under a controller in the previous cycle, - *)
END_VAR
VAR_TEMP
    I        : INT;
    Fail     : E_MotionError;   (* group error found in this cycle (-> GroupErrorStop) *)
    FailAxis : INT;
    CmdErr   : E_MotionError;   (* the active command failed (group stays operational) *)
    Seq      : UDINT;
    NewCmd   : ST_GroupCommand;
    Res      : E_MotionError;
    EStop    : BOOL;
    JogInto  : BOOL;
    AllEnabled, AnyFault, AnyQs, AllHomed, AnyHomeErr, HomeBusy : BOOL;
    CycT       : LREAL;
    Prof     : ST_ProfilePoint;
    Pt       : ST_TrajPoint;
    Ik       : ST_IkResult;
    Fk       : ST_FkResult;
    Jac      : ST_DeltaJacobian;
    Xn       : ST_Vec3;
    Qn       : T_Joint3;
    QdJ      : T_Joint3;
    Target   : LREAL;
    DV       : LREAL;
    VPrev    : LREAL;
    AtLim    : BOOL;
    Shift    : LREAL;
    Dist     : LREAL;
    DQ       : LREAL;
    Err      : LREAL;
    NewRef   : T_Joint3;
    StepMax  : LREAL;           (* largest plausible joint step in one cycle, rad *)
    Supervised : BOOL;          (* operating under a controller in this cycle, - *)
    ModelOk  : BOOL;            (* Dyn holds the model torque of the measured motion, - *)
    Qdd      : T_Joint3;        (* measured joint accelerations, rad/s^2 *)
    Dyn      : ST_DeltaDynResult;  (* inverse dynamics of the measured motion *)
END_VAR

CycT := Group.Config.CycleTime;
IF NOT CfgOk THEN
    CfgOk := F_GroupConfigValid(Group.Config);
END_IF;
Fail := MotionOk;
FailAxis := 0;
CmdErr := MotionOk;

(* ---------------------------------------------------------------- 1. measure *)
IF NOT RefInit OR ((Group.State = GroupDisabled) AND NOT Group.Homed) THEN
    (* until homed the joint angles are relative to the counts at the enable
       (inputs before the first valid exchange may be anything) *)
    RefCount[1] := In1.PositionActual;
    RefCount[2] := In2.PositionActual;
    RefCount[3] := In3.PositionActual;
    RefAngle[1] := 0.0;
    RefAngle[2] := 0.0;
    RefAngle[3] := 0.0;
    RefInit := TRUE;
    M[1] := F_Cia402Measure(In1, Group.Config.Scaling, RefCount[1], RefAngle[1]);
    M[2] := F_Cia402Measure(In2, Group.Config.Scaling, RefCount[2], RefAngle[2]);
    M[3] := F_Cia402Measure(In3, Group.Config.Scaling, RefCount[3], RefAngle[3]);
    FOR I := 1 TO 3 DO
        QPrev[I] := M[I].Q;
        QSet[I] := M[I].Q;
        PrevNeg[I] := M[I].NegLimit;
        PrevPos[I] := M[I].PosLimit;
        CountsPrev[I] := M[I].Counts;
        StillCount[I] := M[I].Counts;
    END_FOR;
END_IF;
M[1] := F_Cia402Measure(In1, Group.Config.Scaling, RefCount[1], RefAngle[1]);
M[2] := F_Cia402Measure(In2, Group.Config.Scaling, RefCount[2], RefAngle[2]);
M[3] := F_Cia402Measure(In3, Group.Config.Scaling, RefCount[3], RefAngle[3]);
EStop := NOT EStopOk;
AllEnabled := TRUE;
AnyFault := FALSE;
AnyQs := FALSE;
FOR I := 1 TO 3 DO
    Q[I] := M[I].Q;
    IF Group.Config.VelFromPosition AND (CycT > 0.0) THEN
        Qd[I] := (M[I].Q - QPrev[I]) / CycT;
    ELSE
        Qd[I] := M[I].Qd;
    END_IF;
    QPrev[I] := M[I].Q;
    AllEnabled := AllEnabled AND M[I].Enabled;
    IF M[I].Fault AND NOT AnyFault THEN
        AnyFault := TRUE;
        FailAxis := I;
    END_IF;
    AnyQs := AnyQs OR (M[I].State = Cia402QuickStopActive);
END_FOR;

(* ------------------------------------------------------ 2. supervision (pre) *)
IF Group.State <> GroupErrorStop THEN
    IF NOT CfgOk THEN
        Fail := ErrInvalidConfig;
    ELSIF EStop THEN
        Fail := ErrEStop;
    ELSIF AnyFault THEN
        Fail := ErrDriveFault;
    ELSIF Drive1.Error OR Drive2.Error OR Drive3.Error THEN
        Fail := ErrDriveEnableTimeout;
    ELSIF (Group.State <> GroupDisabled) AND NOT AllEnabled THEN
        Fail := ErrDriveDisabled;
    ELSIF Group.State <> GroupDisabled THEN
        StepMax := Group.Config.JointSpeedMax * Group.Config.EncoderStepFactor * CycT;
        FOR I := 1 TO 3 DO
            (* a switch becoming active is an error, except the negative one
               during the reference search and the one a joint jog runs into
               (the jog holds there) *)
            JogInto := (Motion = MoJog) AND (JogMode = JogJoint) AND (JogAxis = I);
            IF (M[I].PosLimit AND NOT PrevPos[I] AND NOT (JogInto AND (JogV > 0.0)))
               OR (M[I].NegLimit AND NOT PrevNeg[I] AND (Motion <> MoSearch) AND NOT (JogInto AND (JogV < 0.0))) THEN
                IF Fail = MotionOk THEN
                    Fail := ErrLimitSwitch;
                    FailAxis := I;
                END_IF;
            END_IF;
            (* a count step in one cycle that no motor speed explains (thesis 5.1:
               6000 r/min / 16): lost pulses, a glitch or a corrupted PDO *)
            IF PrevEnabled AND (Fail = MotionOk)
               AND NOT (ABS(DINT_TO_LREAL(M[I].Counts - CountsPrev[I]))  (* modulo 2^32, as F_JointAngle *)
                        * ABS(F_JointPerCount(Group.Config.Scaling)) <= StepMax) THEN
                Fail := ErrEncoderImplausible;
                FailAxis := I;
            END_IF;
        END_FOR;
    END_IF;
END_IF;
FOR I := 1 TO 3 DO
    PrevNeg[I] := M[I].NegLimit;
    PrevPos[I] := M[I].PosLimit;
    CountsPrev[I] := M[I].Counts;
END_FOR;
PrevEnabled := AllEnabled;

(* --------------------------------- 3. power, disabled, error stop and reset *)
IF (Fail = MotionOk) AND (Group.State <> GroupErrorStop) THEN
    IF NOT Group.PowerRequest THEN
        IF Group.State <> GroupDisabled THEN
            (* power off: every command is aborted, torque off *)
            Group.ActiveSeq := 0;
            StopReq := FALSE;
            Motion := MoIdle;
        END_IF;
        Group.State := GroupDisabled;
        Group.Ready := FALSE;
        Group.Ctrl := CtrlOff;
        DriveEnable := FALSE;
    ELSIF Group.State = GroupDisabled THEN
        DriveEnable := TRUE;
        IF AllEnabled THEN
            (* fig. 4-6: the pose is unknown, hold every joint where it is *)
            QSet := Q;
            Group.Ctrl := CtrlJointPid;
            Group.Ready := FALSE;
            Motion := MoIdle;
            Group.State := GroupStandby;
        END_IF;
    END_IF;
END_IF;

IF Group.State = GroupErrorStop THEN
    Group.Ctrl := CtrlOff;
    IF ResetActive THEN
        ResetTime := ResetTime + CycT;
        IF EStop THEN
            ResetActive := FALSE;
            Group.FailSeq := Group.ActiveSeq;
            Group.FailID := ErrEStopActive;
            Group.ActiveSeq := 0;
            Group.ErrorID := ErrEStop;
            DriveEnable := FALSE;
        ELSIF ResetTime > Group.Config.ResetTimeout THEN
            ResetActive := FALSE;
            Group.FailSeq := Group.ActiveSeq;
            Group.FailID := ErrResetFailed;
            Group.ActiveSeq := 0;
            DriveEnable := FALSE;
        ELSIF NOT AnyFault AND NOT AnyQs THEN
            IF NOT Group.PowerRequest THEN
                DriveEnable := FALSE;
                ResetActive := FALSE;
                Group.State := GroupDisabled;
                Group.ErrorID := MotionOk;
                Group.ErrorAxis := 0;
                Group.DriveError := WORD#0;
                Group.DoneSeq := Group.ActiveSeq;
                Group.ActiveSeq := 0;
            ELSE
                DriveEnable := TRUE;
                IF AllEnabled THEN
                    ResetActive := FALSE;
                    QSet := Q;
                    Group.Ctrl := CtrlJointPid;
                    Group.Ready := FALSE;
                    Motion := MoIdle;
                    StopReq := FALSE;
                    Group.State := GroupStandby;
                    Group.ErrorID := MotionOk;
                    Group.ErrorAxis := 0;
                    Group.DriveError := WORD#0;
                    Group.DoneSeq := Group.ActiveSeq;
                    Group.ActiveSeq := 0;
                END_IF;
            END_IF;
        ELSE
            DriveEnable := FALSE;
        END_IF;
    ELSE
        DriveEnable := FALSE;
    END_IF;
END_IF;

(* ------------------------------------------------------------ 4. mailbox *)
IF Group.CmdSeq <> Group.TakenSeq THEN
    Seq := Group.CmdSeq;
    NewCmd := Group.Cmd;
    Group.TakenSeq := Seq;
    IF Fail <> MotionOk THEN
        Res := ErrGroupErrorStop;
    ELSE
        Res := F_CmdStateError(NewCmd.Kind, NewCmd.JogMode, Group.State, Group.Homed, Group.Ready, EStop);
    END_IF;
    IF (Res = MotionOk) AND (NewCmd.Kind = CmdStop) THEN
        IF NOT (F_IsFiniteBounded(NewCmd.StopTime, 1.0E6) AND (NewCmd.StopTime >= 0.0)
                AND (NewCmd.StopTime <= Group.Config.StopTimeMax)) THEN
            Res := ErrInvalidParameter;
        END_IF;
    END_IF;
    IF Res <> MotionOk THEN
        Group.RejectSeq := Seq;
        Group.RejectID := Res;
    ELSE
        CASE NewCmd.Kind OF
            CmdStop:
                (* aborts the running command (it sees ActiveSeq change) *)
                Group.ActiveSeq := Seq;
                StopSeq := Seq;
                StopReq := TRUE;
                StopDone := FALSE;
                IF NewCmd.StopTime > 0.0 THEN
                    StopT := NewCmd.StopTime;
                ELSE
                    StopT := Group.Config.StopTimeDefault;
                END_IF;
                IF Motion = MoPlan THEN
                    Motion := MoIdle;
                END_IF;
                Group.State := GroupStopping;
            CmdReset:
                Group.ActiveSeq := Seq;
                ResetActive := TRUE;
                ResetTime := 0.0;
            CmdHome:
                Group.ActiveSeq := Seq;
                Group.State := GroupHoming;
                StopReq := FALSE;
                IF Group.Homed AND NOT NewCmd.ForceSearch THEN
                    (* return to the origin *)
                    Motion := MoOrigin;
                ELSE
                    IF Group.Ctrl = CtrlComputedTorque THEN
                        Ik := F_DeltaIkVec(Group.Config.Geo, XSet);
                        IF Ik.Error = KinOk THEN
                            QSet := Ik.Theta;
                        ELSE
                            QSet := Q;
                        END_IF;
                    END_IF;
                    Group.Ctrl := CtrlJointPid;
                    Group.Ready := FALSE;
                    Motion := MoSearch;
                END_IF;
                IF Motion = MoOrigin THEN
                    OrgTask := Group.Ready;
                    IF OrgTask THEN
                        OrgPath := F_EllipsePathMake(XSet, Group.Config.Origin, 0.0);
                        Dist := F_Vec3Norm(F_Vec3Sub(Group.Config.Origin, XSet));
                        OrgT := MAX(Group.Config.ApproachTimeMin, Dist / Group.Config.ApproachVelocity);
                        IF OrgPath.Error <> PlanOk THEN
                            OrgT := 0.0;   (* already there *)
                        END_IF;
                    ELSE
                        OrgQ0 := QSet;
                        Ik := F_DeltaIkVec(Group.Config.Geo, Group.Config.Origin);
                        OrgQ1 := Ik.Theta;
                        DQ := 0.0;
                        FOR I := 1 TO 3 DO
                            DQ := MAX(DQ, ABS(OrgQ1[I] - OrgQ0[I]));
                        END_FOR;
                        OrgT := MAX(Group.Config.OriginTimeMin, 1.7 * DQ / Group.Config.OriginJointVel);
                    END_IF;
                    OrgScale(Start := FALSE);
                END_IF;
            CmdJog:
                Group.ActiveSeq := Seq;
                Group.State := GroupMoving;
                StopReq := FALSE;
                Motion := MoJog;
                JogMode := NewCmd.JogMode;
                JogAxis := LIMIT(INT#1, NewCmd.JogAxis, INT#3);
                JogVel := NewCmd.JogVelocity;
                JogV := 0.0;
                IF Group.Ready THEN
                    Ik := F_DeltaIkVec(Group.Config.Geo, XSet);
                    JogQ := Ik.Theta;
                END_IF;
            CmdMovePickPlace:
                Group.ActiveSeq := Seq;
                Group.State := GroupMoving;
                StopReq := FALSE;
                Motion := MoPlan;
                MoveCmd := NewCmd;
                PlanId := PlanId + 1;
                IF PlanId = 0 THEN
                    PlanId := 1;
                END_IF;
                PlanRequest.P1 := NewCmd.P1;
                PlanRequest.P2 := NewCmd.P2;
                PlanRequest.Height := NewCmd.Height;
                PlanRequest.FixedAf := NewCmd.MotionTime > 0.0;
                PlanRequest.Id := PlanId;
                PlanWait := 0.0;
                Group.CyclesDone := 0;
        ELSE
            Group.RejectSeq := Seq;
            Group.RejectID := ErrWrongState;
        END_CASE;
    END_IF;
END_IF;

(* ------------------------------------------------------- 5. motion *)
AtLim := FALSE;
IF (Fail = MotionOk) AND ((Group.State = GroupStandby)
    OR (Group.State = GroupHoming) OR (Group.State = GroupMoving)
    OR (Group.State = GroupStopping)) THEN
    FOR I := 1 TO 3 DO
        QdSet[I] := 0.0;
    END_FOR;
    XdSet := F_Vec3(0.0, 0.0, 0.0);
    XddSet := F_Vec3(0.0, 0.0, 0.0);
END_IF;

(* the homing blocks see every cycle (their Start is an edge) *)
Home1(Start := Motion = MoSearch, Stop := StopReq OR (Motion <> MoSearch), Q := Q[1], Counts := M[1].Counts,
      NegLimit := M[1].NegLimit, Index := M[1].Index, ProbeLatched := Home1.ArmProbe AND M[1].ProbeStored,
      ProbeCount := M[1].ProbeCount, UseTouchProbe := Group.Config.UseTouchProbe,
      SearchVelocity := Group.Config.SearchVelocity, IndexVelocity := Group.Config.IndexVelocity,
      Acc := Group.Config.HomingAcc, SearchRange := Group.Config.SearchRange,
      IndexRange := Group.Config.IndexRange, CycleTime := CycT);
Home2(Start := Motion = MoSearch, Stop := StopReq OR (Motion <> MoSearch), Q := Q[2], Counts := M[2].Counts,
      NegLimit := M[2].NegLimit, Index := M[2].Index, ProbeLatched := Home2.ArmProbe AND M[2].ProbeStored,
      ProbeCount := M[2].ProbeCount, UseTouchProbe := Group.Config.UseTouchProbe,
      SearchVelocity := Group.Config.SearchVelocity, IndexVelocity := Group.Config.IndexVelocity,
      Acc := Group.Config.HomingAcc, SearchRange := Group.Config.SearchRange,
      IndexRange := Group.Config.IndexRange, CycleTime := CycT);
Home3(Start := Motion = MoSearch, Stop := StopReq OR (Motion <> MoSearch), Q := Q[3], Counts := M[3].Counts,
      NegLimit := M[3].NegLimit, Index := M[3].Index, ProbeLatched := Home3.ArmProbe AND M[3].ProbeStored,
      ProbeCount := M[3].ProbeCount, UseTouchProbe := Group.Config.UseTouchProbe,
      SearchVelocity := Group.Config.SearchVelocity, IndexVelocity := Group.Config.IndexVelocity,
      Acc := Group.Config.HomingAcc, SearchRange := Group.Config.SearchRange,
      IndexRange := Group.Config.IndexRange, CycleTime := CycT);

IF (Fail = MotionOk) AND ((Group.State = GroupHoming)
    OR (Group.State = GroupMoving) OR (Group.State = GroupStopping)
    OR (Group.State = GroupStandby)) THEN
    CASE Motion OF
        MoSearch:
            QSet[1] := QSet[1] + Home1.Vel * CycT;  QdSet[1] := Home1.Vel;
            QSet[2] := QSet[2] + Home2.Vel * CycT;  QdSet[2] := Home2.Vel;
            QSet[3] := QSet[3] + Home3.Vel * CycT;  QdSet[3] := Home3.Vel;
            AllHomed := Home1.Done AND Home2.Done AND Home3.Done;
            AnyHomeErr := Home1.Error OR Home2.Error OR Home3.Error;
            HomeBusy := Home1.Busy OR Home2.Busy OR Home3.Busy;
            IF AnyHomeErr THEN
                Fail := ErrHomingFailed;
            ELSIF AllHomed THEN
                (* apply the offset: the index count is at HomeIndexAngle; the
                   setpoint moves with the reference (no jump) *)
                RefCount[1] := Home1.RefCount;
                RefCount[2] := Home2.RefCount;
                RefCount[3] := Home3.RefCount;
                FOR I := 1 TO 3 DO
                    RefAngle[I] := Group.Config.HomeIndexAngle[I];
                    NewRef[I] := F_JointAngle(M[I].Counts, RefCount[I], RefAngle[I], Group.Config.Scaling);
                    Shift := NewRef[I] - Q[I];
                    QSet[I] := QSet[I] + Shift;
                    Q[I] := NewRef[I];
                    QPrev[I] := NewRef[I];
                END_FOR;
                Group.Homed := TRUE;
                IF StopReq THEN
                    Motion := MoIdle;
                ELSE
                    Motion := MoOrigin;
                    OrgTask := FALSE;
                    OrgQ0 := QSet;
                    Ik := F_DeltaIkVec(Group.Config.Geo, Group.Config.Origin);
                    OrgQ1 := Ik.Theta;
                    DQ := 0.0;
                    FOR I := 1 TO 3 DO
                        DQ := MAX(DQ, ABS(OrgQ1[I] - OrgQ0[I]));
                    END_FOR;
                    OrgT := MAX(Group.Config.OriginTimeMin, 1.7 * DQ / Group.Config.OriginJointVel);
                    OrgScale(Start := FALSE);
                END_IF;
            ELSIF StopReq AND NOT HomeBusy THEN
                Motion := MoIdle;
            END_IF;
        MoOrigin:
            IF OrgT <= 0.0 THEN
                XSet := Group.Config.Origin;
                Motion := MoIdle;
            ELSE
                OrgScale(Start := TRUE, Stop := StopReq, StopTime := StopT, Duration := OrgT, CycleTime := CycT);
                IF OrgTask THEN
                    Pt := F_EllipseAtTime(OrgPath, LawModifiedSine, Group.Config.JerkFactor, 0.5, OrgT, OrgScale.Tau);
                    XSet := Pt.Pos;
                    XdSet := F_Vec3Scale(Pt.Vel, OrgScale.Ovr);
                    XddSet := F_Vec3Add(F_Vec3Scale(Pt.Acc, OrgScale.Ovr * OrgScale.Ovr), F_Vec3Scale(Pt.Vel, OrgScale.OvrDot));
                ELSE
                    Prof := F_MotionLaw(LawModifiedSine, OrgScale.Tau / OrgT, Group.Config.JerkFactor, 0.5);
                    FOR I := 1 TO 3 DO
                        QSet[I] := OrgQ0[I] + (OrgQ1[I] - OrgQ0[I]) * Prof.S;
                        QdSet[I] := (OrgQ1[I] - OrgQ0[I]) * Prof.V / OrgT * OrgScale.Ovr;
                    END_FOR;
                END_IF;
                IF OrgScale.Finished THEN
                    XdSet := F_Vec3(0.0, 0.0, 0.0);
                    XddSet := F_Vec3(0.0, 0.0, 0.0);
                    FOR I := 1 TO 3 DO
                        QdSet[I] := 0.0;
                    END_FOR;
                    Motion := MoIdle;
                    IF NOT OrgTask THEN
                        XSet := Group.Config.Origin;
                    END_IF;
                ELSIF OrgScale.Stopped THEN
                    Motion := MoIdle;
                END_IF;
            END_IF;
            IF (Motion = MoIdle) AND NOT StopReq THEN
                (* fig. 4-6: at the origin, switch to computed torque: ready *)
                Group.Ctrl := CtrlComputedTorque;
                Group.Ready := TRUE;
                XSet := Group.Config.Origin;
                Group.DoneSeq := Group.ActiveSeq;
                Group.ActiveSeq := 0;
                Group.State := GroupStandby;
            END_IF;
        MoJog:
            IF Group.JogHold AND NOT StopReq THEN
                Target := JogVel;
            ELSE
                Target := 0.0;
            END_IF;
            IF JogMode = JogCartesian THEN
                DV := Group.Config.JogCartAcc * CycT;
            ELSE
                DV := Group.Config.JogJointAcc * CycT;
            END_IF;
            VPrev := JogV;
            IF JogV < Target - DV THEN
                JogV := JogV + DV;
            ELSIF JogV > Target + DV THEN
                JogV := JogV - DV;
            ELSE
                JogV := Target;
            END_IF;
            IF JogV <> 0.0 THEN
                IF JogMode = JogCartesian THEN
                    Xn := XSet;
                    IF JogAxis = 1 THEN
                        Xn.X := Xn.X + JogV * CycT;
                    ELSIF JogAxis = 2 THEN
                        Xn.Y := Xn.Y + JogV * CycT;
                    ELSE
                        Xn.Z := Xn.Z + JogV * CycT;
                    END_IF;
                    IF F_CheckTaskPoint(Group.Config, Xn) = MotionOk THEN
                        XSet := Xn;
                        IF JogAxis = 1 THEN
                            XdSet.X := JogV;  XddSet.X := (JogV - VPrev) / CycT;
                        ELSIF JogAxis = 2 THEN
                            XdSet.Y := JogV;  XddSet.Y := (JogV - VPrev) / CycT;
                        ELSE
                            XdSet.Z := JogV;  XddSet.Z := (JogV - VPrev) / CycT;
                        END_IF;
                    ELSE
                        AtLim := TRUE;
                    END_IF;
                ELSIF Group.Ready THEN
                    (* one joint under computed torque: X = FK(q), Xdot = J*qdot *)
                    Qn := JogQ;
                    Qn[JogAxis] := Qn[JogAxis] + JogV * CycT;
                    Fk := F_DeltaFk(Group.Config.Geo, Qn);
                    IF (Fk.Error = KinOk) AND (F_CheckTaskPoint(Group.Config, Fk.Pos) = MotionOk) THEN
                        JogQ := Qn;
                        XSet := Fk.Pos;
                        Jac := F_DeltaJacobian(Group.Config.Geo, Qn, Fk.Pos);
                        QdJ[1] := 0.0;  QdJ[2] := 0.0;  QdJ[3] := 0.0;
                        QdJ[JogAxis] := JogV;
                        XdSet := F_Mat3MulJoint(Jac.J, QdJ);
                    ELSE
                        AtLim := TRUE;
                    END_IF;
                ELSE
                    (* one joint under the single-axis PID *)
                    Qn := QSet;
                    Qn[JogAxis] := Qn[JogAxis] + JogV * CycT;
                    IF (JogV < 0.0) AND (M[JogAxis].NegLimit
                        OR (Group.Homed AND (Qn[JogAxis] < Group.Config.JointMin))) THEN
                        AtLim := TRUE;
                    ELSIF (JogV > 0.0) AND (M[JogAxis].PosLimit
                        OR (Group.Homed AND (Qn[JogAxis] > Group.Config.JointMax))) THEN
                        AtLim := TRUE;
                    ELSE
                        QSet := Qn;
                        QdSet[JogAxis] := JogV;
                    END_IF;
                END_IF;
                IF AtLim THEN
                    (* held at the limit: stop at once there *)
                    JogV := 0.0;
                    XdSet := F_Vec3(0.0, 0.0, 0.0);
                    XddSet := F_Vec3(0.0, 0.0, 0.0);
                    QdSet[JogAxis] := 0.0;
                END_IF;
            END_IF;
            IF (JogV = 0.0) AND (Target = 0.0) THEN
                Motion := MoIdle;
                IF NOT StopReq THEN
                    Group.DoneSeq := Group.ActiveSeq;
                    Group.ActiveSeq := 0;
                    Group.State := GroupStandby;
                END_IF;
            END_IF;
        MoPlan:
            PlanWait := PlanWait + CycT;
            IF (PlanResult.Id = PlanId) AND (PlanId <> 0) THEN
                IF NOT PlanResult.Valid THEN
                    CmdErr := ErrPlanFailed;
                ELSIF (MoveCmd.MotionTime > 0.0)
                      AND (MoveCmd.MotionTime < MAX(PlanResult.TGo, PlanResult.TBack)) THEN
                    CmdErr := ErrPeriodTooShort;
                ELSE
                    IF MoveCmd.MotionTime > 0.0 THEN
                        TGo := MoveCmd.MotionTime;
                        TBack := MoveCmd.MotionTime;
                        AfGo := 0.5;
                        AfBack := 0.5;
                    ELSE
                        TGo := PlanResult.TGo;
                        TBack := PlanResult.TBack;
                        AfGo := PlanResult.AfGo;
                        AfBack := PlanResult.AfBack;
                    END_IF;
                    CycleStart := XSet;
                    Dist := F_Vec3Norm(F_Vec3Sub(MoveCmd.P1, XSet));
                    IF Dist > 1.0E-6 THEN
                        ApprT := MAX(Group.Config.ApproachTimeMin, Dist / Group.Config.ApproachVelocity);
                    ELSE
                        ApprT := 0.0;
                    END_IF;
                    Group.PlanAf := AfGo;
                    Group.PlanT := TGo;
                    Cycle(Start := FALSE);
                    Motion := MoCycle;
                END_IF;
            ELSIF PlanWait > Group.Config.PlanTimeout THEN
                CmdErr := ErrPlanTimeout;
            END_IF;
        MoCycle:
            Cycle(Start := TRUE, Stop := StopReq, StopTime := StopT, StartPos := CycleStart,
                  P1 := MoveCmd.P1, P2 := MoveCmd.P2, Height := MoveCmd.Height,
                  JerkFactor := Group.Config.JerkFactor, AfGo := AfGo, TGo := TGo, AfBack := AfBack, TBack := TBack,
                  Dwell := MoveCmd.Dwell, Cycles := MoveCmd.Cycles, ApproachTime := ApprT, CycleTime := CycT);
            XSet := Cycle.Pos;
            XdSet := Cycle.Vel;
            XddSet := Cycle.Acc;
            Group.CyclesDone := Cycle.CyclesDone;
            IF Cycle.Done THEN
                Motion := MoIdle;
                Group.DoneSeq := Group.ActiveSeq;
                Group.ActiveSeq := 0;
                Group.State := GroupStandby;
            ELSIF Cycle.Stopped THEN
                Motion := MoIdle;
            END_IF;
    END_CASE;
    IF CmdErr <> MotionOk THEN
        Group.FailSeq := Group.ActiveSeq;
        Group.FailID := CmdErr;
        Group.ActiveSeq := 0;
        Motion := MoIdle;
        Group.State := GroupStandby;
    END_IF;
    (* controlled stop: Done at rest, Standby once the stop's Execute falls *)
    IF StopReq AND (Motion = MoIdle) THEN
        IF NOT StopDone THEN
            StopDone := TRUE;
            IF Group.ActiveSeq = StopSeq THEN
                Group.DoneSeq := StopSeq;
                Group.ActiveSeq := 0;
            END_IF;
        END_IF;
        IF NOT Group.StopHold THEN
            StopReq := FALSE;
        END_IF;
    END_IF;
    IF Group.State <> GroupErrorStop THEN
        IF StopReq THEN
            Group.State := GroupStopping;
        ELSIF (Motion = MoSearch) OR (Motion = MoOrigin) THEN
            Group.State := GroupHoming;
        ELSIF Motion <> MoIdle THEN
            Group.State := GroupMoving;
        ELSE
            Group.State := GroupStandby;
        END_IF;
    END_IF;
END_IF;
Group.AtLimit := AtLim;

(* ------------------------------------------------------- 6. controllers *)
IF Group.Ctrl = CtrlComputedTorque THEN
    Cascade(Enable := FALSE);
    Ctc(Enable := TRUE, Geo := Group.Config.Geo, Mass := Group.Config.CtrlMass,
        PosDes := XSet, VelDes := XdSet, AccDes := XddSet, Q := Q, Qd := Qd,
        Kp := Group.Config.CtcKp, Kv := Group.Config.CtcKv, TorqueMax := Group.Config.TorqueMax,
        MinParallelMeasure := Group.Config.CtcMinParallel, MinSerialMeasure := Group.Config.CtcMinSerial);
    TauCmd := Ctc.Torque;
    Ik := F_DeltaIkVec(Group.Config.Geo, XSet);
    IF Ik.Error = KinOk THEN
        QSet := Ik.Theta;
    END_IF;
    Group.Pos := Ctc.Pos;
    IF Fail = MotionOk THEN
        IF Ctc.Error THEN
            Fail := ErrControllerFault;
        ELSIF Ctc.PosErrNorm > Group.Config.MaxPosError THEN
            Fail := ErrFollowingError;
        END_IF;
    END_IF;
ELSIF Group.Ctrl = CtrlJointPid THEN
    Ctc(Enable := FALSE);
    Cascade(Enable := TRUE, PosDes := QSet, VelFf := QdSet, Q := Q, Qd := Qd,
            Gains := Group.Config.Gains, TrackTorque := TauPrev);
    TauCmd := Cascade.Torque;
    IF Group.Homed THEN
        Fk := F_DeltaFk(Group.Config.Geo, Q);
        IF Fk.Error = KinOk THEN
            Group.Pos := Fk.Pos;
        END_IF;
    END_IF;
    IF Fail = MotionOk THEN
        IF Cascade.Error THEN
            Fail := ErrControllerFault;
        ELSE
            Err := 0.0;
            FOR I := 1 TO 3 DO
                Err := MAX(Err, ABS(QSet[I] - Q[I]));
            END_FOR;
            IF NOT (Err <= Group.Config.MaxJointError) THEN
                Fail := ErrFollowingError;
            END_IF;
        END_IF;
    END_IF;
ELSE
    Ctc(Enable := FALSE);
    Cascade(Enable := FALSE);
    FOR I := 1 TO 3 DO
        TauCmd[I] := 0.0;
    END_FOR;
END_IF;

(* ------------------------------- 6b. encoder plausibility: a count that stands *)
(* A live encoder moves within a cycle or two of its setpoint; a stale count
   (a frozen PDO, a dead encoder) stands while the setpoint runs away from it
   and the controller pushes the arm on without feedback.  While the count
   stands: the travel of QSet - Q is summed (a shift of the reference at
   homing moves both and counts nothing), and the time the torque differs by
   StillTorqueMax from the torque the measured motion needs (torque that
   would have turned the joint): under computed torque the controller's
   model, F_DeltaDynJoint(Q, Qd, Qdd measured); under the joint PID (angles
   relative before homing, torque from the integrator) the torque at the
   last count change. *)
Supervised := (Group.Ctrl <> CtrlOff) AND AllEnabled
    AND (Group.State <> GroupDisabled) AND (Group.State <> GroupErrorStop);
ModelOk := FALSE;
IF Supervised AND Group.Homed AND (Group.Ctrl = CtrlComputedTorque) AND (CycT > 0.0)
   AND ((M[1].Counts = StillCount[1]) OR (M[2].Counts = StillCount[2]) OR (M[3].Counts = StillCount[3])) THEN
    FOR I := 1 TO 3 DO
        Qdd[I] := (Qd[I] - QdPrev[I]) / CycT;
    END_FOR;
    Dyn := F_DeltaDynJoint(Group.Config.Geo, Group.Config.CtrlMass, Q, Qd, Qdd);
    ModelOk := Dyn.Error = KinOk;
END_IF;
QdPrev := Qd;
FOR I := 1 TO 3 DO
    IF ModelOk THEN
        StillTorque[I] := Dyn.Total[I];
    END_IF;
    Err := QSet[I] - Q[I];
    IF Supervised AND PrevSupervised AND (M[I].Counts = StillCount[I]) THEN
        StillTravel[I] := StillTravel[I] + ABS(Err - ErrPrev[I]);
        IF ABS(TauCmd[I] - StillTorque[I]) > Group.Config.StillTorqueMax THEN
            StillTime[I] := StillTime[I] + CycT;
        END_IF;
        IF ((StillTravel[I] > Group.Config.FrozenTravelMax) OR (StillTime[I] > Group.Config.StillTorqueTime))
           AND (Fail = MotionOk) THEN
            Fail := ErrEncoderImplausible;
            FailAxis := I;
        END_IF;
    ELSE
        StillCount[I] := M[I].Counts;
        StillTravel[I] := 0.0;
        StillTorque[I] := TauCmd[I];  (* reference torque until homed *)
        StillTime[I] := 0.0;
    END_IF;
    ErrPrev[I] := Err;
END_FOR;
PrevSupervised := Supervised;

(* ----------------------------------------------------- 7. safety stage *)
TorqueOff := EStop OR (Fail <> MotionOk) OR (Group.State = GroupErrorStop)
    OR (Group.State = GroupDisabled) OR (Group.Ctrl = CtrlOff) OR NOT AllEnabled;
Safety(TorqueOff := TorqueOff, TorqueIn := TauCmd, TorqueMax := Group.Config.TorqueMax);
IF Safety.NotFinite AND (Fail = MotionOk) AND NOT TorqueOff THEN
    Fail := ErrTorqueNotFinite;
END_IF;

(* ----------------------------------------------- 8. enter GroupErrorStop *)
IF (Fail <> MotionOk) AND (Group.State <> GroupErrorStop) THEN
    Group.State := GroupErrorStop;
    Group.ErrorID := Fail;
    Group.ErrorAxis := FailAxis;
    IF (FailAxis >= 1) AND (FailAxis <= 3) THEN
        Group.DriveError := M[FailAxis].ErrorCode;
        IF (M[FailAxis].ErrorCode AND WORD#16#FF00) = WORD#16#7300 THEN
            (* CiA 402 error code 0x73xx, a sensor (encoder) fault: the reference is lost *)
            Group.Homed := FALSE;
        END_IF;
    ELSE
        Group.DriveError := WORD#0;
    END_IF;
    IF Group.ActiveSeq <> 0 THEN
        Group.FailSeq := Group.ActiveSeq;
        Group.FailID := Fail;
        Group.ActiveSeq := 0;
    END_IF;
    IF (Motion = MoSearch) OR (Fail = ErrFollowingError) OR (Fail = ErrEncoderImplausible) THEN
        (* the measured joints and the mechanism disagree (lost pulses, a dead
           encoder, a slip): the reference is not trusted, FB_GroupHome searches again *)
        Group.Homed := FALSE;
    END_IF;
    Motion := MoIdle;
    StopReq := FALSE;
    ResetActive := FALSE;
    DriveEnable := FALSE;
    Group.Ready := FALSE;
    Group.Ctrl := CtrlOff;
    Ctc(Enable := FALSE);
    Cascade(Enable := FALSE);
    Safety(TorqueOff := TRUE, TorqueIn := TauCmd, TorqueMax := Group.Config.TorqueMax);
    TorqueOff := TRUE;
END_IF;

(* ------------------------------------------------------------ 9. drives *)
Drive1(Enable := DriveEnable, QuickStop := EStop OR ((Group.State = GroupErrorStop) AND NOT ResetActive),
       FaultReset := ResetActive, ArmProbe := Home1.ArmProbe, TorqueCmd := Safety.Torque[1], In := In1,
       Scaling := Group.Config.Scaling, RefCount := RefCount[1], RefAngle := RefAngle[1],
       CycleTime := CycT, EnableTimeout := Group.Config.EnableTimeout);
Drive2(Enable := DriveEnable, QuickStop := EStop OR ((Group.State = GroupErrorStop) AND NOT ResetActive),
       FaultReset := ResetActive, ArmProbe := Home2.ArmProbe, TorqueCmd := Safety.Torque[2], In := In2,
       Scaling := Group.Config.Scaling, RefCount := RefCount[2], RefAngle := RefAngle[2],
       CycleTime := CycT, EnableTimeout := Group.Config.EnableTimeout);
Drive3(Enable := DriveEnable, QuickStop := EStop OR ((Group.State = GroupErrorStop) AND NOT ResetActive),
       FaultReset := ResetActive, ArmProbe := Home3.ArmProbe, TorqueCmd := Safety.Torque[3], In := In3,
       Scaling := Group.Config.Scaling, RefCount := RefCount[3], RefAngle := RefAngle[3],
       CycleTime := CycT, EnableTimeout := Group.Config.EnableTimeout);
Out1 := Drive1.Out;
Out2 := Drive2.Out;
Out3 := Drive3.Out;
IF TorqueOff THEN
    Out1.TargetTorque := 0;
    Out2.TargetTorque := 0;
    Out3.TargetTorque := 0;
END_IF;
TauPrev := Safety.Torque;

(* ------------------------------------------------------------ 10. status *)
Group.EStop := EStop;
Group.PowerOn := AllEnabled AND (Group.State <> GroupDisabled)
    AND (Group.State <> GroupErrorStop);
Group.Q := Q;
Group.Qd := Qd;
Group.CmdQ := QSet;
Group.CmdPos := XSet;
Group.Torque := Safety.Torque;
Group.Standstill := (Motion = MoIdle);
CASE Group.State OF
    GroupDisabled:
        IF Group.PowerRequest THEN
            Group.Phase := PhaseEnabling;
        ELSE
            Group.Phase := PhasePowerUp;
        END_IF;
    GroupStandby:
        IF Group.Ready THEN
            Group.Phase := PhaseReady;
        ELSE
            Group.Phase := PhaseJointHold;
        END_IF;
    GroupHoming:
        IF Motion = MoOrigin THEN
            Group.Phase := PhaseToOrigin;
        ELSIF (Home1.Stage >= 3) OR (Home2.Stage >= 3) OR (Home3.Stage >= 3) THEN
            Group.Phase := PhaseHomingIndex;
        ELSE
            Group.Phase := PhaseHomingSearch;
        END_IF;
    GroupMoving:
        IF Motion = MoJog THEN
            Group.Phase := PhaseManual;
        ELSIF Motion = MoPlan THEN
            Group.Phase := PhasePlanning;
        ELSE
            Group.Phase := PhaseAuto;
        END_IF;
    GroupStopping:
        Group.Phase := PhaseStopping;
    GroupErrorStop:
        IF ResetActive THEN
            Group.Phase := PhaseResetting;
        ELSIF Group.ErrorID = ErrEStop THEN
            Group.Phase := PhaseEStop;
        ELSE
            Group.Phase := PhaseFault;
        END_IF;
END_CASE;
END_FUNCTION_BLOCK
