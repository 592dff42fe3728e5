(* ===========================================================================
   FB_MovePickPlace - the automatic pick-and-place cycle (thesis 3.4, 5.4):
   in GroupStandby with the group Ready, the rising edge of Execute latches
   the inputs and, once validated, the group (GroupMoving) requests the
   time-optimal plan of both strokes from the planning task
   (FB_TimeOptimalPickPlace), moves straight to P1 and runs Cycles round
   trips P1 -> P2 -> P1 on the ellipse with lift Height, the modified sine
   and a Dwell at each end (FB_PickPlaceCycle).  MotionTime = 0: the
   time-optimal T and Af; MotionTime > 0: that T with Af = 0.5, refused
   (ErrPeriodTooShort) if shorter than the torque limit allows.
   Validation at the rising edge (Error, nothing posted, the robot keeps
   what it does): state (F_CmdStateError), then F_CheckPickPlace (NaN,
   height, period, dwell, cycles, point distance, workspace, singularity
   of both points, the path and the approach).  Done after Cycles round
   trips (never with Cycles = 0); FB_GroupStop aborts it (CommandAborted)
   and brakes on the path.
   =========================================================================== *)
FUNCTION_BLOCK FB_MovePickPlace
VAR_IN_OUT
    AxesGroup : ST_AxesGroup;  (* the group *)
END_VAR
VAR_INPUT
    Execute    : BOOL;     (* rising edge: latch and start, - *)
    P1         : ST_Vec3;  (* pick point, m *)
    P2         : ST_Vec3;  (* place point, m *)
    Height     : LREAL;    (* lift of the elliptical path, m *)
    MotionTime : LREAL;    (* one stroke, s (0 = time-optimal) *)
    Dwell      : LREAL;    (* rest at each end, s *)
    Cycles     : DINT;     (* round trips (0 = until stopped), - *)
END_VAR
VAR_OUTPUT
    Done           : BOOL;           (* all round trips made, - *)
    Busy           : BOOL;           (* planning or moving, - *)
    Active         : BOOL;           (* the group executes this command, - *)
    CommandAborted : BOOL;           (* aborted (FB_GroupStop, power off), - *)
    Error          : BOOL;           (* refused or failed, - *)
    ErrorID        : E_MotionError;  (* reason of Error, - *)
    CyclesDone     : DINT;           (* round trips completed, - *)
END_VAR
VAR
    Trig    : R_TRIG;
    Tracker : FB_GroupCmdTracker;
    Cmd     : ST_GroupCommand;
    Res     : E_MotionError;
END_VAR

Trig(CLK := Execute);
IF Trig.Q THEN
    Res := F_CmdStateError(CmdMovePickPlace, JogJoint, AxesGroup.State,
                           AxesGroup.Homed, AxesGroup.Ready, AxesGroup.EStop);
    IF Res = MotionOk THEN
        Res := F_CheckPickPlace(AxesGroup.Config, AxesGroup.CmdPos, P1, P2, Height, MotionTime, Dwell, Cycles);
    END_IF;
    Cmd.Kind := CmdMovePickPlace;
    Cmd.P1 := P1;
    Cmd.P2 := P2;
    Cmd.Height := Height;
    Cmd.MotionTime := MotionTime;
    Cmd.Dwell := Dwell;
    Cmd.Cycles := Cycles;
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
IF Tracker.Busy OR Tracker.Done THEN
    CyclesDone := AxesGroup.CyclesDone;
END_IF;
END_FUNCTION_BLOCK
