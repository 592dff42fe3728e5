(* ===========================================================================
   FB_GroupStop - controlled stop of the group (PLCopen MC_GroupStop): the
   rising edge of Execute aborts the running command (its block shows
   CommandAborted) and brakes the motion ON its path (pick-and-place,
   return to the origin: FB_TimeScale within StopTime; jog and homing: their
   own ramps).  Done at rest; the group stays in GroupStopping (every other
   command refused) while Execute stays TRUE, then returns to GroupStandby.
   Accepted in GroupStandby, GroupHoming, GroupMoving and GroupStopping;
   refused in GroupDisabled (ErrNotPowered) and GroupErrorStop
   (ErrGroupErrorStop); StopTime outside [0, StopTimeMax] or not finite:
   ErrInvalidParameter.  StopTime = 0: the configured default.
   =========================================================================== *)
FUNCTION_BLOCK FB_GroupStop
VAR_IN_OUT
    AxesGroup : ST_AxesGroup;  (* the group *)
END_VAR
VAR_INPUT
    Execute  : BOOL;   (* rising edge: stop; held TRUE: keep the group in GroupStopping, - *)
    StopTime : LREAL;  (* time to brake from full path speed (0 = default), s *)
END_VAR
VAR_OUTPUT
    Done           : BOOL;           (* at rest, - *)
    Busy           : BOOL;           (* braking, - *)
    Active         : BOOL;           (* the group executes this command, - *)
    CommandAborted : BOOL;           (* aborted by another stop or power off, - *)
    Error          : BOOL;           (* refused or failed, - *)
    ErrorID        : E_MotionError;  (* reason of Error, - *)
END_VAR
VAR
    Trig    : R_TRIG;
    Tracker : FB_GroupCmdTracker;
    Cmd     : ST_GroupCommand;
    Res     : E_MotionError;
    Holding : BOOL;  (* this block drives AxesGroup.StopHold, - *)
END_VAR

Trig(CLK := Execute);
IF Trig.Q THEN
    Res := F_CmdStateError(CmdStop, JogJoint, AxesGroup.State,
                           AxesGroup.Homed, AxesGroup.Ready, AxesGroup.EStop);
    IF (Res = MotionOk) AND NOT (F_IsFiniteBounded(StopTime, 1.0E6) AND (StopTime >= 0.0)
            AND (StopTime <= AxesGroup.Config.StopTimeMax)) THEN
        Res := ErrInvalidParameter;
    END_IF;
    Cmd.Kind := CmdStop;
    Cmd.StopTime := StopTime;
    Tracker(AxesGroup := AxesGroup, Execute := Execute, Post := Res = MotionOk,
            Reject := Res <> MotionOk, RejectID := Res, Cmd := Cmd);
ELSE
    Tracker(AxesGroup := AxesGroup, Execute := Execute, Post := FALSE, Reject := FALSE);
END_IF;
IF Tracker.Busy OR Tracker.Done THEN
    AxesGroup.StopHold := Execute;
    Holding := TRUE;
ELSIF Holding THEN
    (* released, unless a newer command (e.g. another stop) owns StopHold now *)
    IF AxesGroup.CmdSeq = Tracker.Seq THEN
        AxesGroup.StopHold := FALSE;
    END_IF;
    Holding := FALSE;
END_IF;
Done := Tracker.Done;
Busy := Tracker.Busy;
Active := Tracker.Active;
CommandAborted := Tracker.CommandAborted;
Error := Tracker.Error;
ErrorID := Tracker.ErrorID;
END_FUNCTION_BLOCK
