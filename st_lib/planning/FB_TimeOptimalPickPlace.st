(* F_PlanXRef - 1/T at which the Coulomb sign is smoothed in the search:
   0 (exact sign) without Coulomb friction or without a T yet *)
FUNCTION F_PlanXRef : LREAL
VAR_INPUT
    Model : ST_PlanModel;  (* friction parameters *)
    T     : LREAL;         (* best duration so far, s *)
END_VAR
IF (Model.Coulomb > 0.0) AND (Model.Eps > 0.0) AND (T > 0.0) THEN
    F_PlanXRef := 1.0 / T;
ELSE
    F_PlanXRef := 0.0;
END_IF;
END_FUNCTION

(* F_PlanLogRatio - LN(TRise/TFall) of an evaluation (the sign of
   TRise - TFall when one of them is 0) *)
FUNCTION F_PlanLogRatio : LREAL
VAR_INPUT
    Ev : ST_PlanEval;  (* from F_PlanEvalAf *)
END_VAR
IF (Ev.TRise > 0.0) AND (Ev.TFall > 0.0) THEN
    F_PlanLogRatio := LN(Ev.TRise / Ev.TFall);
ELSIF Ev.TRise > Ev.TFall THEN
    F_PlanLogRatio := 1.0;
ELSIF Ev.TRise < Ev.TFall THEN
    F_PlanLogRatio := -1.0;
ELSE
    F_PlanLogRatio := 0.0;
END_IF;
END_FUNCTION

(* ===========================================================================
   FB_TimeOptimalPickPlace - dynamics-based time-optimal modified sine on the
   elliptical pick-and-place path (thesis section 3.4.2, eq. 3-64/3-65).

   For the ellipse P1 -> P2 with lift Height, the jerk factor A and the
   limits, finds the asymmetry Af in [0.1, 0.9] and the smallest T for which
   |tau| <= TorqueMax, |qd| <= VelMax and |qdd| <= AccMax hold at every sample
   (each bound derated by Limits.Margin), with or without joint friction.

   Method (DIGEST section 8):
   1. the path is tabulated once (GC_PlanNodes + 1 dynamics calls);
   2. for one Af, F_PlanEvalAf gives the smallest T of the rising half (TRise,
      falls with Af: a longer rise accelerates less) and of the falling half
      (TFall, grows with Af) in closed form;
   3. T(Af) = MAX(TRise, TFall) is smallest where TRise = TFall: the root of
      g = LN(TRise/TFall) in z = LN(Af/(1 - Af)), where g is nearly linear
      near the root (the peak torques scale like 1/Af and 1/(1 - Af), plus
      gravity).  Safeguarded secant from Af = 0.5 (a slope guess for the
      second point), Illinois false position once the root is bracketed,
      bisection when a step leaves the bracket; an end of [0.1, 0.9] is only
      evaluated when a step points beyond it, and is the optimum when g keeps
      its sign there (the thesis bisects over the whole interval);
   4. with friction, the Coulomb sign is smoothed like st_lib/dynamics does
      (F_SmoothSign at x = 1/T): the first evaluation uses the exact sign of
      eq. 3-55, every later one smooths at the best T so far, and the result
      is iterated at its own T until it moves by less than 1e-8 (relative).
   FixedAf = TRUE skips step 3 (T for the given Af only).

   Background task use: each call does at most StepsPerCall steps (one step =
   one path node, or the profile table, or one evaluation of an Af: about
   241 samples); StepsPerCall <= 0 runs to the end in one call.  Progress
   estimates the fraction done.

   PLCopen conventions: the rising edge of Execute latches every input and
   starts (a new rising edge restarts); Busy while working; then Done or
   Error (with ErrorID), held while Execute stays TRUE and for one call after
   Execute is seen FALSE (one call only if Execute was already FALSE).  Busy,
   Done and Error are exclusive.  The results stay valid until the next start.
   =========================================================================== *)
FUNCTION_BLOCK FB_TimeOptimalPickPlace
VAR_INPUT
    Execute      : BOOL;              (* rising edge: latch the inputs and start *)
    P1           : ST_Vec3;           (* pick point, m *)
    P2           : ST_Vec3;           (* place point, m *)
    Height       : LREAL;             (* lift delta of the ellipse, m *)
    A            : LREAL := 0.125;    (* jerk factor a of the modified sine, - *)
    FixedAf      : BOOL;              (* TRUE: use Af as given, find T only *)
    Af           : LREAL := 0.5;      (* asymmetry when FixedAf, - *)
    UseFriction  : BOOL;              (* TRUE: model with the joint friction of Mass *)
    Geo          : ST_DeltaGeometry;  (* robot geometry *)
    Mass         : ST_DeltaMass;      (* mass and friction parameters *)
    Limits       : ST_PlanLimits;     (* bounds of eq. 3-65 (N*m, rad/s, rad/s^2) *)
    StepsPerCall : INT;               (* work per call (<= 0: all) *)
END_VAR
VAR_OUTPUT
    Done        : BOOL;           (* the optimum is available *)
    Busy        : BOOL;           (* working *)
    Error       : BOOL;           (* failed, see ErrorID *)
    ErrorID     : E_PlanError;    (* PlanOk, PlanBadInput, PlanUnreachable, PlanSingular, PlanInfeasible *)
    Progress    : LREAL;          (* fraction of the work done, 0..1 *)
    OptimalAf   : LREAL;          (* Af of the optimum, - *)
    MotionTime  : LREAL;          (* smallest T, s *)
    TimeRise    : LREAL;          (* smallest T of the rising half at OptimalAf, s *)
    TimeFall    : LREAL;          (* smallest T of the falling half at OptimalAf, s *)
    PeakTorque  : T_Joint3;       (* max |tau| per joint over the samples at the optimum, N*m *)
    Binding     : E_PlanBinding;  (* constraint that sets MotionTime *)
    BindingAxis : INT;            (* its joint, 1..3 *)
    BindingU    : LREAL;          (* where it binds, u = t/T *)
    Evaluations : INT;            (* evaluations of an Af (one sample pass each) *)
END_VAR
VAR
    Trig    : R_TRIG;
    State   : INT;                (* 0 idle, 1 path table, 2 profile, 3 search Af,
                                     6 polish, 7 peaks, 8 done, 9 error *)
    ShownLow : BOOL;              (* Done/Error already shown once with Execute FALSE *)
    LA, LAf : LREAL;              (* latched A and Af *)
    LFixed  : BOOL;
    LGeo    : ST_DeltaGeometry;
    LMass   : ST_DeltaMass;
    Path    : ST_EllipsePath;
    Model   : ST_PlanModel;
    Tab     : ST_PlanPathTable;
    Prof    : ST_PlanProfileTable;
    Coef    : ST_PlanPathCoef;
    Ev, Best : ST_PlanEval;
    Lo, Hi, GLo, GHi, Zc, Gc : LREAL;  (* Illinois bracket: z = LN(Af/(1-Af)) and g at its ends *)
    Xc      : LREAL;              (* Af being evaluated, - *)
    Side    : INT;                (* end of the bracket moved last time (-1 low, +1 high) *)
    LoKnown, HiKnown : BOOL;      (* g evaluated at Lo / Hi *)
    ZLow, ZHigh : LREAL;          (* z of AfLow, AfHigh *)
    Zp, Gp, Zl, Gl : LREAL;       (* the two last points (z, g) *)
    NPts    : INT;                (* points of the search so far *)
    Iter    : INT;
    Polish  : INT;
    PeaksDone : BOOL;             (* PeakTorque already computed by the last polish step *)
    TPrev   : LREAL;
    StepsDone : INT;              (* steps since the start *)
    Budget  : INT;                (* steps left in this call *)
    Finish  : E_PlanError;        (* result to publish at the end of this call *)
    Lim     : ST_PlanLimits;
    Ok      : BOOL;
    Stored  : BOOL;               (* result of the table builders (TRUE: indices in range) *)
    Inside  : BOOL;               (* Zc strictly inside the bracket (Lo, Hi) *)
END_VAR
VAR CONSTANT
    AfLow   : LREAL := 0.1;       (* search interval of Af (section 3.4.2) *)
    AfHigh  : LREAL := 0.9;
    SlopeGuess : LREAL := 0.3;    (* -dg/dz for the second point (0.27 on the thesis paths), - *)
    ZTol    : LREAL := 1.0E-9;    (* bracket width in z at which the search stops, - *)
    GTol    : LREAL := 1.0E-6;    (* |LN(TRise/TFall)| at which the search stops (T to ~5e-7), - *)
    MaxIter : INT := 40;          (* Illinois iterations at most *)
    MaxPolish : INT := 8;         (* smoothing iterations at most *)
END_VAR
VAR CONSTANT
    GC_PlanNodes : INT := 32;  (* table size, see PlanTypes.st *)
END_VAR

Trig(CLK := Execute);
IF Trig.Q THEN
    (* latch and validate *)
    LA := A;  LAf := Af;  LFixed := FixedAf;  LGeo := Geo;  LMass := Mass;  Lim := Limits;
    IF NOT UseFriction THEN
        LMass.ViscousFriction := 0.0;
        LMass.CoulombFriction := 0.0;
    END_IF;
    Done := FALSE;  Error := FALSE;  ErrorID := PlanOk;  ShownLow := FALSE;
    OptimalAf := 0.0;  MotionTime := 0.0;  TimeRise := 0.0;  TimeFall := 0.0;
    PeakTorque[1] := 0.0;  PeakTorque[2] := 0.0;  PeakTorque[3] := 0.0;
    Binding := BindNone;  BindingAxis := 0;  BindingU := 0.0;
    Evaluations := 0;  Progress := 0.0;  StepsDone := 0;  Polish := 0;  PeaksDone := FALSE;
    Tab.Filled := 0;
    Path := F_EllipsePathMake(P1, P2, Height);
    Ok := (Path.Error = PlanOk) AND F_ModSineValid(LA, 0.5)
          AND F_IsFiniteBounded(Lim.TorqueMax, 1.0E6) AND (Lim.TorqueMax > 0.0)
          AND F_IsFiniteBounded(Lim.VelMax, 1.0E6) AND (Lim.VelMax > 0.0)
          AND F_IsFiniteBounded(Lim.AccMax, 1.0E9) AND (Lim.AccMax > 0.0)
          AND (Lim.Margin >= 0.0) AND (Lim.Margin < 0.5)
          AND F_IsFiniteBounded(LMass.ViscousFriction, 1.0E6) AND (LMass.ViscousFriction >= 0.0)
          AND F_IsFiniteBounded(LMass.CoulombFriction, 1.0E6) AND (LMass.CoulombFriction >= 0.0)
          AND F_IsFiniteBounded(LMass.FrictionEps, 1.0E6)
          AND F_IsFiniteBounded(LMass.MotorInertia, 1.0E6) AND (LMass.MotorInertia >= 0.0)
          AND F_IsFiniteBounded(LMass.GearRatio, 1.0E6)
          AND F_IsFiniteBounded(LMass.ArmMass, 1.0E6) AND (LMass.ArmMass >= 0.0)
          AND F_IsFiniteBounded(LMass.ElbowMass, 1.0E6) AND (LMass.ElbowMass >= 0.0)
          AND F_IsFiniteBounded(LMass.RodMass, 1.0E6) AND (LMass.RodMass >= 0.0)
          AND F_IsFiniteBounded(LMass.PlatformMass, 1.0E6) AND (LMass.PlatformMass >= 0.0)
          AND F_IsFiniteBounded(LMass.Gravity, 1.0E6);
    IF LFixed THEN
        Ok := Ok AND F_ModSineValid(LA, LAf);
    END_IF;
    IF Ok THEN
        Model.Viscous := LMass.ViscousFriction;
        Model.Coulomb := LMass.CoulombFriction;
        Model.Eps := LMass.FrictionEps;
        Model.TauLim := Lim.TorqueMax * (1.0 - Lim.Margin);
        Model.VelLim := Lim.VelMax * (1.0 - Lim.Margin);
        Model.AccLim := Lim.AccMax * (1.0 - Lim.Margin);
        State := 1;
        Busy := TRUE;
    ELSE
        State := 9;
        Busy := FALSE;
        Error := TRUE;
        ErrorID := PlanBadInput;
        ShownLow := NOT Execute;
        RETURN;
    END_IF;
ELSIF (State = 8) OR (State = 9) THEN
    (* hold Done / Error while Execute is TRUE, and for one call after it falls *)
    IF NOT Execute THEN
        IF ShownLow THEN
            Done := FALSE;
            Error := FALSE;
            State := 0;
        ELSE
            ShownLow := TRUE;
        END_IF;
    END_IF;
    RETURN;
ELSIF State = 0 THEN
    RETURN;
END_IF;

IF StepsPerCall > 0 THEN
    Budget := StepsPerCall;
ELSE
    Budget := 32767;
END_IF;
Finish := PlanOk;

WHILE (Budget > 0) AND (State >= 1) AND (State <= 7) DO
    Budget := Budget - 1;
    StepsDone := StepsDone + 1;
    CASE State OF
    1:  (* one node of the path table *)
        Coef := F_PlanPathCoefAt(LGeo, LMass, Path, INT_TO_LREAL(Tab.Filled) / INT_TO_LREAL(GC_PlanNodes));
        IF Coef.Error <> PlanOk THEN
            Finish := Coef.Error;
            State := 9;
        ELSE
            Stored := F_PlanTableSetNode(Tab := Tab, J := Tab.Filled, Coef := Coef);
            Tab.Filled := Tab.Filled + 1;
            IF Tab.Filled > GC_PlanNodes THEN
                Stored := F_PlanTableFinish(Tab := Tab);
                State := 2;
            END_IF;
        END_IF;
    2:  (* profile table of the jerk factor *)
        Stored := F_PlanProfileBuild(Prof := Prof, A := LA);
        IF LFixed THEN
            Ev := F_PlanEvalAf(Tab, Prof, LAf, Model, 0.0, 0.0);
            Evaluations := Evaluations + 1;
            Best := Ev;
            State := 6;
        ELSE
            ZLow := LN(AfLow / (1.0 - AfLow));
            ZHigh := LN(AfHigh / (1.0 - AfHigh));
            Lo := ZLow;  Hi := ZHigh;  LoKnown := FALSE;  HiKnown := FALSE;
            NPts := 0;  Iter := 0;  Side := 0;
            State := 3;
        END_IF;
    3:  (* one step of the search for the root of g(z) *)
        IF NPts = 0 THEN
            Zc := 0.0;
        ELSIF LoKnown AND HiKnown THEN
            Zc := (Lo * GHi - Hi * GLo) / (GHi - GLo);        (* false position *)
        ELSIF (NPts >= 2) AND (Gl <> Gp) THEN
            Zc := Zl - Gl * (Zl - Zp) / (Gl - Gp);            (* secant *)
        ELSE
            Zc := Zl + Gl / SlopeGuess;
        END_IF;
        Inside := (Zc > Lo) AND (Zc < Hi);
        IF NOT Inside THEN
            IF (Zc >= Hi) AND NOT HiKnown THEN
                Zc := Hi;
            ELSIF (Zc <= Lo) AND NOT LoKnown THEN
                Zc := Lo;
            ELSE
                Zc := 0.5 * (Lo + Hi);
            END_IF;
        END_IF;
        IF Zc >= ZHigh THEN
            Xc := AfHigh;
        ELSIF Zc <= ZLow THEN
            Xc := AfLow;
        ELSE
            Xc := 1.0 / (1.0 + EXP(-Zc));
        END_IF;
        IF NPts = 0 THEN
            Ev := F_PlanEvalAf(Tab, Prof, Xc, Model, 0.0, 0.0);
            Best := Ev;
        ELSE
            Ev := F_PlanEvalAf(Tab, Prof, Xc, Model, F_PlanXRef(Model, Best.T), 0.0);
            IF Ev.T < Best.T THEN
                Best := Ev;
            END_IF;
        END_IF;
        Evaluations := Evaluations + 1;
        Iter := Iter + 1;
        Gc := F_PlanLogRatio(Ev);
        Zp := Zl;  Gp := Gl;  Zl := Zc;  Gl := Gc;  NPts := NPts + 1;
        IF Gc > 0.0 THEN
            IF Zc >= ZHigh THEN
                State := 6;  (* the rising half rules even at Af = 0.9 *)
            END_IF;
            IF LoKnown AND HiKnown AND (Side = -1) THEN
                GHi := 0.5 * GHi;   (* Illinois *)
            END_IF;
            Lo := Zc;  GLo := Gc;  LoKnown := TRUE;  Side := -1;
        ELSIF Gc < 0.0 THEN
            IF Zc <= ZLow THEN
                State := 6;  (* the falling half rules even at Af = 0.1 *)
            END_IF;
            IF LoKnown AND HiKnown AND (Side = 1) THEN
                GLo := 0.5 * GLo;
            END_IF;
            Hi := Zc;  GHi := Gc;  HiKnown := TRUE;  Side := 1;
        END_IF;
        IF (ABS(Gc) <= GTol) OR (LoKnown AND HiKnown AND (Hi - Lo < ZTol)) OR (Iter >= MaxIter) THEN
            State := 6;
        END_IF;
    6:  (* smooth Coulomb sign: T at XRef = 1/T until it settles (peaks at that T too) *)
        IF NOT Best.Feasible THEN
            Finish := PlanInfeasible;
            State := 9;
        ELSIF (Model.Coulomb > 0.0) AND (Model.Eps > 0.0) AND (Best.T > 0.0) AND (Polish < MaxPolish) THEN
            TPrev := Best.T;
            Best := F_PlanEvalAf(Tab, Prof, Best.Af, Model, 1.0 / TPrev, 1.0 / TPrev);
            Evaluations := Evaluations + 1;
            Polish := Polish + 1;
            IF ABS(Best.T - TPrev) <= 1.0E-8 * TPrev THEN
                PeakTorque := Best.PeakTorque;  (* at TPrev, within 1e-8 of Best.T *)
                PeaksDone := TRUE;
                State := 7;
            END_IF;
        ELSE
            State := 7;
        END_IF;
    7:  (* peak torques at the optimum *)
        IF NOT (Best.T > 0.0) THEN
            Finish := PlanInfeasible;
            State := 9;
        ELSE
            IF NOT PeaksDone THEN
                Ev := F_PlanEvalAf(Tab, Prof, Best.Af, Model, F_PlanXRef(Model, Best.T), 1.0 / Best.T);
                Evaluations := Evaluations + 1;
                PeakTorque := Ev.PeakTorque;
            END_IF;
            OptimalAf := Best.Af;
            MotionTime := Best.T;
            TimeRise := Best.TRise;
            TimeFall := Best.TFall;
            Binding := Best.Binding;
            BindingAxis := Best.BindAxis;
            BindingU := Best.BindU;
            State := 8;
        END_IF;
    END_CASE;
END_WHILE;

IF State = 8 THEN
    Busy := FALSE;
    Done := TRUE;
    Progress := 1.0;
    ShownLow := NOT Execute;
ELSIF State = 9 THEN
    Busy := FALSE;
    Error := TRUE;
    ErrorID := Finish;
    ShownLow := NOT Execute;
ELSE
    (* about GC_PlanNodes + 1 node steps and a dozen evaluations *)
    Progress := MIN(0.99, INT_TO_LREAL(StepsDone) / INT_TO_LREAL(GC_PlanNodes + 10));
END_IF;
END_FUNCTION_BLOCK
