(* ===========================================================================
   FB_GroupHome - homing of the group (PLCopen MC_GroupHome; fig. 4-6): in
   GroupStandby, the rising edge of Execute starts (GroupHoming) the
   reference search of every arm (negative limit switch, back to the index,
   offset applied; skipped when already homed unless ForceSearch), the
   joint-space move to the robot origin [0, 0, 0.700] m and the switch to
   computed torque.  Done: at the origin, Ready.  Also the "return to
   origin" of the HMI (fig. 4-8) once homed.  Refused (Error, nothing
   changes) in any other state: ErrNotPowered, ErrGroupErrorStop,
   ErrGroupBusy.  FB_GroupStop aborts it (CommandAborted); a fault ends it
   with Error.
   =========================================================================== *)
FUNCTION_BLOCK FB_GroupHome
VAR_IN_OUT
    AxesGroup : ST_AxesGroup;  (* the group *)
END_VAR
VAR_INPUT
    Execute     : BOOL;  (* rising edge: start, - *)
    ForceSearch : BOOL;  (* repeat the switch / index search when already homed, - *)
END_VAR
VAR_OUTPUT
    Done           : BOOL;           (* at the origin under computed torque, - *)
    Busy           : BOOL;           (* running, - *)
    Active         : BOOL;           (* the group executes this command, - *)
    CommandAborted : BOOL;           (* aborted (FB_GroupStop, power off), - *)
    Error          : BOOL;           (* refused or failed, - *)
    ErrorID        : E_MotionError;  (* reason of Error, - *)
END_VAR
VAR
    Trig    : R_TRIG;
    Tracker : FB_GroupCmdTracker;
    Cmd     : ST_GroupCommand;
    Res     : E_MotionError;
END_VAR

Trig(CLK := Execute);
IF Trig.Q THEN
    Res := F_CmdStateError(CmdHome, JogJoint, AxesGroup.State,
                           AxesGroup.Homed, AxesGroup.Ready, AxesGroup.EStop);
    Cmd.Kind := CmdHome;
    Cmd.ForceSearch := ForceSearch;
    Tracker(AxesGroup := AxesGroup, Execute := Execute, Post := Res = MotionOk,
            Reject := Res <> MotionOk, RejectID := Res, Cmd := Cmd);
ELSE
    Tracker(AxesGroup := AxesGroup, Execute := Execute, Post := FALSE, Reject := FALSE);
END_IF;
Done := Tracker.Done;
Busy := Tracker.Busy;
Active := Tracker.Active;
CommandAborted := Tracker.CommandAborted;
Error := Tracker.Error;
ErrorID := Tracker.ErrorID;
END_FUNCTION_BLOCK
