(* ===========================================================================
   FB_PickPlaceCycle - the automatic pick-and-place cycle of the group
   (thesis sections 3.4, 5.4; DIGEST sections 7, 8): a straight approach
   from StartPos to P1, then round trips
       P1 -> P2 (ellipse, lift Height, modified sine AfGo, TGo), dwell,
       P2 -> P1 (the same curve back, AfBack, TBack), dwell,
   Cycles times (0: until stopped).  The path and the law are st_lib's
   (F_EllipsePathMake, F_EllipseAtTime); the time base is FB_TimeScale so
   that Stop brakes ON the path within StopTime.  A stop during a dwell is
   at once at rest.  Outputs the task-space setpoint (Pos, Vel, Acc).
   Stage: 0 idle, 1 approach, 2 go, 3 dwell at P2, 4 back, 5 dwell at P1,
   6 done, 7 stopped.
   =========================================================================== *)
FUNCTION_BLOCK FB_PickPlaceCycle
VAR_INPUT
    Start        : BOOL;            (* rising edge: latch the inputs and begin with the approach, - *)
    Stop         : BOOL;            (* controlled stop on the path, - *)
    StopTime     : LREAL := 0.2;    (* duration of the stop from full speed (read when the stop begins), s *)
    StartPos     : ST_Vec3;         (* commanded position at the start, m *)
    P1           : ST_Vec3;         (* pick point, m *)
    P2           : ST_Vec3;         (* place point, m *)
    Height       : LREAL;           (* lift of the ellipse, m *)
    JerkFactor   : LREAL := 0.125;  (* a of the modified sine, - *)
    AfGo         : LREAL := 0.5;    (* asymmetry P1 -> P2, - *)
    TGo          : LREAL;           (* duration P1 -> P2, s *)
    AfBack       : LREAL := 0.5;    (* asymmetry P2 -> P1, - *)
    TBack        : LREAL;           (* duration P2 -> P1, s *)
    Dwell        : LREAL;           (* rest at P1 and at P2, s *)
    Cycles       : DINT;            (* round trips (0 = until stopped), - *)
    ApproachTime : LREAL;           (* duration of the approach, s *)
    CycleTime    : LREAL := 0.001;  (* period of the calls, s *)
END_VAR
VAR_OUTPUT
    Pos        : ST_Vec3;  (* position setpoint, m *)
    Vel        : ST_Vec3;  (* velocity setpoint, m/s *)
    Acc        : ST_Vec3;  (* acceleration setpoint, m/s^2 *)
    Busy       : BOOL;     (* running, - *)
    Done       : BOOL;     (* all round trips made, at rest at P1, - *)
    Stopped    : BOOL;     (* at rest after Stop, - *)
    Moving     : BOOL;     (* on a stroke or the approach (not dwelling), - *)
    Stage      : INT;      (* see the header, - *)
    CyclesDone : DINT;     (* round trips completed, - *)
END_VAR
VAR
    Trig    : R_TRIG;
    TimeScale   : FB_TimeScale;
    Go      : ST_EllipsePath;  (* P1 -> P2 *)
    Back    : ST_EllipsePath;  (* P2 -> P1 *)
    Appr    : ST_EllipsePath;  (* StartPos -> P1, straight (lift 0) *)
    LP1, LP2 : ST_Vec3;
    LA, LAfGo, LAfBack, LTGo, LTBack, LDwell, LApprT : LREAL;
    LCycles : DINT;
    Rest    : LREAL;           (* time dwelt, s *)
    Restart : BOOL;            (* FB_TimeScale gets a new rising edge next call, - *)
    Pt      : ST_TrajPoint;
    Zero    : ST_Vec3;
END_VAR

Trig(CLK := Start);
IF Trig.Q THEN
    LP1 := P1;  LP2 := P2;  LA := JerkFactor;  LAfGo := AfGo;  LAfBack := AfBack;
    LTGo := TGo;  LTBack := TBack;  LDwell := Dwell;  LCycles := Cycles;  LApprT := ApproachTime;
    Go := F_EllipsePathMake(P1, P2, Height);
    Back := F_EllipsePathMake(P2, P1, Height);
    Appr := F_EllipsePathMake(StartPos, P1, 0.0);
    CyclesDone := 0;
    Done := FALSE;
    Stopped := FALSE;
    Pos := StartPos;
    Vel := Zero;
    Acc := Zero;
    IF (Appr.Error = PlanOk) AND (LApprT > 0.0) THEN
        Stage := 1;
    ELSE
        Stage := 2;   (* already at P1 *)
        Pos := P1;
    END_IF;
    Restart := TRUE;
    Busy := TRUE;
END_IF;

IF Restart THEN
    TimeScale(Start := FALSE);
    Restart := FALSE;
END_IF;

IF Stop AND Busy AND ((Stage = 3) OR (Stage = 5)) THEN
    (* at rest during a dwell: stopped at once *)
    Stage := 7;
END_IF;

CASE Stage OF
    1, 2, 4:
        IF Stage = 1 THEN
            TimeScale(Start := TRUE, Stop := Stop, StopTime := StopTime, Duration := LApprT, CycleTime := CycleTime);
            Pt := F_EllipseAtTime(Appr, LawModifiedSine, LA, 0.5, LApprT, TimeScale.Tau);
        ELSIF Stage = 2 THEN
            TimeScale(Start := TRUE, Stop := Stop, StopTime := StopTime, Duration := LTGo, CycleTime := CycleTime);
            Pt := F_EllipseAtTime(Go, LawModifiedSine, LA, LAfGo, LTGo, TimeScale.Tau);
        ELSE
            TimeScale(Start := TRUE, Stop := Stop, StopTime := StopTime, Duration := LTBack, CycleTime := CycleTime);
            Pt := F_EllipseAtTime(Back, LawModifiedSine, LA, LAfBack, LTBack, TimeScale.Tau);
        END_IF;
        Pos := Pt.Pos;
        Vel := F_Vec3Scale(Pt.Vel, TimeScale.Ovr);
        Acc := F_Vec3Add(F_Vec3Scale(Pt.Acc, TimeScale.Ovr * TimeScale.Ovr), F_Vec3Scale(Pt.Vel, TimeScale.OvrDot));
        IF TimeScale.Finished THEN
            Vel := Zero;
            Acc := Zero;
            Rest := 0.0;
            Restart := TRUE;
            IF Stage = 1 THEN
                Stage := 2;
            ELSIF Stage = 2 THEN
                Stage := 3;
            ELSE
                Stage := 5;
            END_IF;
            IF Stop THEN
                Stage := 7;
            END_IF;
        ELSIF TimeScale.Stopped THEN
            Vel := Zero;
            Acc := Zero;
            Stage := 7;
        END_IF;
    3, 5:
        Vel := Zero;
        Acc := Zero;
        Rest := Rest + CycleTime;
        IF Rest >= LDwell THEN
            Restart := TRUE;
            IF Stage = 3 THEN
                Stage := 4;
            ELSE
                CyclesDone := CyclesDone + 1;
                IF (LCycles > 0) AND (CyclesDone >= LCycles) THEN
                    Stage := 6;
                ELSE
                    Stage := 2;
                END_IF;
            END_IF;
        END_IF;
ELSE
    Vel := Zero;
    Acc := Zero;
END_CASE;

IF Stage = 6 THEN
    Done := TRUE;
    Busy := FALSE;
ELSIF Stage = 7 THEN
    Stopped := TRUE;
    Busy := FALSE;
    Vel := Zero;
    Acc := Zero;
END_IF;
Moving := (Stage = 1) OR (Stage = 2) OR (Stage = 4);
END_FUNCTION_BLOCK
