(* ===========================================================================
   FB_GroupCmdTracker - the PLCopen output logic shared by the Execute
   blocks of the group (FB_GroupHome, FB_GroupStop, FB_GroupReset,
   FB_MovePickPlace, FB_Jog).  The owner detects the rising edge of Execute,
   validates, and calls this block with Post (accepted: the command goes
   into the group mailbox) or Reject (refused with RejectID: nothing is
   posted, the group keeps what it does).  Afterwards the block follows the
   kernel's answers (ST_AxesGroup): DoneSeq -> Done, RejectSeq / FailSeq ->
   Error, ActiveSeq = own number -> Active, taken but no longer active ->
   CommandAborted (another command took over, or the power went off).
   PLCopen Part 1: Busy, Done, Error and CommandAborted are exclusive; Done,
   Error and CommandAborted are held while Execute stays TRUE and for one
   call after Execute is seen FALSE (one call only when Execute was already
   FALSE); a falling Execute does not cancel a running command.
   =========================================================================== *)
FUNCTION_BLOCK FB_GroupCmdTracker
VAR_IN_OUT
    AxesGroup : ST_AxesGroup;  (* the group *)
END_VAR
VAR_INPUT
    Execute  : BOOL;             (* the owner's Execute, - *)
    Post     : BOOL;             (* TRUE for one call: post Cmd, - *)
    Reject   : BOOL;             (* TRUE for one call: refuse with RejectID, - *)
    RejectID : E_MotionError;    (* reason of the refusal, - *)
    Cmd      : ST_GroupCommand;  (* command to post *)
END_VAR
VAR_OUTPUT
    Busy           : BOOL;           (* posted, not finished, - *)
    Active         : BOOL;           (* the kernel executes this command, - *)
    Done           : BOOL;           (* finished, - *)
    Error          : BOOL;           (* refused or failed, - *)
    CommandAborted : BOOL;           (* aborted by another command or power off, - *)
    ErrorID        : E_MotionError;  (* reason of Error, - *)
    Seq            : UDINT;          (* mailbox number of the command, - *)
END_VAR
VAR
    Result   : INT;   (* 0 idle, 1 busy, 2 done, 3 error, 4 aborted *)
    ShownLow : BOOL;  (* result shown once with Execute FALSE, - *)
END_VAR

IF Post THEN
    AxesGroup.CmdSeq := AxesGroup.CmdSeq + 1;
    IF AxesGroup.CmdSeq = 0 THEN
        AxesGroup.CmdSeq := 1;   (* 0 means "none" in the answers *)
    END_IF;
    Seq := AxesGroup.CmdSeq;
    AxesGroup.Cmd := Cmd;
    Result := 1;
    ErrorID := MotionOk;
    ShownLow := FALSE;
ELSIF Reject THEN
    Result := 3;
    ErrorID := RejectID;
    ShownLow := NOT Execute;
ELSIF Result = 1 THEN
    IF AxesGroup.DoneSeq = Seq THEN
        Result := 2;
    ELSIF AxesGroup.RejectSeq = Seq THEN
        Result := 3;
        ErrorID := AxesGroup.RejectID;
    ELSIF AxesGroup.FailSeq = Seq THEN
        Result := 3;
        ErrorID := AxesGroup.FailID;
    ELSIF AxesGroup.ActiveSeq = Seq THEN
        Result := 1;
    ELSIF F_SeqReached(AxesGroup.TakenSeq, Seq) THEN
        Result := 4;
    END_IF;
    IF Result <> 1 THEN
        ShownLow := NOT Execute;
    END_IF;
ELSIF Result > 1 THEN
    IF NOT Execute THEN
        IF ShownLow THEN
            Result := 0;
        ELSE
            ShownLow := TRUE;
        END_IF;
    END_IF;
END_IF;

Busy := Result = 1;
Active := Busy AND (AxesGroup.ActiveSeq = Seq);
Done := Result = 2;
Error := Result = 3;
CommandAborted := Result = 4;
IF NOT Error THEN
    ErrorID := MotionOk;
END_IF;
END_FUNCTION_BLOCK
