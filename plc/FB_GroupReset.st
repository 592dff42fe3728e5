(* ===========================================================================
   FB_GroupReset - leaves GroupErrorStop (PLCopen MC_GroupReset): resets the
   drive faults (CiA 402 fault reset, bit 7 edge), releases the quick stop
   and, when FB_GroupPower is enabled, runs the enable sequence again; Done
   in GroupStandby (joints held by the single-axis PID; homed is kept unless
   the reference was lost, Ready is not: FB_GroupHome returns to the
   origin) or, without power, in GroupDisabled.  Only accepted in
   GroupErrorStop (else ErrWrongState) and with the e-stop released (else
   ErrEStopActive); Error ErrResetFailed when a drive stays in Fault.
   =========================================================================== *)
FUNCTION_BLOCK FB_GroupReset
VAR_IN_OUT
    AxesGroup : ST_AxesGroup;  (* the group *)
END_VAR
VAR_INPUT
    Execute : BOOL;  (* rising edge: reset, - *)
END_VAR
VAR_OUTPUT
    Done    : BOOL;           (* the group left GroupErrorStop, - *)
    Busy    : BOOL;           (* resetting, - *)
    Error   : BOOL;           (* refused or failed, - *)
    ErrorID : E_MotionError;  (* reason of Error, - *)
END_VAR
VAR
    Trig    : R_TRIG;
    Tracker : FB_GroupCmdTracker;
    Cmd     : ST_GroupCommand;
    Res     : E_MotionError;
END_VAR

Trig(CLK := Execute);
IF Trig.Q THEN
    Res := F_CmdStateError(CmdReset, JogJoint, AxesGroup.State,
                           AxesGroup.Homed, AxesGroup.Ready, AxesGroup.EStop);
    Cmd.Kind := CmdReset;
    Tracker(AxesGroup := AxesGroup, Execute := Execute, Post := Res = MotionOk,
            Reject := Res <> MotionOk, RejectID := Res, Cmd := Cmd);
ELSE
    Tracker(AxesGroup := AxesGroup, Execute := Execute, Post := FALSE, Reject := FALSE);
END_IF;
Done := Tracker.Done;
Busy := Tracker.Busy;
Error := Tracker.Error;
ErrorID := Tracker.ErrorID;
END_FUNCTION_BLOCK
