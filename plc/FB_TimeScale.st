(* ===========================================================================
   FB_TimeScale - the time base of a timed motion with a controlled stop ON
   the path: the motion is evaluated at a virtual time Tau that advances by
   Ovr*CycleTime per call; Stop ramps the override Ovr from its value to 0
   over StopTime along a half cosine (C1: the acceleration stays finite),
       Ovr = Ovr0 * 0.5*(1 + COS(pi*t/StopTime)),
   so a point of the path X(Tau) is commanded with
       Xdot  = X'(Tau)*Ovr,
       Xddot = X''(Tau)*Ovr^2 + X'(Tau)*OvrDot
   (X', X'' the derivatives with respect to Tau).  The geometric path is
   never left.  Start (rising edge) restarts at Tau = 0, Ovr = 1.
   =========================================================================== *)
FUNCTION_BLOCK FB_TimeScale
VAR_INPUT
    Start     : BOOL;            (* rising edge: Tau = 0, Ovr = 1, - *)
    Stop      : BOOL;            (* TRUE: ramp Ovr to 0 (latched until Start), - *)
    StopTime  : LREAL := 0.2;    (* duration of the ramp from Ovr = 1, s *)
    Duration  : LREAL;           (* Tau at the end of the motion, s *)
    CycleTime : LREAL := 0.001;  (* period of the calls, s *)
END_VAR
VAR_OUTPUT
    Tau      : LREAL;  (* virtual time, s *)
    Ovr      : LREAL;  (* dTau/dt, - *)
    OvrDot   : LREAL;  (* dOvr/dt, 1/s *)
    Finished : BOOL;   (* Tau reached Duration, - *)
    Stopped  : BOOL;   (* Ovr = 0 after a stop, - *)
END_VAR
VAR
    Trig      : R_TRIG;
    Stopping  : BOOL;   (* ramp running, - *)
    Ovr0      : LREAL;  (* Ovr when the stop began, - *)
    RampT     : LREAL;  (* time since the stop began, s *)
    RampLen   : LREAL;  (* ramp duration, s *)
    OvrPrev   : LREAL;  (* Ovr of the previous call, - *)
END_VAR
VAR CONSTANT
    Pi : LREAL := 3.14159265358979323846;
END_VAR

Trig(CLK := Start);
IF Trig.Q THEN
    Tau := 0.0;
    Ovr := 1.0;
    OvrPrev := 1.0;
    OvrDot := 0.0;
    Stopping := FALSE;
    Stopped := FALSE;
    Finished := FALSE;
    RETURN;
END_IF;

IF Stop AND NOT Stopping AND NOT Stopped THEN
    Stopping := TRUE;
    Ovr0 := Ovr;
    RampT := 0.0;
    IF StopTime > 0.0 THEN
        RampLen := StopTime * Ovr0;
    ELSE
        RampLen := 0.0;
    END_IF;
END_IF;

OvrPrev := Ovr;
IF Stopping THEN
    RampT := RampT + CycleTime;
    IF RampT >= RampLen THEN
        Ovr := 0.0;
        OvrDot := 0.0;
        Stopping := FALSE;
        Stopped := TRUE;
    ELSE
        Ovr := Ovr0 * 0.5 * (1.0 + COS(Pi * RampT / RampLen));
        OvrDot := -Ovr0 * 0.5 * Pi / RampLen * SIN(Pi * RampT / RampLen);
    END_IF;
END_IF;

IF NOT Finished THEN
    Tau := Tau + 0.5 * (OvrPrev + Ovr) * CycleTime;
    IF Tau >= Duration THEN
        Tau := Duration;
        Finished := TRUE;
    END_IF;
END_IF;
END_FUNCTION_BLOCK
