(* ===========================================================================
   FB_Pid - discrete PID controller (thesis section 2.3, eq. 2-5 ... 2-9),
   called once per cycle of period CycleTime = T.

   Gains are the continuous-time ones (SI, portable between periods):
       Kp (out/PV), Ki = Kp/Ti (out/(PV*s)), Kd = Kp*Td (out*s/PV);
   the thesis's discrete gains are Ki*T and Kd/T (eq. 2-7).

   Positional form (eq. 2-7), e_k = Setpoint - Actual:
       P_k = Kp*e_k
       I_k = I_(k-1) + Ki*T*e_k
       D_k = a*D_(k-1) - c*(y_k - y_(k-1)),   a = Tf/(Tf + T), c = Kd/(Tf + T)
       u_k = LIMIT(OutMin, P_k + I_k + D_k + Feedforward, OutMax)
   Incremental form (eq. 2-9):
       dD_k = a*dD_(k-1) - c*(y_k - 2*y_(k-1) + y_(k-2))
       v_k  = LIMIT(OutMin - Ff_k, v_(k-1) + Kp*(e_k - e_(k-1)) + Ki*T*e_k + dD_k, OutMax - Ff_k)
       u_k  = v_k + Ff_k
   Unsaturated, both forms give the same output for the same inputs.
   - Derivative on the measurement y (no kick on a setpoint step), filtered
     by a first-order lag Tf (backward Euler of Kd*s/(1 + Tf*s)); Tf = 0 and
     a constant setpoint give the plain Kd/T*(e_k - e_(k-1)) of eq. 2-7.
   - Anti-windup, positional form: when the output is limited, back-calculation
     I_k := I_k + MIN(1, T/Tt)*(u_k - unlimited u_k) for TrackingTime Tt > 0, or
     conditional integration (the integrator stops while the error drives
     further into the limit) for Tt = 0.  The incremental form cannot wind
     up: its state is the limited output.
   - Bumpless enable: on the first cycle with Enable the output equals
     LIMIT(OutMin, TrackValue, OutMax) (the value applied until then); the
     integrator takes the difference, the first derivative sample is zero.
   - Errors (latched until Enable falls; Valid = FALSE, Output = SafeValue
     limited, or 0 if SafeValue is not finite): CtrlNotFiniteInput (Setpoint,
     Actual, Feedforward or TrackValue NaN / ABS > 1.0E6), CtrlInvalidParameter
     (a gain not finite, Tf < 0, Tt < 0, CycleTime <= 0, OutMin > OutMax),
     CtrlNotFiniteResult.  A NaN never reaches Output.
   - Enable = FALSE: Output = 0, all flags FALSE, state reset.
   =========================================================================== *)
FUNCTION_BLOCK FB_Pid
VAR_INPUT
    Enable          : BOOL;                               (* TRUE: control; rising edge: bumpless start, - *)
    Setpoint        : LREAL;                              (* setpoint r_k, unit of the process value (PV) *)
    Actual          : LREAL;                              (* measured process value y_k, PV unit *)
    Feedforward     : LREAL;                              (* added to the output before the limit, output unit *)
    Kp              : LREAL;                              (* proportional gain, output unit / PV unit *)
    Ki              : LREAL;                              (* integral gain Kp/Ti, output unit / (PV unit * s) *)
    Kd              : LREAL;                              (* derivative gain Kp*Td, output unit * s / PV unit *)
    DerivFilterTime : LREAL;                              (* Tf, time constant of the D filter, s (0 = none) *)
    TrackingTime    : LREAL;                              (* Tt, back-calculation time constant, s (0 = conditional integration) *)
    CycleTime       : LREAL := 0.001;                     (* T, period between calls, s *)
    OutMin          : LREAL := -1.0E6;                    (* lower output limit, output unit *)
    OutMax          : LREAL := 1.0E6;                     (* upper output limit, output unit *)
    Form            : E_PidForm := PidPositional;  (* eq. 2-7 or eq. 2-9, - *)
    TrackValue      : LREAL;                              (* output of the enabling cycle (bumpless start), output unit *)
    SafeValue       : LREAL;                              (* output after an error, output unit *)
END_VAR
VAR_OUTPUT
    Valid     : BOOL;         (* Output is the control law's output, - *)
    Busy      : BOOL;         (* enabled and not in error, - *)
    Error     : BOOL;         (* error latched until Enable falls, - *)
    ErrorID   : E_CtrlError;  (* reason of Error, - *)
    Output    : LREAL;        (* limited output u_k, output unit *)
    Saturated : BOOL;         (* Output was limited in this cycle, - *)
    PTerm     : LREAL;        (* P part Kp*e_k, output unit *)
    ITerm     : LREAL;        (* I part (incremental form: Output - PTerm - DTerm - Feedforward), output unit *)
    DTerm     : LREAL;        (* filtered D part, output unit *)
END_VAR
VAR
    Running  : BOOL;   (* initialised and controlling, - *)
    PrevErr  : LREAL;  (* e_(k-1), PV unit *)
    PrevAct  : LREAL;  (* y_(k-1), PV unit *)
    PrevAct2 : LREAL;  (* y_(k-2), PV unit *)
    Integ    : LREAL;  (* I_k (positional form), output unit *)
    DState   : LREAL;  (* D_k, output unit *)
    DInc     : LREAL;  (* dD_k = D_k - D_(k-1) (incremental form), output unit *)
    PidOut   : LREAL;  (* v_k = u_k - Feedforward (incremental form), output unit *)
END_VAR
VAR_TEMP
    Err     : LREAL;  (* e_k, PV unit *)
    Alpha   : LREAL;  (* Tf/(Tf + T), - *)
    Coef    : LREAL;  (* Kd/(Tf + T), output unit / PV unit *)
    IncI    : LREAL;  (* Ki*T*e_k, output unit *)
    ICand   : LREAL;  (* integrator before anti-windup, output unit *)
    Unlim   : LREAL;  (* unlimited output, output unit *)
    Lim     : LREAL;  (* limited output, output unit *)
    Safe    : LREAL;  (* safe output, output unit *)
    ParamOk : BOOL;   (* parameters valid, - *)
END_VAR

IF NOT Enable THEN
    Running := FALSE;
    Valid := FALSE;
    Busy := FALSE;
    Error := FALSE;
    ErrorID := CtrlOk;
    Output := 0.0;
    Saturated := FALSE;
    PTerm := 0.0;
    ITerm := 0.0;
    DTerm := 0.0;
    RETURN;
END_IF;

ParamOk := F_IsFiniteBounded(Kp, 1.0E12) AND F_IsFiniteBounded(Ki, 1.0E12) AND F_IsFiniteBounded(Kd, 1.0E12)
    AND F_IsFiniteBounded(DerivFilterTime, 1.0E6) AND (DerivFilterTime >= 0.0)
    AND F_IsFiniteBounded(TrackingTime, 1.0E6) AND (TrackingTime >= 0.0)
    AND F_IsFiniteBounded(CycleTime, 1.0E3) AND (CycleTime > 0.0)
    AND F_IsFiniteBounded(OutMin, 1.0E12) AND F_IsFiniteBounded(OutMax, 1.0E12) AND (OutMin <= OutMax);

(* safe output: SafeValue within the limits, 0 when it (or a limit) is unusable *)
IF F_IsFiniteBounded(SafeValue, 1.0E12) THEN
    Safe := SafeValue;
    IF ParamOk THEN
        Safe := LIMIT(OutMin, Safe, OutMax);
    END_IF;
ELSE
    Safe := 0.0;
END_IF;

IF NOT Error THEN
    IF NOT ParamOk THEN
        Error := TRUE;
        ErrorID := CtrlInvalidParameter;
    ELSIF NOT (F_IsFiniteBounded(Setpoint, 1.0E6) AND F_IsFiniteBounded(Actual, 1.0E6)
               AND F_IsFiniteBounded(Feedforward, 1.0E6)
               AND (Running OR F_IsFiniteBounded(TrackValue, 1.0E6))) THEN
        Error := TRUE;
        ErrorID := CtrlNotFiniteInput;
    END_IF;
END_IF;
IF Error THEN
    Running := FALSE;
    Valid := FALSE;
    Busy := FALSE;
    Output := Safe;
    Saturated := FALSE;
    PTerm := 0.0;
    ITerm := 0.0;
    DTerm := 0.0;
    RETURN;
END_IF;

Err := Setpoint - Actual;
PTerm := Kp * Err;

IF NOT Running THEN
    (* bumpless start: the output of this cycle is the tracked value *)
    Lim := LIMIT(OutMin, TrackValue, OutMax);
    PrevErr := Err;
    PrevAct := Actual;
    PrevAct2 := Actual;
    DState := 0.0;
    DInc := 0.0;
    Integ := Lim - PTerm - Feedforward;
    PidOut := Lim - Feedforward;
    Running := TRUE;
    Valid := TRUE;
    Busy := TRUE;
    Saturated := FALSE;
    Output := Lim;
    ITerm := Integ;
    DTerm := 0.0;
    RETURN;
END_IF;

Alpha := DerivFilterTime / (DerivFilterTime + CycleTime);
Coef := Kd / (DerivFilterTime + CycleTime);
IncI := Ki * CycleTime * Err;

IF Form = PidIncremental THEN
    (* eq. 2-9, derivative on the measurement, filtered *)
    DInc := Alpha * DInc - Coef * (Actual - 2.0 * PrevAct + PrevAct2);
    Unlim := PidOut + Kp * (Err - PrevErr) + IncI + DInc;
    Lim := LIMIT(OutMin - Feedforward, Unlim, OutMax - Feedforward);
    Saturated := Lim <> Unlim;
    IF NOT F_IsFiniteBounded(Lim, 1.0E12) THEN
        Error := TRUE;
        ErrorID := CtrlNotFiniteResult;
    ELSE
        PidOut := Lim;
        DState := DState + DInc;
        Output := Lim + Feedforward;
        DTerm := DState;
        ITerm := PidOut - PTerm - DState;
    END_IF;
ELSE
    (* eq. 2-7, derivative on the measurement, filtered *)
    DState := Alpha * DState - Coef * (Actual - PrevAct);
    ICand := Integ + IncI;
    Unlim := PTerm + ICand + DState + Feedforward;
    Lim := LIMIT(OutMin, Unlim, OutMax);
    Saturated := Lim <> Unlim;
    IF NOT F_IsFiniteBounded(Unlim, 1.0E12) THEN
        Error := TRUE;
        ErrorID := CtrlNotFiniteResult;
    ELSE
        IF Saturated THEN
            IF TrackingTime > 0.0 THEN
                (* back-calculation *)
                ICand := ICand + MIN(LREAL#1.0, CycleTime / TrackingTime) * (Lim - Unlim);
            ELSIF ((Unlim > OutMax) AND (IncI > 0.0)) OR ((Unlim < OutMin) AND (IncI < 0.0)) THEN
                (* conditional integration: the integrator stops *)
                ICand := Integ;
            END_IF;
        END_IF;
        Integ := ICand;
        Output := Lim;
        DTerm := DState;
        ITerm := Integ;
    END_IF;
END_IF;

IF Error THEN
    Running := FALSE;
    Valid := FALSE;
    Busy := FALSE;
    Output := Safe;
    Saturated := FALSE;
    PTerm := 0.0;
    ITerm := 0.0;
    DTerm := 0.0;
    RETURN;
END_IF;

PrevErr := Err;
PrevAct2 := PrevAct;
PrevAct := Actual;
Valid := TRUE;
Busy := TRUE;
END_FUNCTION_BLOCK
