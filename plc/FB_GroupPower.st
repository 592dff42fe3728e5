(* ===========================================================================
   FB_GroupPower - power of the axes group (PLCopen MC_Power behaviour on the
   group; fig. 4-6 "drives enabled").  Enable is level-triggered: TRUE asks
   FB_DeltaGroup to run the CiA 402 enable sequence on the three drives
   (shutdown -> switch on -> enable operation) and to hold the joints with
   the single-axis PID; FALSE disables the drives (torque off) from any
   state but GroupErrorStop, which only FB_GroupReset leaves.
   Status: powered (all drives in Operation enabled, group operational);
   Busy: enabling; Error: the group stopped on a drive problem
   (ErrDriveFault, ErrDriveEnableTimeout, ErrDriveDisabled) while Enable.
   =========================================================================== *)
FUNCTION_BLOCK FB_GroupPower
VAR_IN_OUT
    AxesGroup : ST_AxesGroup;  (* the group *)
END_VAR
VAR_INPUT
    Enable : BOOL;  (* TRUE: power on, FALSE: power off, - *)
END_VAR
VAR_OUTPUT
    Status  : BOOL;           (* the drives are powered and the group operational, - *)
    Valid   : BOOL;           (* the outputs are valid (Enable TRUE), - *)
    Busy    : BOOL;           (* enable sequence running, - *)
    Error   : BOOL;           (* drive problem while Enable, - *)
    ErrorID : E_MotionError;  (* its reason, - *)
END_VAR

AxesGroup.PowerRequest := Enable;
Status := AxesGroup.PowerOn;
Valid := Enable;
Busy := Enable AND NOT Status AND (AxesGroup.State = GroupDisabled);
Error := Enable AND (AxesGroup.State = GroupErrorStop)
    AND ((AxesGroup.ErrorID = ErrDriveFault)
         OR (AxesGroup.ErrorID = ErrDriveEnableTimeout)
         OR (AxesGroup.ErrorID = ErrDriveDisabled));
IF Error THEN
    ErrorID := AxesGroup.ErrorID;
ELSE
    ErrorID := MotionOk;
END_IF;
END_FUNCTION_BLOCK
