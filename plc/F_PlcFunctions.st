(* ===========================================================================
   F_PlcFunctions.st - functions of the PLC application: CiA 402 decoding
   and scaling, the mailbox sequence comparison, the default configuration
   and the command validation (workspace, singularity, limits).
   =========================================================================== *)

(* F_Cia402State - drive state shown by a statusword 0x6041 (CiA 402 masks
   0x4F / 0x6F).  A pattern that matches no state reads Cia402NotReady. *)
FUNCTION F_Cia402State : E_Cia402State
VAR_INPUT
    Statusword : WORD;  (* 0x6041, - *)
END_VAR
VAR
    M4F : WORD;  (* Statusword AND 16#4F, - *)
    M6F : WORD;  (* Statusword AND 16#6F, - *)
END_VAR
M4F := Statusword AND WORD#16#004F;
M6F := Statusword AND WORD#16#006F;
IF M4F = WORD#16#0008 THEN
    F_Cia402State := Cia402Fault;
ELSIF M4F = WORD#16#000F THEN
    F_Cia402State := Cia402FaultReactionActive;
ELSIF M4F = WORD#16#0040 THEN
    F_Cia402State := Cia402SwitchOnDisabled;
ELSIF M6F = WORD#16#0021 THEN
    F_Cia402State := Cia402ReadyToSwitchOn;
ELSIF M6F = WORD#16#0023 THEN
    F_Cia402State := Cia402SwitchedOn;
ELSIF M6F = WORD#16#0027 THEN
    F_Cia402State := Cia402OperationEnabled;
ELSIF M6F = WORD#16#0007 THEN
    F_Cia402State := Cia402QuickStopActive;
ELSE
    F_Cia402State := Cia402NotReady;
END_IF;
END_FUNCTION

(* F_TorqueToPermille - 0x6071 target torque of a joint torque: per mille of
   the rated torque, limited to +/-MaxPermille (and to the INT range).  A
   non-finite torque or an unusable scaling gives 0 (never a NaN-derived
   value on the bus). *)
FUNCTION F_TorqueToPermille : INT
VAR_INPUT
    Torque  : LREAL;           (* joint torque, N*m *)
    Scaling : ST_AxisScaling;  (* rated torque and limit *)
END_VAR
VAR
    P    : LREAL;  (* per mille *)
    PMax : LREAL;  (* limit, per mille *)
END_VAR
IF NOT (F_IsFiniteBounded(Torque, 1.0E6) AND F_IsFiniteBounded(Scaling.RatedTorque, 1.0E6)
        AND (Scaling.RatedTorque > 0.0) AND F_IsFiniteBounded(Scaling.MaxPermille, 1.0E6)) THEN
    F_TorqueToPermille := 0;
    RETURN;
END_IF;
PMax := LIMIT(LREAL#0.0, Scaling.MaxPermille, LREAL#32767.0);
P := LIMIT(-PMax, Torque / Scaling.RatedTorque * 1000.0, PMax);
F_TorqueToPermille := LREAL_TO_INT(P);
END_FUNCTION

(* F_JointPerCount - joint radians per encoder count:
   Direction * 2*pi / (GearRatio * CountsPerRev) (3.0 urad for 131072, 16:1) *)
FUNCTION F_JointPerCount : LREAL
VAR_INPUT
    Scaling : ST_AxisScaling;  (* encoder and reducer *)
END_VAR
VAR CONSTANT
    TwoPi : LREAL := 6.28318530717958647692;
END_VAR
IF (Scaling.GearRatio > 0.0) AND (Scaling.CountsPerRev > 0.0) THEN
    F_JointPerCount := Scaling.Direction * TwoPi / (Scaling.GearRatio * Scaling.CountsPerRev);
ELSE
    F_JointPerCount := 0.0;
END_IF;
END_FUNCTION

(* F_JointAngle - joint angle of a 0x6064 count given a reference (RefCount
   is at RefAngle).  The count difference is taken in DINT two's complement,
   so a wrap of the 32-bit counter between the two is harmless. *)
FUNCTION F_JointAngle : LREAL
VAR_INPUT
    Counts   : DINT;            (* 0x6064 position actual value, counts *)
    RefCount : DINT;            (* count of the reference, counts *)
    RefAngle : LREAL;           (* joint angle of the reference, rad *)
    Scaling  : ST_AxisScaling;  (* encoder and reducer *)
END_VAR
F_JointAngle := RefAngle + DINT_TO_LREAL(Counts - RefCount) * F_JointPerCount(Scaling);
END_FUNCTION

(* F_SeqReached - TRUE when mailbox number A is B or later (modulo 2^32) *)
FUNCTION F_SeqReached : BOOL
VAR_INPUT
    A : UDINT;  (* number to test, - *)
    B : UDINT;  (* reference, - *)
END_VAR
F_SeqReached := UDINT_TO_DINT(A - B) >= 0;
END_FUNCTION

(* F_GroupConfigThesis - the configuration of the thesis robot: geometry
   and controller model of tables 3-1 / 3-2, gains of thesis 5.2 (CTC) and
   st_lib/control (cascade), drives of section 5.1, the workspace on which
   FB_ComputedTorque's measures stay above 0.50 / 0.68 (st_lib/control). *)
FUNCTION F_GroupConfigThesis : ST_GroupConfig
VAR_INPUT
    CycleTime : LREAL;  (* period of the motion task, s (0.001: the gains are tuned for it) *)
END_VAR
VAR
    C : ST_GroupConfig;
END_VAR
C.Geo := F_DeltaGeometryThesis(1.0);
C.CtrlMass := F_DeltaMassRobot(9.81);
C.CycleTime := CycleTime;
C.Gains.CycleTime := CycleTime;
C.CtcKp := 8000.0;
C.CtcKv := 80.0;
C.CtcMinParallel := 0.1;
C.CtcMinSerial := 0.1;
C.TorqueMax := 54.537;
C.RadiusMax := 0.30;
C.ZMin := 0.60;
C.ZMax := 0.90;
C.JointMin := -0.62;
C.JointMax := 1.62;
C.MinParallel := 0.3;
C.MinSerial := 0.3;
C.HeightMin := 0.005;
C.HeightMax := 0.10;
C.MotionTimeMin := 0.1;
C.MotionTimeMax := 10.0;
C.DwellMax := 10.0;
C.PointDistMin := 0.005;
C.PathSamples := 16;
C.JerkFactor := 0.125;
C.UseFriction := TRUE;
C.PlanVelMax := 39.27;
C.PlanAccMax := 1937.5;
C.PlanMargin := 1.0E-3;
C.PlanStepsPerCall := 8;
C.PlanTimeout := 5.0;
C.ApproachVelocity := 0.1;
C.ApproachTimeMin := 0.5;
C.JogJointVelMax := 0.5;
C.JogJointAcc := 2.0;
C.JogCartVelMax := 0.25;
C.JogCartAcc := 1.0;
C.StopTimeDefault := 0.2;
C.StopTimeMax := 2.0;
C.SearchVelocity := 0.2;
C.IndexVelocity := 0.1;
C.HomingAcc := 2.0;
C.SearchRange := 3.0;
C.IndexRange := 0.6;
C.HomeIndexAngle[1] := -0.45;
C.HomeIndexAngle[2] := -0.45;
C.HomeIndexAngle[3] := -0.45;
C.UseTouchProbe := TRUE;
C.Origin := F_Vec3(0.0, 0.0, 0.700);
C.OriginJointVel := 0.2;
C.OriginTimeMin := 1.0;
C.MaxPosError := 0.02;
C.MaxJointError := 0.2;
C.StandstillVel := 0.01;
C.EnableTimeout := 1.0;
C.ResetTimeout := 2.0;
C.VelFromPosition := FALSE;
(* encoder plausibility (FB_DeltaGroup): Sanyo R2AA08075F, 6000 r/min / 16 = 39.27 rad/s
   (thesis 5.1); a drive trips on overspeed at about 1.2 x its maximum, so a count step above
   1.2 x 39.27 rad/s x 1 ms = 47 mrad (15 700 counts) in one cycle cannot be motion.  1 mrad
   (333 counts) of setpoint travel with the count standing: a live encoder moves within a
   cycle of the setpoint (CTC feedforward; any joint faster than 3 mrad/s changes its count
   every cycle); from rest the setpoint travels 1 mrad in 2 ms only at 500 rad/s^2.  A standing
   count while the torque differs by a quarter of the rated 36.358 N*m from what the measured
   motion needs (FB_DeltaGroup 6b) for 5 ms: on
   the reflected motor inertia alone (2.0733e-4 kg*m^2 * 16^2 = 0.053 kg*m^2) 9.1 N*m
   turns the joint by 1.1 mrad (360 counts) in 5 ms. *)
C.JointSpeedMax := 39.27;
C.EncoderStepFactor := 1.2;
C.FrozenTravelMax := 0.001;
C.StillTorqueMax := 9.09;
C.StillTorqueTime := 0.005;
F_GroupConfigThesis := C;
END_FUNCTION

(* F_GroupConfigValid - TRUE when the configuration can be used *)
FUNCTION F_GroupConfigValid : BOOL
VAR_INPUT
    C : ST_GroupConfig;  (* configuration *)
END_VAR
F_GroupConfigValid := (C.Geo.ActiveArm > 0.0) AND (C.Geo.PassiveArm > 0.0)
    AND F_IsFiniteBounded(C.CycleTime, 1.0) AND (C.CycleTime > 0.0)
    AND F_IsFiniteBounded(C.TorqueMax, 1.0E4) AND (C.TorqueMax > 0.0)
    AND F_IsFiniteBounded(C.RadiusMax, 10.0) AND (C.RadiusMax > 0.0)
    AND F_IsFiniteBounded(C.ZMin, 10.0) AND F_IsFiniteBounded(C.ZMax, 10.0) AND (C.ZMin < C.ZMax)
    AND F_IsFiniteBounded(C.JointMin, 10.0) AND F_IsFiniteBounded(C.JointMax, 10.0) AND (C.JointMin < C.JointMax)
    AND (C.MinParallel >= 0.0) AND (C.MinParallel < 1.0) AND (C.MinSerial >= 0.0) AND (C.MinSerial < 1.0)
    AND (C.HeightMin >= 0.0) AND (C.HeightMin <= C.HeightMax)
    AND (C.MotionTimeMin > 0.0) AND (C.MotionTimeMin <= C.MotionTimeMax)
    AND (C.PathSamples >= 2) AND (C.PathSamples <= 1000)
    AND (C.ApproachVelocity > 0.0) AND (C.JogJointVelMax > 0.0) AND (C.JogJointAcc > 0.0)
    AND (C.JogCartVelMax > 0.0) AND (C.JogCartAcc > 0.0)
    AND (C.StopTimeDefault > 0.0) AND (C.StopTimeDefault <= C.StopTimeMax)
    AND (C.SearchVelocity > 0.0) AND (C.IndexVelocity > 0.0) AND (C.HomingAcc > 0.0)
    AND (C.SearchRange > 0.0) AND (C.IndexRange > 0.0) AND (C.OriginJointVel > 0.0)
    AND (C.MaxPosError > 0.0) AND (C.MaxJointError > 0.0)
    AND F_IsFiniteBounded(C.JointSpeedMax, 1.0E4) AND (C.JointSpeedMax > 0.0)
    AND F_IsFiniteBounded(C.EncoderStepFactor, 100.0) AND (C.EncoderStepFactor >= 1.0)
    AND F_IsFiniteBounded(C.FrozenTravelMax, 10.0) AND (C.FrozenTravelMax > 0.0)
    AND F_IsFiniteBounded(C.StillTorqueMax, 1.0E4) AND (C.StillTorqueMax > 0.0)
    AND F_IsFiniteBounded(C.StillTorqueTime, 10.0) AND (C.StillTorqueTime > 0.0)
    AND (C.Scaling.RatedTorque > 0.0) AND (F_JointPerCount(C.Scaling) <> 0.0);
END_FUNCTION

(* F_CheckTaskPoint - validation of one platform position: finite, IK
   reachable (F_DeltaIk: any error but KinNotFinite is ErrTargetUnreachable),
   inside the box |xy| <= RadiusMax, ZMin <= z <= ZMax, joint angles inside
   [JointMin, JointMax], and the Jacobian's singularity measures
   (F_DeltaJacobian) at least MinParallel / MinSerial. *)
FUNCTION F_CheckTaskPoint : E_MotionError
VAR_INPUT
    C   : ST_GroupConfig;  (* limits and geometry *)
    Pos : ST_Vec3;         (* platform position, m *)
END_VAR
VAR
    Ik  : ST_IkResult;
    Jac : ST_DeltaJacobian;
    I   : INT;
END_VAR
IF NOT (F_IsFiniteBounded(Pos.X, 1.0E6) AND F_IsFiniteBounded(Pos.Y, 1.0E6) AND F_IsFiniteBounded(Pos.Z, 1.0E6)) THEN
    F_CheckTaskPoint := ErrNotFinite;
    RETURN;
END_IF;
Ik := F_DeltaIkVec(C.Geo, Pos);
IF Ik.Error = KinNotFinite THEN
    F_CheckTaskPoint := ErrNotFinite;
    RETURN;
ELSIF Ik.Error <> KinOk THEN
    F_CheckTaskPoint := ErrTargetUnreachable;
    RETURN;
END_IF;
IF (Pos.X * Pos.X + Pos.Y * Pos.Y > C.RadiusMax * C.RadiusMax) OR (Pos.Z < C.ZMin) OR (Pos.Z > C.ZMax) THEN
    F_CheckTaskPoint := ErrOutsideWorkspace;
    RETURN;
END_IF;
FOR I := 1 TO 3 DO
    IF (Ik.Theta[I] < C.JointMin) OR (Ik.Theta[I] > C.JointMax) THEN
        F_CheckTaskPoint := ErrOutsideWorkspace;
        RETURN;
    END_IF;
END_FOR;
Jac := F_DeltaJacobian(C.Geo, Ik.Theta, Pos);
IF (Jac.Error <> KinOk) OR NOT (Jac.ParallelMeasure >= C.MinParallel)
   OR NOT (Jac.SerialMeasure >= C.MinSerial) THEN
    F_CheckTaskPoint := ErrNearSingular;
    RETURN;
END_IF;
F_CheckTaskPoint := MotionOk;
END_FUNCTION

(* F_CheckEllipse - F_CheckTaskPoint at Samples + 1 equally spaced points
   (in s) of the elliptical path P1 -> P2 with lift Height (F_EllipsePoint);
   Height = 0 is the straight line.  The first error found is returned. *)
FUNCTION F_CheckEllipse : E_MotionError
VAR_INPUT
    C       : ST_GroupConfig;  (* limits and geometry *)
    P1      : ST_Vec3;         (* start, m *)
    P2      : ST_Vec3;         (* end, m *)
    Height  : LREAL;           (* lift, m *)
    Samples : INT;             (* intervals, - *)
END_VAR
VAR
    Path : ST_EllipsePath;
    Pt   : ST_PathPoint;
    K    : INT;
    N    : INT;
    Res  : E_MotionError;
END_VAR
Path := F_EllipsePathMake(P1, P2, Height);
IF Path.Error <> PlanOk THEN
    F_CheckEllipse := ErrNotFinite;
    RETURN;
END_IF;
N := MAX(Samples, INT#1);
FOR K := 0 TO N DO
    Pt := F_EllipsePoint(Path, INT_TO_LREAL(K) / INT_TO_LREAL(N));
    Res := F_CheckTaskPoint(C, Pt.Pos);
    IF Res <> MotionOk THEN
        F_CheckEllipse := Res;
        RETURN;
    END_IF;
END_FOR;
F_CheckEllipse := MotionOk;
END_FUNCTION

(* F_CheckPickPlace - validation of a pick-and-place command (without the
   group state): every input finite, Height in [HeightMin, HeightMax],
   MotionTime 0 (time-optimal) or in [MotionTimeMin, MotionTimeMax], Dwell in
   [0, DwellMax], Cycles >= 0, |P1 - P2| >= PointDistMin, both points, the
   go path (the return is the same curve) and the straight approach StartPos ->
   P1 valid (F_CheckTaskPoint / F_CheckEllipse). *)
FUNCTION F_CheckPickPlace : E_MotionError
VAR_INPUT
    C          : ST_GroupConfig;  (* limits and geometry *)
    StartPos       : ST_Vec3;         (* commanded position now (approach start), m *)
    P1         : ST_Vec3;         (* pick point, m *)
    P2         : ST_Vec3;         (* place point, m *)
    Height     : LREAL;           (* lift, m *)
    MotionTime : LREAL;           (* stroke time, s (0 = time-optimal) *)
    Dwell      : LREAL;           (* dwell, s *)
    Cycles     : DINT;            (* round trips, - *)
END_VAR
VAR
    Res : E_MotionError;
    D   : ST_Vec3;
END_VAR
IF NOT (F_IsFiniteBounded(P1.X, 1.0E6) AND F_IsFiniteBounded(P1.Y, 1.0E6) AND F_IsFiniteBounded(P1.Z, 1.0E6)
        AND F_IsFiniteBounded(P2.X, 1.0E6) AND F_IsFiniteBounded(P2.Y, 1.0E6) AND F_IsFiniteBounded(P2.Z, 1.0E6)
        AND F_IsFiniteBounded(Height, 1.0E6) AND F_IsFiniteBounded(MotionTime, 1.0E6)
        AND F_IsFiniteBounded(Dwell, 1.0E6)) THEN
    F_CheckPickPlace := ErrNotFinite;
    RETURN;
END_IF;
IF (Height < C.HeightMin) OR (Height > C.HeightMax) THEN
    F_CheckPickPlace := ErrHeightOutOfRange;
    RETURN;
END_IF;
IF (MotionTime <> 0.0) AND ((MotionTime < C.MotionTimeMin) OR (MotionTime > C.MotionTimeMax)) THEN
    F_CheckPickPlace := ErrPeriodOutOfRange;
    RETURN;
END_IF;
IF (Dwell < 0.0) OR (Dwell > C.DwellMax) THEN
    F_CheckPickPlace := ErrDwellOutOfRange;
    RETURN;
END_IF;
IF Cycles < 0 THEN
    F_CheckPickPlace := ErrInvalidParameter;
    RETURN;
END_IF;
D := F_Vec3Sub(P2, P1);
IF F_Vec3Norm(D) < C.PointDistMin THEN
    F_CheckPickPlace := ErrPointsTooClose;
    RETURN;
END_IF;
Res := F_CheckTaskPoint(C, P1);
IF Res = MotionOk THEN
    Res := F_CheckTaskPoint(C, P2);
END_IF;
IF Res = MotionOk THEN
    Res := F_CheckEllipse(C, P1, P2, Height, C.PathSamples);
END_IF;
IF (Res = MotionOk) AND (F_Vec3Norm(F_Vec3Sub(P1, StartPos)) > 1.0E-6) THEN
    Res := F_CheckEllipse(C, StartPos, P1, 0.0, C.PathSamples);
END_IF;
F_CheckPickPlace := Res;
END_FUNCTION

(* F_StateError - ErrorID of a command that needs GroupStandby when the group
   is in State (MotionOk in GroupStandby) *)
FUNCTION F_StateError : E_MotionError
VAR_INPUT
    State : E_GroupState;  (* group state, - *)
END_VAR
CASE State OF
    GroupStandby:
        F_StateError := MotionOk;
    GroupDisabled:
        F_StateError := ErrNotPowered;
    GroupErrorStop:
        F_StateError := ErrGroupErrorStop;
ELSE
    F_StateError := ErrGroupBusy;
END_CASE;
END_FUNCTION

(* F_CmdStateError - whether the group accepts a command of kind Kind now
   (PLCopen Part 4 state diagram); used by the PLCopen blocks at their
   rising edge and again by FB_DeltaGroup when it takes the command:
     CmdHome, CmdMovePickPlace, CmdJog need GroupStandby (F_StateError);
       CmdMovePickPlace also Homed and Ready (ErrNotHomed / ErrNotReady),
       a Cartesian jog Ready;
     CmdStop is accepted in Standby, Homing, Moving and Stopping;
     CmdReset only in GroupErrorStop (ErrWrongState), and not while the
       e-stop is pressed (ErrEStopActive). *)
FUNCTION F_CmdStateError : E_MotionError
VAR_INPUT
    Kind    : E_GroupCmd;    (* command, - *)
    JogMode : E_JogMode;     (* jog kind (CmdJog), - *)
    State   : E_GroupState;  (* group state, - *)
    Homed   : BOOL;          (* group referenced, - *)
    Ready   : BOOL;          (* computed torque at a known pose, - *)
    EStop   : BOOL;          (* e-stop pressed, - *)
END_VAR
VAR
    Res : E_MotionError;
END_VAR
CASE Kind OF
    CmdHome:
        Res := F_StateError(State);
    CmdMovePickPlace:
        Res := F_StateError(State);
        IF Res = MotionOk THEN
            IF NOT Homed THEN
                Res := ErrNotHomed;
            ELSIF NOT Ready THEN
                Res := ErrNotReady;
            END_IF;
        END_IF;
    CmdJog:
        Res := F_StateError(State);
        IF (Res = MotionOk) AND (JogMode = JogCartesian) THEN
            IF NOT Homed THEN
                Res := ErrNotHomed;
            ELSIF NOT Ready THEN
                Res := ErrNotReady;
            END_IF;
        END_IF;
    CmdStop:
        IF State = GroupDisabled THEN
            Res := ErrNotPowered;
        ELSIF State = GroupErrorStop THEN
            Res := ErrGroupErrorStop;
        ELSE
            Res := MotionOk;
        END_IF;
    CmdReset:
        IF State <> GroupErrorStop THEN
            Res := ErrWrongState;
        ELSIF EStop THEN
            Res := ErrEStopActive;
        ELSE
            Res := MotionOk;
        END_IF;
ELSE
    Res := ErrWrongState;
END_CASE;
F_CmdStateError := Res;
END_FUNCTION
