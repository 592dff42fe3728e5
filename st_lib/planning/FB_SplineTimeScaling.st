(* ===========================================================================
   FB_SplineTimeScaling - a torque-rate limited, near time-optimal C2 time
   scaling of the elliptical pick-and-place path (issue 12, beyond the
   thesis): the quintic B-spline S(u) of F_SplineProfile.st and the smallest
   T for which every joint keeps |tau| <= TorqueMax, |qd| <= VelMax,
   |qdd| <= AccMax (Limits, derated by Limits.Margin at the samples, as
   FB_TimeOptimalPickPlace) and |dtau/dt| <= TorqueRateMax.  Frictionless
   model (the friction parameters of Mass are not used).

   Method: T(S) is the largest required T over 301 samples of u
   (F_SplineObjectiveAt, closed form per sample).  Its p-norm mean is
   minimised over the 26 free coefficients by Levenberg-Marquardt steps on
   the Gauss-Newton matrix of the p-norm (exact gradient; band + rank one,
   F_SplineLmStep),
   for P = 20, 80, 320, 1280, 5120, 10000 in turn (continuation: a smooth
   stand-in that approaches the maximum; the first three on every 4th
   sample); the best shape by the exact maximum on all samples is kept.
   T is then recomputed on 1001 samples (between them the bounds hold to
   ~1e-4), and the peaks at that T on the 301 samples.

   Background task use: each call does at most StepsPerCall steps (one
   step = one path node, the basis table, one evaluation of a shape with
   its gradient and Gauss-Newton matrix and the step's band solve, the
   final T or the peaks: at most ~0.25 ms); StepsPerCall <= 0 runs to the end
   in one call.  Measured for path 1 (BM_Plan_SplineSliced10): StepsPerCall
   = 10 gives 15 calls of <= 0.6 ms.

   PLCopen conventions as FB_TimeOptimalPickPlace: the rising edge of
   Execute latches the inputs and starts; Busy while working; then Done or
   Error (ErrorID), held while Execute stays TRUE and for one call after.
   =========================================================================== *)
FUNCTION_BLOCK FB_SplineTimeScaling
VAR_INPUT
    Execute       : BOOL;              (* rising edge: latch the inputs and start *)
    P1            : ST_Vec3;           (* pick point, m *)
    P2            : ST_Vec3;           (* place point, m *)
    Height        : LREAL;             (* lift delta of the ellipse, m *)
    Geo           : ST_DeltaGeometry;  (* robot geometry *)
    Mass          : ST_DeltaMass;      (* mass parameters (friction not used) *)
    Limits        : ST_PlanLimits;     (* bounds of eq. 3-65 (N*m, rad/s, rad/s^2) and margin *)
    TorqueRateMax : LREAL := 2000.0;   (* bound of |dtau/dt| per joint, N*m/s *)
    StepsPerCall  : INT;               (* work per call (<= 0: all) *)
END_VAR
VAR_OUTPUT
    Done        : BOOL;              (* the time scaling is available *)
    Busy        : BOOL;              (* working *)
    Error       : BOOL;              (* failed, see ErrorID *)
    ErrorID     : E_PlanError;       (* PlanOk, PlanBadInput, PlanUnreachable, PlanSingular, PlanInfeasible *)
    Progress    : LREAL;             (* fraction of the work done, 0..1 *)
    MotionTime  : LREAL;             (* T, s *)
    Profile     : ST_SplineProfile;  (* the time scaling S(u), for FB_PickPlaceTrajectory *)
    PeakTorque  : T_Joint3;          (* max |tau| per joint at T (the 301 planner samples), N*m *)
    PeakTorqueRate : T_Joint3;       (* max |dtau/dt| per joint at T, N*m/s *)
    Evaluations : INT;               (* shape evaluations (on 76 or 301 samples), - *)
END_VAR
VAR
    Trig    : R_TRIG;
    State   : INT;                   (* 0 idle, 1 path table, 2 basis, 3 stage start,
                                        5 line search, 6 final T, 7 peaks, 8 done, 9 error *)
    ShownLow : BOOL;
    Path    : ST_EllipsePath;
    LGeo    : ST_DeltaGeometry;
    LMass   : ST_DeltaMass;
    Lim     : ST_PlanLimits;
    Model   : ST_PlanModel;
    RateLim : LREAL;
    Tab     : ST_PlanPathTable;
    Coef    : ST_PlanPathCoef;
    Bt      : ST_SplineBasisTable;
    Warm    : T_SplineWarm;          (* torque-rate roots at the samples from the last evaluation (F_SplineSampleAt) *)
    Poly    : T_SplinePoly;          (* the basis as polynomials, for the final T *)
    WarmNone, Zero3 : T_Joint3;      (* no root known: the final T and the peaks (Zero3 stays 0) *)
    Basis   : ST_SplineBasis;
    Smp     : ST_SplineSample;
    Obj     : ST_SplineObjective;
    Shape   : ST_SplineProfile;
    Xv, Xt, Gv, GTrial, Dv, BestX : T_SplineFree;
    Hv, HTrial : T_SplineHess;       (* band parts of the Gauss-Newton matrices at Xv and at the trial *)
    Cv      : LREAL;                 (* rank-one weight of Hv (F_SplineLmStep), 1/s *)
    Lambda  : LREAL;                 (* Levenberg-Marquardt damping, - *)
    PStage  : INT;                   (* 1..6: P = 20, 80, 320, 1280, 5120, 10000 *)
    PExp    : INT;                   (* exponent of the p-norm *)
    Stride  : INT;                   (* every Stride-th planner sample in this stage *)
    TRef    : LREAL;                 (* its scale, s *)
    F0, Ft, FPrev, TFine, U, Xinv : LREAL;
    TSkipFine : LREAL;               (* bounds below it are not solved in the final T, s *)
    BestT   : LREAL;                 (* smallest T on all 301 samples so far (of BestX), s *)
    TCur    : LREAL;                 (* largest required T of Xv on its stage's samples (0: not known), s *)
    Iter, I, J, K : INT;
    StepsDone : INT;
    Budget  : INT;
    Finish  : E_PlanError;
    Ok      : BOOL;
    Summed  : BOOL;                  (* a bound entered the sums (F_SplineSampleAt; not used here) *)
    NextStage : BOOL;
END_VAR
VAR CONSTANT
    GC_PlanNodes : INT := 32;        (* table size, see PlanTypes.st *)
    GC_SplineSamples : INT := 300;   (* intervals of the planner's samples *)
    GC_SplineFine : INT := 1000;     (* intervals of the final check *)
    CoarseStages : INT := 3;         (* stages 1..3 (P <= 320) on every 4th sample (76 of 301) *)
    CoarseStride : INT := 4;
    PLast : INT := 10000;            (* the last stage's P *)
    StageIter : INT := 100;          (* accepted steps per stage at most *)
    StageTol : LREAL := 1.0E-5;      (* a stage ends when a step gains less than this fraction of F *)
    LambdaStart : LREAL := 1.0E-3;   (* damping at the start of a stage, - *)
    FloorFactor : LREAL := 0.95;     (* a trial's largest T is expected above this fraction of the current one *)
END_VAR

Trig(CLK := Execute);
IF Trig.Q THEN
    LGeo := Geo;  LMass := Mass;  Lim := Limits;  RateLim := TorqueRateMax;
    Done := FALSE;  Error := FALSE;  ErrorID := PlanOk;  ShownLow := FALSE;
    MotionTime := 0.0;  Evaluations := 0;  Progress := 0.0;  StepsDone := 0;
    FOR I := 1 TO 3 DO
        PeakTorque[I] := 0.0;
        PeakTorqueRate[I] := 0.0;
    END_FOR;
    Tab.Filled := 0;
    Path := F_EllipsePathMake(P1, P2, Height);
    Ok := (Path.Error = PlanOk)
          AND F_IsFiniteBounded(Lim.TorqueMax, 1.0E6) AND (Lim.TorqueMax > 0.0)
          AND F_IsFiniteBounded(Lim.VelMax, 1.0E6) AND (Lim.VelMax > 0.0)
          AND F_IsFiniteBounded(Lim.AccMax, 1.0E9) AND (Lim.AccMax > 0.0)
          AND (Lim.Margin >= 0.0) AND (Lim.Margin < 0.5)
          AND F_IsFiniteBounded(RateLim, 1.0E9) AND (RateLim > 0.0)
          AND F_IsFiniteBounded(LMass.MotorInertia, 1.0E6) AND (LMass.MotorInertia >= 0.0)
          AND F_IsFiniteBounded(LMass.GearRatio, 1.0E6)
          AND F_IsFiniteBounded(LMass.ArmMass, 1.0E6) AND (LMass.ArmMass >= 0.0)
          AND F_IsFiniteBounded(LMass.ElbowMass, 1.0E6) AND (LMass.ElbowMass >= 0.0)
          AND F_IsFiniteBounded(LMass.RodMass, 1.0E6) AND (LMass.RodMass >= 0.0)
          AND F_IsFiniteBounded(LMass.PlatformMass, 1.0E6) AND (LMass.PlatformMass >= 0.0)
          AND F_IsFiniteBounded(LMass.Gravity, 1.0E6);
    IF Ok THEN
        LMass.ViscousFriction := 0.0;
        LMass.CoulombFriction := 0.0;
        Model.Viscous := 0.0;
        Model.Coulomb := 0.0;
        Model.Eps := 0.0;
        Model.TauLim := Lim.TorqueMax * (1.0 - Lim.Margin);
        Model.VelLim := Lim.VelMax * (1.0 - Lim.Margin);
        Model.AccLim := Lim.AccMax * (1.0 - Lim.Margin);
        RateLim := RateLim * (1.0 - Lim.Margin);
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
    NextStage := FALSE;
    CASE State OF
    1:  (* one node of the path table *)
        Coef := F_PlanPathCoefAt(LGeo, LMass, Path, INT_TO_LREAL(Tab.Filled) / INT_TO_LREAL(GC_PlanNodes));
        IF Coef.Error <> PlanOk THEN
            Finish := Coef.Error;
            State := 9;
        ELSE
            Ok := F_PlanTableSetNode(Tab := Tab, J := Tab.Filled, Coef := Coef);
            Tab.Filled := Tab.Filled + 1;
            IF Tab.Filled > GC_PlanNodes THEN
                Ok := F_PlanTableFinish(Tab := Tab);
                State := 2;
            END_IF;
        END_IF;
    2:  (* basis at the samples; the start shape: the smoothstep of degree 7 at the Greville abscissae *)
        FOR K := 0 TO GC_SplineSamples DO
            Bt.B[K] := F_SplineBasisAt(INT_TO_LREAL(K) / INT_TO_LREAL(GC_SplineSamples));
        END_FOR;
        FOR K := 1 TO 26 DO
            U := 0.0;
            FOR J := K + 3 TO K + 7 DO
                U := U + F_SplineKnot(J);
            END_FOR;
            U := U / 5.0;
            Xv[K] := U * U * U * U * (35.0 + U * (-84.0 + U * (70.0 - 20.0 * U)));
        END_FOR;
        FOR K := 0 TO GC_SplineSamples DO
            Warm[K] := Zero3;
        END_FOR;
        Ok := F_SplinePolyFill(Poly := Poly);  (* for the final T's 1001 samples *)
        PStage := 1;
        BestX := Xv;
        BestT := 1.0E30;
        TCur := 0.0;
        State := 3;
    3:  (* start of a stage: objective, gradient and Gauss-Newton matrix at the current point, first step *)
        PExp := 20;
        FOR I := 2 TO PStage DO
            PExp := MIN(PExp * 4, PLast);
        END_FOR;
        Shape := F_SplineFromFree(Xv);
        IF PStage <= CoarseStages THEN
            Stride := CoarseStride;
        ELSE
            Stride := 1;
        END_IF;
        IF TCur <= 0.0 THEN
            Obj := F_SplineObjectiveAt(Tab := Tab, Bt := Bt, Prof := Shape, Grad := Gv, Hess := Hv, Warm := Warm, Model := Model,
                                       RateLim := RateLim, PInt := 1, TRef := 1.0, Samples := GC_SplineSamples, Stride := Stride,
                                       TFloor := 0.0);
            TRef := Obj.TMax;
        ELSE
            TRef := TCur;
        END_IF;
        Obj := F_SplineObjectiveAt(Tab := Tab, Bt := Bt, Prof := Shape, Grad := Gv, Hess := Hv, Warm := Warm, Model := Model,
                                   RateLim := RateLim, PInt := PExp, TRef := TRef, Samples := GC_SplineSamples, Stride := Stride,
                                   TFloor := FloorFactor * TRef);
        Evaluations := Evaluations + 1;
        IF Obj.Repeated THEN
            Evaluations := Evaluations + 1;
        END_IF;
        IF Obj.Infeasible THEN
            Finish := PlanInfeasible;
            State := 9;
        ELSE
            TCur := Obj.TMax;
            IF (Stride = 1) AND (Obj.TMax < BestT) THEN  (* a coarse maximum may be too low: not compared *)
                BestT := Obj.TMax;
                BestX := Xv;
            END_IF;
            F0 := Obj.Smooth;
            Cv := Obj.RankOne;
            Iter := 0;
            Lambda := LambdaStart;
            IF F_SplineLmStep(H := Hv, Gv := Gv, Dv := Dv, Lambda := Lambda, C := Cv) THEN
                State := 5;
            ELSE
                NextStage := TRUE;  (* zero gradient *)
            END_IF;
        END_IF;
    5:  (* one Levenberg-Marquardt trial: accepted when F decreases (then less damping), else more damping *)
        FOR I := 1 TO 26 DO
            Xt[I] := Xv[I] + Dv[I];
        END_FOR;
        Shape := F_SplineFromFree(Xt);
        Obj := F_SplineObjectiveAt(Tab := Tab, Bt := Bt, Prof := Shape, Grad := GTrial, Hess := HTrial, Warm := Warm, Model := Model,
                                   RateLim := RateLim, PInt := PExp, TRef := TRef, Samples := GC_SplineSamples, Stride := Stride,
                                   TFloor := FloorFactor * TCur);
        Evaluations := Evaluations + 1;
        IF Obj.Repeated THEN
            Evaluations := Evaluations + 1;
        END_IF;
        Ft := Obj.Smooth;
        IF (NOT Obj.Infeasible) AND (Stride = 1) AND (Obj.TMax < BestT) THEN
            BestT := Obj.TMax;
            BestX := Xt;
        END_IF;
        IF (NOT Obj.Infeasible) AND (Ft < F0) THEN
            Xv := Xt;
            TCur := Obj.TMax;
            Gv := GTrial;
            Hv := HTrial;
            Cv := Obj.RankOne;
            FPrev := F0;
            F0 := Ft;
            Iter := Iter + 1;
            Lambda := MAX(Lambda / 4.0, 1.0E-9);
            IF (Iter >= StageIter) OR (FPrev - F0 < StageTol * F0) THEN
                NextStage := TRUE;
            END_IF;
        ELSE
            Lambda := Lambda * 8.0;
            IF Lambda > 1.0E6 THEN
                NextStage := TRUE;
            END_IF;
        END_IF;
        IF NOT NextStage THEN
            IF NOT F_SplineLmStep(H := Hv, Gv := Gv, Dv := Dv, Lambda := Lambda, C := Cv) THEN
                NextStage := TRUE;
            END_IF;
        END_IF;
    6:  (* T on the fine grid with the best shape *)
        Shape := F_SplineFromFree(BestX);
        TSkipFine := FloorFactor * MIN(BestT, 1.0E6);  (* only the maximum is wanted: bounds below it are not solved *)
        REPEAT
            TFine := 0.0;
            FOR K := 0 TO GC_SplineFine DO
                Basis := F_SplineBasisPoly(Poly := Poly, U := INT_TO_LREAL(K) / INT_TO_LREAL(GC_SplineFine));
                WarmNone := Zero3;
                Summed := F_SplineSampleAt(Res := Smp, Tab := Tab, Basis := Basis, Prof := Shape, Warm := WarmNone,
                                           Model := Model, RateLim := RateLim, X := 0.0, TRef := 0.0, PInt := 1,
                                           RMin := 0.0, TSkip := TSkipFine);
                TFine := MAX(TFine, Smp.TReq);
            END_FOR;
            Ok := TFine >= TSkipFine;  (* else the maximum is below the guess: once more, every bound solved *)
            TSkipFine := 0.0;
        UNTIL Ok
        END_REPEAT;
        IF NOT (TFine > 0.0) THEN
            Finish := PlanInfeasible;
            State := 9;
        ELSE
            State := 7;
        END_IF;
    7:  (* peaks at T, on the planner's samples *)
        Xinv := 1.0 / TFine;
        FOR K := 0 TO GC_SplineSamples DO
            WarmNone := Zero3;
            Summed := F_SplineSampleAt(Res := Smp, Tab := Tab, Basis := Bt.B[K], Prof := Shape, Warm := WarmNone,
                                       Model := Model, RateLim := RateLim, X := Xinv, TRef := 0.0, PInt := 1,
                                       RMin := 0.0, TSkip := 0.0);
            FOR I := 1 TO 3 DO
                PeakTorque[I] := MAX(PeakTorque[I], Smp.Tau[I]);
                PeakTorqueRate[I] := MAX(PeakTorqueRate[I], Smp.Rate[I]);
            END_FOR;
        END_FOR;
        MotionTime := TFine;
        Profile := Shape;
        State := 8;
    END_CASE;
    IF NextStage THEN
        IF PExp >= PLast THEN
            State := 6;
        ELSE
            PStage := PStage + 1;
            IF Stride = 1 THEN  (* else the coarse stage's last point goes on *)
                Xv := BestX;
                TCur := BestT;
            END_IF;
            State := 3;
        END_IF;
    END_IF;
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
    (* about GC_PlanNodes + 1 node steps and some 100 evaluations *)
    Progress := MIN(0.99, INT_TO_LREAL(StepsDone) / INT_TO_LREAL(GC_PlanNodes + 120));
END_IF;
END_FUNCTION_BLOCK
