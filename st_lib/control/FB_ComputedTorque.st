(* ===========================================================================
   FB_ComputedTorque - task-space computed-torque control of the Delta robot
   (thesis eq. 2-10 ... 2-13 applied in task space on the full model, eq. 3-37),
   called once per control cycle:
       X, Xdot  = F_DeltaFk(q), J*qdot                  (measured state)
       e = Xd - X,  edot = Xd_dot - Xdot
       tau = Mx(X)*(Xd_ddot + Kv*edot + Kp*e) + Bias(X, Xdot) + Gravity(X) + Friction(qdot)
           = tau_ff + tau_fb,  tau_ff = Mx*Xd_ddot + Bias + Gravity + Friction,
                               tau_fb = Mx*(Kv*edot + Kp*e)                      (eq. 2-13)
   giving the error dynamics e_ddot + Kv*edot + Kp*e = 0 (eq. 2-11) when the
   model is exact.  The model is F_DeltaDynTaskKin with the CONTROLLER's
   parameter set Mass (e.g. F_DeltaMassSimController(9.81), thesis section 3.3),
   not the plant's.  Each joint torque is limited to +/-TorqueMax (Saturated).

   Refusal (Error latched until Enable falls, Valid = FALSE) when:
     CtrlInvalidParameter  Kp, Kv < 0 or not finite, TorqueMax <= 0, thresholds
                       outside [0, 1), geometry or mass parameters unusable;
     CtrlNotFiniteInput    q, qdot, Xd, Xd_dot or Xd_ddot NaN / infinite / ABS > 1.0E6;
     CtrlKinematicsFailed  F_DeltaFk of the measured q fails;
     CtrlNearSingular      ParallelMeasure < MinParallelMeasure or
                       SerialMeasure < MinSerialMeasure (F_DeltaJacobian);
     CtrlNotFiniteResult   the torque is not finite (not passed on).
   Safe stop while in error: Torque = the gravity-compensation torque of the
   last valid cycle (limited to TorqueMax), or zero if there was none or
   ZeroTorqueStop = TRUE.  It holds the weight but does not brake: the caller
   must bring the drives to a safe state (brake / STO).  No NaN is ever
   output.  Enable = FALSE: Torque = 0, all flags FALSE.
   =========================================================================== *)
FUNCTION_BLOCK FB_ComputedTorque
VAR_INPUT
    Enable             : BOOL;              (* TRUE: control, - *)
    Geo                : ST_DeltaGeometry;  (* robot geometry, m / rad *)
    Mass               : ST_DeltaMass;      (* the controller's model parameters, kg, kg*m^2, N*m *)
    PosDes             : ST_Vec3;           (* desired platform position Xd, m *)
    VelDes             : ST_Vec3;           (* desired platform velocity, m/s *)
    AccDes             : ST_Vec3;           (* desired platform acceleration, m/s^2 *)
    Q                  : T_Joint3;          (* measured joint angles, rad *)
    Qd                 : T_Joint3;          (* measured joint velocities, rad/s *)
    Kp                 : LREAL := 8000.0;   (* position gain, 1/s^2 (thesis 5.2) *)
    Kv                 : LREAL := 80.0;     (* velocity gain, 1/s (thesis 5.2) *)
    TorqueMax          : LREAL := 54.537;   (* joint torque limit, N*m (1.5 x rated) *)
    MinParallelMeasure : LREAL := 0.1;      (* refusal threshold of ABS(det Jx)/b^3, - *)
    MinSerialMeasure   : LREAL := 0.1;      (* refusal threshold of MIN ABS(Jq_ii)/(a*b), - *)
    ZeroTorqueStop     : BOOL;              (* safe stop with zero torque instead of gravity hold, - *)
END_VAR
VAR_OUTPUT
    Valid           : BOOL;         (* Torque is the control law's output, - *)
    Busy            : BOOL;         (* enabled and not in error, - *)
    Error           : BOOL;         (* refused; latched until Enable falls, - *)
    ErrorID         : E_CtrlError;  (* reason of Error, - *)
    Torque          : T_Joint3;     (* joint torque commands (limited), N*m *)
    TorqueFf        : T_Joint3;     (* tau_ff = Mx*Xd_ddot + Bias + Gravity + Friction, N*m *)
    TorqueFb        : T_Joint3;     (* tau_fb = Mx*(Kv*edot + Kp*e), N*m *)
    Saturated       : BOOL;         (* a joint torque was limited in this cycle, - *)
    PosErr          : ST_Vec3;      (* e = Xd - X, m *)
    VelErr          : ST_Vec3;      (* edot = Xd_dot - Xdot, m/s *)
    PosErrNorm      : LREAL;        (* ABS(e), the tracking error, m *)
    Pos             : ST_Vec3;      (* measured platform position X (F_DeltaFk), m *)
    Vel             : ST_Vec3;      (* measured platform velocity J*qdot, m/s *)
    ParallelMeasure : LREAL;        (* ABS(det Jx)/b^3 at the measured pose, - *)
    SerialMeasure   : LREAL;        (* MIN ABS(Jq_ii)/(a*b) at the measured pose, - *)
END_VAR
VAR
    HoldTorque : T_Joint3;          (* gravity compensation of the last valid cycle (limited), N*m *)
    HoldValid  : BOOL;              (* HoldTorque is set, - *)
    Fk         : ST_FkResult;       (* forward kinematics of q *)
    Kin        : ST_DeltaJacobian;  (* Jacobian at (q, X) *)
    Dyn        : ST_DeltaDynResult; (* model torques at the commanded acceleration *)
END_VAR
VAR_TEMP
    ParamOk : BOOL;     (* parameters valid, - *)
    Cmd     : ST_Vec3;  (* commanded acceleration Xd_ddot + Kv*edot + Kp*e, m/s^2 *)
    Fb      : ST_Vec3;  (* Kv*edot + Kp*e, m/s^2 *)
    Tau     : LREAL;    (* one joint torque, N*m *)
    I       : INT;      (* joint index, - *)
END_VAR

IF NOT Enable THEN
    Valid := FALSE;
    Busy := FALSE;
    Error := FALSE;
    ErrorID := CtrlOk;
    Saturated := FALSE;
    HoldValid := FALSE;
    FOR I := 1 TO 3 DO
        Torque[I] := 0.0;
        TorqueFf[I] := 0.0;
        TorqueFb[I] := 0.0;
        HoldTorque[I] := 0.0;
    END_FOR;
    RETURN;
END_IF;

IF NOT Error THEN
    ParamOk := F_IsFiniteBounded(Kp, 1.0E9) AND (Kp >= 0.0) AND F_IsFiniteBounded(Kv, 1.0E6) AND (Kv >= 0.0)
        AND F_IsFiniteBounded(TorqueMax, 1.0E6) AND (TorqueMax > 0.0)
        AND F_IsFiniteBounded(MinParallelMeasure, 1.0) AND (MinParallelMeasure >= 0.0) AND (MinParallelMeasure < 1.0)
        AND F_IsFiniteBounded(MinSerialMeasure, 1.0) AND (MinSerialMeasure >= 0.0) AND (MinSerialMeasure < 1.0)
        AND F_IsFiniteBounded(Geo.ActiveArm, 1.0E3) AND (Geo.ActiveArm > 0.0)
        AND F_IsFiniteBounded(Geo.PassiveArm, 1.0E3) AND (Geo.PassiveArm > 0.0)
        AND F_IsFiniteBounded(Mass.MotorInertia, 1.0E3) AND (Mass.MotorInertia >= 0.0)
        AND F_IsFiniteBounded(Mass.GearRatio, 1.0E6) AND (Mass.GearRatio > 0.0)
        AND F_IsFiniteBounded(Mass.ArmMass, 1.0E6) AND (Mass.ArmMass >= 0.0)
        AND F_IsFiniteBounded(Mass.ElbowMass, 1.0E6) AND (Mass.ElbowMass >= 0.0)
        AND F_IsFiniteBounded(Mass.RodMass, 1.0E6) AND (Mass.RodMass >= 0.0)
        AND F_IsFiniteBounded(Mass.PlatformMass, 1.0E6) AND (Mass.PlatformMass > 0.0)
        AND F_IsFiniteBounded(Mass.ViscousFriction, 1.0E6) AND F_IsFiniteBounded(Mass.CoulombFriction, 1.0E6)
        AND F_IsFiniteBounded(Mass.FrictionEps, 1.0E6) AND F_IsFiniteBounded(Mass.Gravity, 1.0E3);
    IF NOT ParamOk THEN
        Error := TRUE;
        ErrorID := CtrlInvalidParameter;
    ELSIF NOT (F_IsFiniteBounded(Q[1], 1.0E6) AND F_IsFiniteBounded(Q[2], 1.0E6) AND F_IsFiniteBounded(Q[3], 1.0E6)
               AND F_IsFiniteBounded(Qd[1], 1.0E6) AND F_IsFiniteBounded(Qd[2], 1.0E6) AND F_IsFiniteBounded(Qd[3], 1.0E6)
               AND F_IsFiniteBounded(PosDes.X, 1.0E6) AND F_IsFiniteBounded(PosDes.Y, 1.0E6) AND F_IsFiniteBounded(PosDes.Z, 1.0E6)
               AND F_IsFiniteBounded(VelDes.X, 1.0E6) AND F_IsFiniteBounded(VelDes.Y, 1.0E6) AND F_IsFiniteBounded(VelDes.Z, 1.0E6)
               AND F_IsFiniteBounded(AccDes.X, 1.0E6) AND F_IsFiniteBounded(AccDes.Y, 1.0E6) AND F_IsFiniteBounded(AccDes.Z, 1.0E6)) THEN
        Error := TRUE;
        ErrorID := CtrlNotFiniteInput;
    END_IF;
END_IF;

IF NOT Error THEN
    (* measured task-space state *)
    Fk := F_DeltaFk(Geo, Q);
    IF Fk.Error <> KinOk THEN
        Error := TRUE;
        ErrorID := CtrlKinematicsFailed;
    ELSE
        Kin := F_DeltaJacobian(Geo, Q, Fk.Pos);
        ParallelMeasure := Kin.ParallelMeasure;
        SerialMeasure := Kin.SerialMeasure;
        IF Kin.Error <> KinOk OR NOT (Kin.ParallelMeasure >= MinParallelMeasure)
           OR NOT (Kin.SerialMeasure >= MinSerialMeasure) OR NOT (Kin.SerialMeasure > 0.0) THEN
            Error := TRUE;
            ErrorID := CtrlNearSingular;
        END_IF;
    END_IF;
END_IF;

IF NOT Error THEN
    Pos := Fk.Pos;
    Vel := F_Mat3MulJoint(Kin.J, Qd);                  (* Xdot = J*qdot, eq. 3-20 *)
    PosErr := F_Vec3Sub(PosDes, Pos);
    VelErr := F_Vec3Sub(VelDes, Vel);
    PosErrNorm := F_Vec3Norm(PosErr);
    Fb.X := Kv * VelErr.X + Kp * PosErr.X;              (* eq. 2-11 *)
    Fb.Y := Kv * VelErr.Y + Kp * PosErr.Y;
    Fb.Z := Kv * VelErr.Z + Kp * PosErr.Z;
    Cmd := F_Vec3Add(AccDes, Fb);
    (* model at the commanded acceleration, measured velocity (eq. 3-37, 2-13) *)
    Dyn := F_DeltaDynTaskKin(Geo, Mass, Kin, Vel, Cmd);
    IF Dyn.Error = KinSingular THEN
        Error := TRUE;
        ErrorID := CtrlNearSingular;
    ELSIF Dyn.Error <> KinOk THEN
        Error := TRUE;
        ErrorID := CtrlNotFiniteResult;  (* e.g. a measured velocity J*qdot beyond 1.0E6 *)
    END_IF;
END_IF;

IF NOT Error THEN
    Saturated := FALSE;
    FOR I := 1 TO 3 DO
        TorqueFb[I] := Dyn.Mass.M[I, 1] * Fb.X + Dyn.Mass.M[I, 2] * Fb.Y + Dyn.Mass.M[I, 3] * Fb.Z;
        TorqueFf[I] := Dyn.Total[I] - TorqueFb[I];
        Tau := Dyn.Total[I];
        IF NOT (F_IsFiniteBounded(Tau, 1.0E9) AND F_IsFiniteBounded(Dyn.Gravity[I], 1.0E9)) THEN
            Error := TRUE;
            ErrorID := CtrlNotFiniteResult;
        ELSIF Tau > TorqueMax THEN
            Torque[I] := TorqueMax;
            Saturated := TRUE;
        ELSIF Tau < -TorqueMax THEN
            Torque[I] := -TorqueMax;
            Saturated := TRUE;
        ELSE
            Torque[I] := Tau;
        END_IF;
    END_FOR;
    IF NOT Error THEN
        FOR I := 1 TO 3 DO
            HoldTorque[I] := LIMIT(-TorqueMax, Dyn.Gravity[I], TorqueMax);
        END_FOR;
        HoldValid := TRUE;
        Valid := TRUE;
        Busy := TRUE;
        RETURN;
    END_IF;
END_IF;

(* refusal: safe stop *)
Valid := FALSE;
Busy := FALSE;
Saturated := FALSE;
FOR I := 1 TO 3 DO
    IF HoldValid AND NOT ZeroTorqueStop THEN
        Torque[I] := HoldTorque[I];
    ELSE
        Torque[I] := 0.0;
    END_IF;
    TorqueFf[I] := 0.0;
    TorqueFb[I] := 0.0;
END_FOR;
END_FUNCTION_BLOCK
