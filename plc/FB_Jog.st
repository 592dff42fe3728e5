(* ===========================================================================
   FB_Jog - manual jog (HMI "manual", fig. 4-8): in GroupStandby, the rising
   edge of Execute latches Mode, Axis and Velocity and the group
   (GroupMoving) ramps to Velocity while Execute stays TRUE, then ramps to 0
   when it falls; Done at rest.  JogJoint moves one joint (rad/s; allowed
   before homing, under the single-axis PID, never further into an active
   limit switch, within [JointMin, JointMax] once homed); JogCartesian moves
   the platform along x / y / z (m/s; needs Ready).  The jog holds at the
   first setpoint that would leave the workspace or come near a singular
   pose (AtLimit) instead of failing.
   Validation at the rising edge: state (F_CmdStateError), Axis 1..3
   (ErrInvalidAxis), Velocity finite (ErrNotFinite), 0 < |Velocity| <= the
   jog limit (ErrVelocityOutOfRange).  FB_GroupStop aborts it.
   =========================================================================== *)
FUNCTION_BLOCK FB_Jog
VAR_IN_OUT
    AxesGroup : ST_AxesGroup;  (* the group *)
END_VAR
VAR_INPUT
    Execute  : BOOL;       (* rising edge: start; TRUE: keep jogging, - *)
    Mode     : E_JogMode;  (* joint or Cartesian, - *)
    Axis     : INT;        (* joint 1..3, or x / y / z = 1 / 2 / 3, - *)
    Velocity : LREAL;      (* signed jog velocity, rad/s (joint) or m/s (Cartesian) *)
END_VAR
VAR_OUTPUT
    Done           : BOOL;           (* at rest after Execute fell, - *)
    Busy           : BOOL;           (* jogging, - *)
    Active         : BOOL;           (* the group executes this command, - *)
    CommandAborted : BOOL;           (* aborted (FB_GroupStop, power off), - *)
    Error          : BOOL;           (* refused or failed, - *)
    ErrorID        : E_MotionError;  (* reason of Error, - *)
    AtLimit        : BOOL;           (* held at a limit, - *)
END_VAR
VAR
    Trig    : R_TRIG;
    Tracker : FB_GroupCmdTracker;
    Cmd     : ST_GroupCommand;
    Res     : E_MotionError;
    VMax    : LREAL;  (* jog limit, rad/s or m/s *)
END_VAR

Trig(CLK := Execute);
IF Trig.Q THEN
    Res := F_CmdStateError(CmdJog, Mode, AxesGroup.State,
                           AxesGroup.Homed, AxesGroup.Ready, AxesGroup.EStop);
    IF Mode = JogCartesian THEN
        VMax := AxesGroup.Config.JogCartVelMax;
    ELSE
        VMax := AxesGroup.Config.JogJointVelMax;
    END_IF;
    IF Res = MotionOk THEN
        IF (Axis < 1) OR (Axis > 3) THEN
            Res := ErrInvalidAxis;
        ELSIF NOT F_IsFiniteBounded(Velocity, 1.0E6) THEN
            Res := ErrNotFinite;
        ELSIF (Velocity = 0.0) OR (ABS(Velocity) > VMax) THEN
            Res := ErrVelocityOutOfRange;
        END_IF;
    END_IF;
    Cmd.Kind := CmdJog;
    Cmd.JogMode := Mode;
    Cmd.JogAxis := Axis;
    Cmd.JogVelocity := Velocity;
    IF Res = MotionOk THEN
        AxesGroup.JogHold := Execute;
    END_IF;
    Tracker(AxesGroup := AxesGroup, Execute := Execute, Post := Res = MotionOk,
            Reject := Res <> MotionOk, RejectID := Res, Cmd := Cmd);
ELSE
    Tracker(AxesGroup := AxesGroup, Execute := Execute, Post := FALSE, Reject := FALSE);
    IF Tracker.Busy THEN
        AxesGroup.JogHold := Execute;
    END_IF;
END_IF;
Done := Tracker.Done;
Busy := Tracker.Busy;
Active := Tracker.Active;
CommandAborted := Tracker.CommandAborted;
Error := Tracker.Error;
ErrorID := Tracker.ErrorID;
AtLimit := Tracker.Busy AND AxesGroup.AtLimit;
END_FUNCTION_BLOCK
