(* ===========================================================================
   ControlTypes.st - data types of the control blocks (st_lib/control).
   Thesis sections 2.3 (PID, computed torque), 3.3 (simulation study) and
   5.2 (single-axis scheme); DIGEST section 6.  SI units, LREAL throughout.
   =========================================================================== *)

TYPE
    (* ErrorID of the control blocks (PLCopen-style Error/ErrorID pair) *)
    E_CtrlError :
    (
        CtrlOk,           (* no error *)
        CtrlInvalidParameter,  (* a gain, limit, period or model parameter is out of range or not finite *)
        CtrlNotFiniteInput,    (* a setpoint or measured value is NaN, infinite or beyond 1.0E6 *)
        CtrlKinematicsFailed,  (* forward kinematics of the measured joints failed (unreachable / no solution) *)
        CtrlNearSingular,      (* the measured pose is closer to a singularity than the thresholds allow *)
        CtrlNotFiniteResult    (* the control law produced a non-finite value (never passed on) *)
    );

    (* Discrete PID algorithm of FB_Pid *)
    E_PidForm :
    (
        PidPositional,   (* eq. 2-7: u_k = P_k + I_k + D_k *)
        PidIncremental   (* eq. 2-9: u_k = u_(k-1) + delta u_k *)
    );

    (* Gains of one joint of the single-axis cascade (thesis section 5.2):
       position loop P around a velocity loop PID, all in SI at the joint
       (output) side.  The initial values are the gains obtained with the
       tuning procedure of st_lib/control/README.md on the thesis robot
       (sim plant, 1 ms cycle, 1 ms motor lag); tests/control checks that
       the procedure still gives them. *)
    ST_JointCascadeGains :
    STRUCT
        PosKp          : LREAL := 150.0;    (* position loop gain, (rad/s)/rad = 1/s *)
        VelKp          : LREAL := 180.0;    (* velocity loop P, N*m/(rad/s) *)
        VelKi          : LREAL := 2195.1219512195122;  (* velocity loop I = VelKp/Ti, Ti = 0.082 s, N*m/rad *)
        VelKd          : LREAL := 0.0;      (* velocity loop D on the measured velocity, N*m/(rad/s^2) *)
        VelFilterTime  : LREAL := 0.002;    (* first-order filter of the D part, s *)
        AntiWindupTime : LREAL := 0.082;    (* back-calculation time constant Tt = Ti, s (0 = conditional integration) *)
        VelMax         : LREAL := 39.27;    (* limit of the velocity command, rad/s (6000 r/min / 16) *)
        TorqueMax      : LREAL := 54.537;   (* torque limit, N*m (1.5 x rated 36.358 N*m) *)
        CycleTime      : LREAL := 0.001;    (* control period, s *)
    END_STRUCT;
END_TYPE
