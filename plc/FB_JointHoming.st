(* ===========================================================================
   FB_JointHoming - reference search of one joint (fig. 4-6: jog the arm to
   its lower limit switch, back to the encoder index, apply the offset).
   Produces a velocity setpoint Vel that the caller integrates into the
   joint setpoint of the single-axis PID (FB_DeltaCascade3); ramps use Acc.
     Search   : Vel -> -SearchVelocity (theta is positive downward, so the
                arm rises) until the negative limit switch (0x60FD bit 0);
                skipped when the switch is already active;
     Reverse  : ramp to 0 on the switch, then Vel -> +IndexVelocity;
     Index    : once off the switch, touch probe 1 is armed on the encoder
                zero impulse (UseTouchProbe) and the count of the first index
                mark is taken from 0x60BA, or (UseTouchProbe = FALSE) the
                position at the first rising edge of 0x60FD bit 2;
     Finish   : ramp to 0; Done with RefCount = the index count.  The caller
                applies the offset: RefCount is at HomeIndexAngle.
   Errors (ErrHomingFailed): no switch within SearchRange of travel, no index
   within IndexRange after the reversal.  Stop ramps Vel to 0 and ends
   without Done (Aborted).  Start (rising edge) restarts from the beginning.
   =========================================================================== *)
FUNCTION_BLOCK FB_JointHoming
VAR_INPUT
    Start          : BOOL;    (* rising edge: begin the search, - *)
    Stop           : BOOL;    (* ramp to 0 and give up, - *)
    Q              : LREAL;   (* joint angle (any reference), rad *)
    Counts         : DINT;    (* 0x6064 position actual value, counts *)
    NegLimit       : BOOL;    (* negative (lower) limit switch, - *)
    Index          : BOOL;    (* 0x60FD bit 2 (index / home), - *)
    ProbeLatched   : BOOL;    (* touch probe 1 stored an index edge, - *)
    ProbeCount     : DINT;    (* its count, counts *)
    UseTouchProbe  : BOOL := TRUE;  (* index from the touch probe (else from the bit 2 edge), - *)
    SearchVelocity : LREAL;   (* towards the switch, rad/s (> 0) *)
    IndexVelocity  : LREAL;   (* back to the index, rad/s (> 0) *)
    Acc            : LREAL;   (* ramp, rad/s^2 (> 0) *)
    SearchRange    : LREAL;   (* largest travel to the switch, rad *)
    IndexRange     : LREAL;   (* largest travel from the reversal to the index, rad *)
    CycleTime      : LREAL := 0.001;  (* period of the calls, s *)
END_VAR
VAR_OUTPUT
    Vel      : LREAL;          (* velocity setpoint, rad/s *)
    ArmProbe : BOOL;           (* arm touch probe 1 (FB_Cia402Drive.ArmProbe), - *)
    Busy     : BOOL;           (* searching, - *)
    Done     : BOOL;           (* index found and at rest, - *)
    Aborted  : BOOL;           (* stopped by Stop, - *)
    Error    : BOOL;           (* search failed, - *)
    ErrorID  : E_MotionError;  (* ErrHomingFailed, - *)
    Stage     : INT;            (* 0 idle, 1 search, 2 stop on the switch, 3 to the index, 4 stop after the index, 5 done, 6 stopping, 7 aborted, 8 error *)
    RefCount : DINT;           (* count of the index mark, counts *)
END_VAR
VAR
    Trig      : R_TRIG;
    IdxTrig   : R_TRIG;
    StartQ    : LREAL;  (* joint angle at the start of the travel check, rad *)
    OffSwitch : BOOL;   (* left the switch in step 3, - *)
    Target    : LREAL;  (* velocity the ramp goes to, rad/s *)
    DV        : LREAL;  (* velocity step per cycle, rad/s *)
    ConfigOk  : BOOL;   (* every speed, range and the cycle time > 0 (FALSE for NaN) *)
END_VAR

Trig(CLK := Start);
IdxTrig(CLK := Index);
IF Trig.Q THEN
    Done := FALSE;
    Aborted := FALSE;
    Error := FALSE;
    ErrorID := MotionOk;
    Vel := 0.0;
    StartQ := Q;
    OffSwitch := FALSE;
    ConfigOk := (SearchVelocity > 0.0) AND (IndexVelocity > 0.0) AND (Acc > 0.0) AND (CycleTime > 0.0)
                AND (SearchRange > 0.0) AND (IndexRange > 0.0);
    IF NOT ConfigOk THEN
        Stage := 8;
        Error := TRUE;
        ErrorID := ErrInvalidConfig;
    ELSIF NegLimit THEN
        Stage := 3;
    ELSE
        Stage := 1;
    END_IF;
END_IF;

IF Stop AND (Stage >= 1) AND (Stage <= 4) THEN
    Stage := 6;
END_IF;

Target := 0.0;
CASE Stage OF
    1:  (* towards the negative switch *)
        Target := -SearchVelocity;
        IF NegLimit THEN
            Stage := 2;
            Target := 0.0;
        ELSIF ABS(Q - StartQ) > SearchRange THEN
            Stage := 8;
        END_IF;
    2:  (* brake on the switch, then reverse *)
        IF Vel = 0.0 THEN
            Stage := 3;
            StartQ := Q;
            OffSwitch := FALSE;
            Target := IndexVelocity;
        END_IF;
    3:  (* back to the index *)
        Target := IndexVelocity;
        IF NOT NegLimit THEN
            IF UseTouchProbe THEN
                IF OffSwitch AND ProbeLatched THEN
                    RefCount := ProbeCount;
                    Stage := 4;
                    Target := 0.0;
                END_IF;
            ELSIF OffSwitch AND IdxTrig.Q THEN
                RefCount := Counts;
                Stage := 4;
                Target := 0.0;
            END_IF;
            OffSwitch := TRUE;
        END_IF;
        IF (Stage = 3) AND (ABS(Q - StartQ) > IndexRange) THEN
            Stage := 8;
        END_IF;
    4:  (* brake after the index *)
        IF Vel = 0.0 THEN
            Stage := 5;
            Done := TRUE;
        END_IF;
    6:  (* Stop: brake and give up *)
        IF Vel = 0.0 THEN
            Stage := 7;
            Aborted := TRUE;
        END_IF;
END_CASE;

IF Stage = 8 THEN
    IF NOT Error THEN
        Error := TRUE;
        ErrorID := ErrHomingFailed;
    END_IF;
    Vel := 0.0;
ELSIF (Stage >= 1) AND (Stage <= 6) THEN
    (* velocity ramp *)
    DV := Acc * CycleTime;
    IF Vel < Target - DV THEN
        Vel := Vel + DV;
    ELSIF Vel > Target + DV THEN
        Vel := Vel - DV;
    ELSE
        Vel := Target;
    END_IF;
ELSE
    Vel := 0.0;
END_IF;
ArmProbe := (Stage = 3) AND OffSwitch AND UseTouchProbe;
Busy := (Stage >= 1) AND (Stage <= 4) OR (Stage = 6);
END_FUNCTION_BLOCK
