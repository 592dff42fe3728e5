(* ===========================================================================
   FB_JointCascade - single-axis cascade of one joint (thesis section 5.2):
   a position loop P whose output, plus an optional velocity feedforward, is
   the setpoint of a velocity loop PID (FB_Pid, positional form, derivative
   on the measured velocity) whose output is the joint torque:
       VelCmd = LIMIT(-VelMax, PosKp*(PosDes - Pos) + VelFf, VelMax)
       Torque = LIMIT(-TorqueMax, PID(VelCmd - Vel) + TorqueFf, TorqueMax)
   Gains in SI at the joint side (ST_JointCascadeGains; tuning procedure in
   st_lib/control/README.md).  The thesis's single-axis scheme has
   VelFf = TorqueFf = 0; both are offered for the caller's use.
   Bumpless enable: the first enabled cycle outputs TrackTorque (the torque
   applied until then, e.g. the holding torque of the previous controller).
   Errors (latched until Enable falls, Torque = SafeTorque limited, or 0 when
   SafeTorque is not finite): CtrlInvalidParameter (a gain, limit or period out of
   range), CtrlNotFiniteInput (a setpoint or measurement NaN / ABS > 1.0E6) and the
   errors of the velocity-loop PID.  Enable = FALSE: Torque = 0.
   =========================================================================== *)
FUNCTION_BLOCK FB_JointCascade
VAR_INPUT
    Enable      : BOOL;                  (* TRUE: control; rising edge: bumpless start at TrackTorque, - *)
    PosDes      : LREAL;                 (* desired joint angle, rad *)
    VelFf       : LREAL;                 (* velocity feedforward (0 in the thesis scheme), rad/s *)
    TorqueFf    : LREAL;                 (* torque feedforward (0 in the thesis scheme), N*m *)
    Pos         : LREAL;                 (* measured joint angle, rad *)
    Vel         : LREAL;                 (* measured joint velocity, rad/s *)
    Gains       : ST_JointCascadeGains;  (* loop gains and limits (SI, see the type) *)
    TrackTorque : LREAL;                 (* torque of the enabling cycle (bumpless start), N*m *)
    SafeTorque  : LREAL;                 (* torque after an error, N*m *)
END_VAR
VAR_OUTPUT
    Valid     : BOOL;         (* Torque is the control law's output, - *)
    Busy      : BOOL;         (* enabled and not in error, - *)
    Error     : BOOL;         (* error latched until Enable falls, - *)
    ErrorID   : E_CtrlError;  (* reason of Error, - *)
    Torque    : LREAL;        (* joint torque command, N*m *)
    VelCmd    : LREAL;        (* velocity-loop setpoint, rad/s *)
    PosErr    : LREAL;        (* PosDes - Pos, rad *)
    Saturated : BOOL;         (* velocity command or torque limited in this cycle, - *)
END_VAR
VAR
    VelLoop : FB_Pid;  (* velocity loop *)
END_VAR
VAR_TEMP
    Unlim   : LREAL;  (* unlimited velocity command, rad/s *)
    ParamOk : BOOL;   (* gains valid, - *)
    Safe    : LREAL;  (* safe torque, N*m *)
    VelSat  : BOOL;   (* velocity command limited, - *)
END_VAR

IF NOT Enable THEN
    VelLoop(Enable := FALSE);
    Valid := FALSE;
    Busy := FALSE;
    Error := FALSE;
    ErrorID := CtrlOk;
    Torque := 0.0;
    VelCmd := 0.0;
    PosErr := 0.0;
    Saturated := FALSE;
    RETURN;
END_IF;

ParamOk := F_IsFiniteBounded(Gains.PosKp, 1.0E9) AND (Gains.PosKp >= 0.0)
    AND F_IsFiniteBounded(Gains.VelMax, 1.0E6) AND (Gains.VelMax > 0.0)
    AND F_IsFiniteBounded(Gains.TorqueMax, 1.0E6) AND (Gains.TorqueMax > 0.0);
IF F_IsFiniteBounded(SafeTorque, 1.0E6) THEN
    Safe := SafeTorque;
    IF ParamOk THEN
        Safe := LIMIT(-Gains.TorqueMax, Safe, Gains.TorqueMax);
    END_IF;
ELSE
    Safe := 0.0;
END_IF;

IF NOT Error THEN
    IF NOT ParamOk THEN
        Error := TRUE;
        ErrorID := CtrlInvalidParameter;
    ELSIF NOT (F_IsFiniteBounded(PosDes, 1.0E6) AND F_IsFiniteBounded(Pos, 1.0E6)
               AND F_IsFiniteBounded(VelFf, 1.0E6)) THEN
        Error := TRUE;
        ErrorID := CtrlNotFiniteInput;
    END_IF;
END_IF;

IF NOT Error THEN
    (* position loop P *)
    PosErr := PosDes - Pos;
    Unlim := Gains.PosKp * PosErr + VelFf;
    VelCmd := LIMIT(-Gains.VelMax, Unlim, Gains.VelMax);
    VelSat := VelCmd <> Unlim;
    (* velocity loop PID (eq. 2-7) *)
    VelLoop(Enable := TRUE,
            Setpoint := VelCmd,
            Actual := Vel,
            Feedforward := TorqueFf,
            Kp := Gains.VelKp,
            Ki := Gains.VelKi,
            Kd := Gains.VelKd,
            DerivFilterTime := Gains.VelFilterTime,
            TrackingTime := Gains.AntiWindupTime,
            CycleTime := Gains.CycleTime,
            OutMin := -Gains.TorqueMax,
            OutMax := Gains.TorqueMax,
            Form := PidPositional,
            TrackValue := TrackTorque,
            SafeValue := Safe);
    IF VelLoop.Error THEN
        Error := TRUE;
        ErrorID := VelLoop.ErrorID;
    END_IF;
END_IF;

IF Error THEN
    Valid := FALSE;
    Busy := FALSE;
    Torque := Safe;
    VelCmd := 0.0;
    Saturated := FALSE;
    RETURN;
END_IF;

Torque := VelLoop.Output;
Saturated := VelSat OR VelLoop.Saturated;
Valid := TRUE;
Busy := TRUE;
END_FUNCTION_BLOCK

(* ===========================================================================
   FB_DeltaCascade3 - the single-axis scheme for the three joints of the
   Delta robot: three named FB_JointCascade instances (Axis1..Axis3) with the
   same gains, in joint space (the caller converts a task-space plan with
   F_DeltaIk).  An error of one axis sets Error (ErrorID of the first axis in
   error); that axis outputs SafeTorque, the others keep holding their
   setpoints (stopping them is the caller's decision).  Enable = FALSE: zero
   torque on all axes.
   =========================================================================== *)
FUNCTION_BLOCK FB_DeltaCascade3
VAR_INPUT
    Enable      : BOOL;                  (* TRUE: control all three joints, - *)
    PosDes      : T_Joint3;              (* desired joint angles, rad *)
    VelFf       : T_Joint3;              (* velocity feedforward (0 in the thesis scheme), rad/s *)
    TorqueFf    : T_Joint3;              (* torque feedforward (0 in the thesis scheme), N*m *)
    Q           : T_Joint3;              (* measured joint angles, rad *)
    Qd          : T_Joint3;              (* measured joint velocities, rad/s *)
    Gains       : ST_JointCascadeGains;  (* gains of every axis (SI, see the type) *)
    TrackTorque : T_Joint3;              (* torques of the enabling cycle (bumpless start), N*m *)
    SafeTorque  : T_Joint3;              (* torques of an axis in error, N*m *)
END_VAR
VAR_OUTPUT
    Valid     : BOOL;         (* all three torques are control law outputs, - *)
    Busy      : BOOL;         (* enabled and no axis in error, - *)
    Error     : BOOL;         (* an axis is in error (latched until Enable falls), - *)
    ErrorID   : E_CtrlError;  (* ErrorID of the first axis in error, - *)
    Torque    : T_Joint3;     (* joint torque commands, N*m *)
    PosErr    : T_Joint3;     (* PosDes - Q, rad *)
    Saturated : BOOL;         (* an axis was limited in this cycle, - *)
END_VAR
VAR
    Axis1 : FB_JointCascade;  (* joint 1 *)
    Axis2 : FB_JointCascade;  (* joint 2 *)
    Axis3 : FB_JointCascade;  (* joint 3 *)
END_VAR

Axis1(Enable := Enable, PosDes := PosDes[1], VelFf := VelFf[1], TorqueFf := TorqueFf[1],
      Pos := Q[1], Vel := Qd[1], Gains := Gains, TrackTorque := TrackTorque[1], SafeTorque := SafeTorque[1]);
Axis2(Enable := Enable, PosDes := PosDes[2], VelFf := VelFf[2], TorqueFf := TorqueFf[2],
      Pos := Q[2], Vel := Qd[2], Gains := Gains, TrackTorque := TrackTorque[2], SafeTorque := SafeTorque[2]);
Axis3(Enable := Enable, PosDes := PosDes[3], VelFf := VelFf[3], TorqueFf := TorqueFf[3],
      Pos := Q[3], Vel := Qd[3], Gains := Gains, TrackTorque := TrackTorque[3], SafeTorque := SafeTorque[3]);

Torque[1] := Axis1.Torque;
Torque[2] := Axis2.Torque;
Torque[3] := Axis3.Torque;
PosErr[1] := Axis1.PosErr;
PosErr[2] := Axis2.PosErr;
PosErr[3] := Axis3.PosErr;
Error := Axis1.Error OR Axis2.Error OR Axis3.Error;
IF Axis1.Error THEN
    ErrorID := Axis1.ErrorID;
ELSIF Axis2.Error THEN
    ErrorID := Axis2.ErrorID;
ELSIF Axis3.Error THEN
    ErrorID := Axis3.ErrorID;
ELSE
    ErrorID := CtrlOk;
END_IF;
Valid := Axis1.Valid AND Axis2.Valid AND Axis3.Valid;
Busy := Enable AND NOT Error;
Saturated := Axis1.Saturated OR Axis2.Saturated OR Axis3.Saturated;
END_FUNCTION_BLOCK
