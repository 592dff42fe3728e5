(* ===========================================================================
   FB_PickPlaceTrajectory - samples a pick-and-place motion every cycle
   (thesis sections 2.2, 3.4.1, 5.3): the elliptical path (eq. 3-38) or the
   rectangle comparison path, timed by a motion law of duration Duration,
   or (Profile = ProfileSpline, ellipse only) by the B-spline time scaling
   Spline of FB_SplineTimeScaling (issue 12).

   Call it once per task cycle.  The rising edge of Execute latches every
   input and outputs the first point (t = 0, at P1); every later call
   advances t by CycleTime; at t >= Duration it outputs P2 at rest and
   reports Done.  PLCopen conventions: Busy while moving (a falling Execute
   does not stop the motion; a new rising edge restarts it); Done or Error
   held while Execute stays TRUE and for one call after it is seen FALSE;
   Busy, Done and Error are exclusive.  On an error the velocity and
   acceleration outputs are zero and the position keeps its last value.
   =========================================================================== *)
FUNCTION_BLOCK FB_PickPlaceTrajectory
VAR_INPUT
    Execute   : BOOL;             (* rising edge: latch the inputs and start *)
    P1        : ST_Vec3;          (* pick point, m *)
    P2        : ST_Vec3;          (* place point, m *)
    Height    : LREAL;            (* lift (ellipse: delta; rectangle: top leg above the higher end), m *)
    PathKind  : E_PickPlacePath;  (* PathEllipse or PathRectangle *)
    Law       : E_MotionLaw;      (* motion law along the path *)
    Profile   : E_TimeProfile;    (* ProfileLaw (default: Law) or ProfileSpline (Spline, ellipse only) *)
    Spline    : ST_SplineProfile; (* B-spline time scaling when Profile = ProfileSpline, - *)
    A         : LREAL := 0.125;   (* jerk factor a (modified sine), - *)
    Af        : LREAL := 0.5;     (* asymmetry Af (modified sine), - *)
    Duration  : LREAL;            (* motion time T, s *)
    CycleTime : LREAL := 0.001;   (* time between two calls, s *)
END_VAR
VAR_OUTPUT
    Done    : BOOL;         (* P2 reached *)
    Busy    : BOOL;         (* moving *)
    Error   : BOOL;         (* inputs rejected, see ErrorID *)
    ErrorID : E_PlanError;  (* PlanOk or PlanBadInput *)
    Pos     : ST_Vec3;      (* X, m *)
    Vel     : ST_Vec3;      (* dX/dt, m/s *)
    Acc     : ST_Vec3;      (* d2X/dt2, m/s^2 *)
    Elapsed : LREAL;        (* time since the start, s *)
END_VAR
VAR
    Trig     : R_TRIG;
    ShownLow : BOOL;            (* Done/Error shown once with Execute FALSE *)
    LKind    : E_PickPlacePath;
    LLaw     : E_MotionLaw;
    LProfile : E_TimeProfile;
    LSpline  : ST_SplineProfile;
    LA, LAf, LDur, LCycle : LREAL;
    Ell      : ST_EllipsePath;
    Rect     : ST_RectPath;
    Pt       : ST_TrajPoint;
    Ok       : BOOL;
    Zero     : ST_Vec3;
END_VAR

Trig(CLK := Execute);
IF Trig.Q THEN
    LKind := PathKind;  LLaw := Law;  LProfile := Profile;  LSpline := Spline;  LA := A;  LAf := Af;  LDur := Duration;  LCycle := CycleTime;
    Done := FALSE;  Error := FALSE;  ErrorID := PlanOk;  ShownLow := FALSE;
    Ok := F_IsFiniteBounded(LDur, 1.0E3) AND (LDur > 0.0)
          AND F_IsFiniteBounded(LCycle, 1.0E3) AND (LCycle > 0.0);
    IF LProfile = ProfileSpline THEN
        Ok := Ok AND F_SplineProfileValid(LSpline) AND (LKind = PathEllipse);
    ELSIF LLaw = LawModifiedSine THEN
        Ok := Ok AND F_ModSineValid(LA, LAf);
    END_IF;
    IF LKind = PathRectangle THEN
        Rect := F_RectPathMake(P1, P2, Height);
        Ok := Ok AND (Rect.Error = PlanOk);
    ELSE
        Ell := F_EllipsePathMake(P1, P2, Height);
        Ok := Ok AND (Ell.Error = PlanOk);
    END_IF;
    IF NOT Ok THEN
        Busy := FALSE;
        Error := TRUE;
        ErrorID := PlanBadInput;
        Vel := Zero;
        Acc := Zero;
        ShownLow := NOT Execute;
        RETURN;
    END_IF;
    Elapsed := 0.0;
    Busy := TRUE;
ELSIF Busy THEN
    Elapsed := MIN(Elapsed + LCycle, LDur);
ELSE
    (* hold Done / Error while Execute is TRUE, and for one call after it falls *)
    IF (Done OR Error) AND NOT Execute THEN
        IF ShownLow THEN
            Done := FALSE;
            Error := FALSE;
        ELSE
            ShownLow := TRUE;
        END_IF;
    END_IF;
    RETURN;
END_IF;

IF LProfile = ProfileSpline THEN
    Pt := F_EllipseAtTimeSpline(Ell, LSpline, LDur, Elapsed);
ELSIF LKind = PathRectangle THEN
    Pt := F_RectAtTime(Rect, LLaw, LA, LAf, LDur, Elapsed);
ELSE
    Pt := F_EllipseAtTime(Ell, LLaw, LA, LAf, LDur, Elapsed);
END_IF;
Pos := Pt.Pos;
Vel := Pt.Vel;
Acc := Pt.Acc;
IF Elapsed >= LDur THEN
    (* the law is at rest at u = 1 *)
    Busy := FALSE;
    Done := TRUE;
    ShownLow := NOT Execute;
END_IF;
END_FUNCTION_BLOCK
