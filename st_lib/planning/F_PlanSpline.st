(* ===========================================================================
   F_PlanSpline.st - building blocks of FB_SplineTimeScaling: a torque-rate
   limited, near time-optimal B-spline time scaling of the ellipse (issue 12,
   beyond the thesis; the thesis's search is F_PlanTimeOptimal.st).

   Along the path q = q(s) with s = S(u), u = t/T, x = 1/T (eq. 3-49..3-55,
   friction excluded):
     tau      = (Ms*S'' + Cs*S'^2)*x^2 + Ns
     dtau/dt  = (Ms_s*S'*S'' + Ms*S''' + Cs_s*S'^3 + 2*Cs*S'*S'')*x^3 + Ns_s*S'*x
     qd = Q1*S'*x,  qdd = (Q1*S'' + Q2*S'^2)*x^2
   (Ms_s = dMs/ds, ...).  For one sample, the smallest T meeting each bound
   is closed form (torque, speed, acceleration) or the root of a monotone
   cubic (torque rate); the smallest T of a shape S is the largest over the
   samples.
   The path table is the one of the thesis's search (ST_PlanPathTable,
   32 cubic pieces in s); its cubics also give the derivatives in s.
   The planner descends a smooth stand-in of that largest T, the p-norm
   F = TRef*(SUM(((T_c/TRef)^P)/M)^(1/P) over every torque and torque-rate
   bound c of every joint and sample (M = 301 samples, TRef a scale), with
   its exact gradient in the free coefficients: dF/dT_c =
   (F/SUM)*(T_c/TRef)^(P-1)/TRef, and dT_c/dCoef from the derivatives of the
   bound in (S, S', S'', S''') times the basis.  Speed and acceleration are
   far from binding on the thesis robot (<= 30 % of T): they enter TMax only.
   =========================================================================== *)

(* the data types of this file are in PlanTypes.st: declared before every POU for single-file compilers *)

(* F_SplinePowInt - X^N for N >= 0 by repeated squaring *)
FUNCTION F_SplinePowInt : LREAL
VAR_INPUT
    X : LREAL;  (* base, - *)
    N : INT;    (* exponent, >= 0 *)
END_VAR
VAR
    R, B : LREAL;
    E : INT;
END_VAR
R := 1.0;
B := X;
E := N;
WHILE E > 0 DO
    IF (E MOD 2) = 1 THEN
        R := R * B;
    END_IF;
    B := B * B;
    E := E / 2;
END_WHILE;
F_SplinePowInt := R;
END_FUNCTION

(* F_SplineSampleAt - the required T of the shape at one sample, and with
   X > 0 the torques and torque rates at T = 1/X.  Model holds the bounds
   (already derated by the margin), RateLim the torque-rate bound. *)
FUNCTION F_SplineSampleAt : ST_SplineSample
VAR_IN_OUT
    Tab   : ST_PlanPathTable;  (* finished path table *)
    Basis : ST_SplineBasis;    (* basis at the sample *)
    Prof  : ST_SplineProfile;  (* shape *)
END_VAR
VAR_INPUT
    Model   : ST_PlanModel;  (* bounds of torque, speed, acceleration (friction unused) *)
    RateLim : LREAL;         (* bound of |dtau/dt|, N*m/s *)
    X       : LREAL;         (* > 0: also Tau and Rate at T = 1/X, 1/s *)
    TRef    : LREAL;         (* > 0: also PSum and the G sums with this scale, s *)
    PInt    : INT;           (* exponent P of the p-norm, 1..1000 *)
END_VAR
VAR
    Res : ST_SplineSample;
    Pt : ST_ProfilePoint;
    Y, Tl, S, S1, S2, S3, Ms, Cs, Ns, Q1, Q2, Dms, Dcs, Dns, Aq, Up, Dn, Tr, R3, R1, Tn, Fv, Dv : LREAL;
    D2ms, D2cs, D2ns, Nl, Tc, Dq, Sg3, Sg1, Das, Wp, Wg, Cap : LREAL;
    B : DINT;
    I, It : INT;
END_VAR
VAR CONSTANT
    GC_PlanNodes : INT := 32;  (* table size, see PlanTypes.st *)
END_VAR
Pt := F_SplineCombine(Basis := Basis, Prof := Prof);
S := Pt.S;
S1 := Pt.V;
S2 := Pt.A;
S3 := Pt.J;
Res.Sd := S1;
Y := S * INT_TO_LREAL(GC_PlanNodes);
IF Y > 0.0 THEN
    B := TRUNC(Y);
ELSE
    B := 0;
END_IF;
IF B < 1 THEN
    B := 1;
ELSIF B > INT_TO_DINT(GC_PlanNodes) - 2 THEN
    B := INT_TO_DINT(GC_PlanNodes) - 2;
END_IF;
Tl := Y - DINT_TO_LREAL(B);
Nl := INT_TO_LREAL(GC_PlanNodes);
Cap := 1.0 + 500.0 / INT_TO_LREAL(MAX(PInt, 1));  (* Cap^P < 1e217: no overflow *)
FOR I := 1 TO 3 DO
    Ms := Tab.Row[B].Ms[I, 0] + Tl * (Tab.Row[B].Ms[I, 1] + Tl * (Tab.Row[B].Ms[I, 2] + Tl * Tab.Row[B].Ms[I, 3]));
    Cs := Tab.Row[B].Cs[I, 0] + Tl * (Tab.Row[B].Cs[I, 1] + Tl * (Tab.Row[B].Cs[I, 2] + Tl * Tab.Row[B].Cs[I, 3]));
    Ns := Tab.Row[B].Ns[I, 0] + Tl * (Tab.Row[B].Ns[I, 1] + Tl * (Tab.Row[B].Ns[I, 2] + Tl * Tab.Row[B].Ns[I, 3]));
    Q1 := Tab.Row[B].Q1[I, 0] + Tl * (Tab.Row[B].Q1[I, 1] + Tl * (Tab.Row[B].Q1[I, 2] + Tl * Tab.Row[B].Q1[I, 3]));
    Q2 := Tab.Row[B].Q2[I, 0] + Tl * (Tab.Row[B].Q2[I, 1] + Tl * (Tab.Row[B].Q2[I, 2] + Tl * Tab.Row[B].Q2[I, 3]));
    (* derivatives in s of the cubics: d/ds = GC_PlanNodes * d/dTl *)
    Dms := (Tab.Row[B].Ms[I, 1] + Tl * (2.0 * Tab.Row[B].Ms[I, 2] + 3.0 * Tl * Tab.Row[B].Ms[I, 3])) * INT_TO_LREAL(GC_PlanNodes);
    Dcs := (Tab.Row[B].Cs[I, 1] + Tl * (2.0 * Tab.Row[B].Cs[I, 2] + 3.0 * Tl * Tab.Row[B].Cs[I, 3])) * INT_TO_LREAL(GC_PlanNodes);
    Dns := (Tab.Row[B].Ns[I, 1] + Tl * (2.0 * Tab.Row[B].Ns[I, 2] + 3.0 * Tl * Tab.Row[B].Ns[I, 3])) * INT_TO_LREAL(GC_PlanNodes);
    D2ms := (2.0 * Tab.Row[B].Ms[I, 2] + 6.0 * Tl * Tab.Row[B].Ms[I, 3]) * Nl * Nl;
    D2cs := (2.0 * Tab.Row[B].Cs[I, 2] + 6.0 * Tl * Tab.Row[B].Cs[I, 3]) * Nl * Nl;
    D2ns := (2.0 * Tab.Row[B].Ns[I, 2] + 6.0 * Tl * Tab.Row[B].Ns[I, 3]) * Nl * Nl;
    (* torque: Aq*x^2 + Ns within +-TauLim; T = SQRT(Aq/Up) or SQRT(-Aq/Dn) *)
    Aq := Ms * S2 + Cs * S1 * S1;
    Das := Dms * S2 + Dcs * S1 * S1;  (* dAq/dS *)
    Up := Model.TauLim - Ns;
    Dn := Model.TauLim + Ns;
    IF (Up <= 0.0) OR (Dn <= 0.0) THEN
        Res.Infeasible := TRUE;
    ELSIF Aq > 0.0 THEN
        Tc := SQRT(Aq / Up);
        Res.TReq := MAX(Res.TReq, Tc);
        IF TRef > 0.0 THEN
            Wp := F_SplinePowInt(MIN(Tc / TRef, Cap), PInt - 1);
            Res.PSum := Res.PSum + Wp * Tc / TRef;
            Wg := Wp / (TRef * 2.0 * Tc);
            Res.GS := Res.GS + Wg * (Das / Up + Aq * Dns / (Up * Up));
            Res.G1 := Res.G1 + Wg * 2.0 * Cs * S1 / Up;
            Res.G2 := Res.G2 + Wg * Ms / Up;
        END_IF;
    ELSIF Aq < 0.0 THEN
        Tc := SQRT(-Aq / Dn);
        Res.TReq := MAX(Res.TReq, Tc);
        IF TRef > 0.0 THEN
            Wp := F_SplinePowInt(MIN(Tc / TRef, Cap), PInt - 1);
            Res.PSum := Res.PSum + Wp * Tc / TRef;
            Wg := Wp / (TRef * 2.0 * Tc);
            Res.GS := Res.GS + Wg * (-Das / Dn + Aq * Dns / (Dn * Dn));
            Res.G1 := Res.G1 - Wg * 2.0 * Cs * S1 / Dn;
            Res.G2 := Res.G2 - Wg * Ms / Dn;
        END_IF;
    END_IF;
    (* joint speed and acceleration (far from binding on the thesis robot: TReq only) *)
    Res.TReq := MAX(Res.TReq, MAX(ABS(Q1 * S1) / Model.VelLim, SQRT(ABS(Q1 * S2 + Q2 * S1 * S1) / Model.AccLim)));
    (* torque rate |R3*x^3 + R1*x| <= RateLim: with Sg = SIGN(R3*R1), the smallest T on the growing
       branch solves RateLim*T^3 - Sg*|R1|*T^2 - |R3| = 0 (Newton from above: convex, increasing;
       the other branch would need |R1| comparable to RateLim, the gravity rate is far smaller) *)
    R3 := Dms * S1 * S2 + Ms * S3 + Dcs * S1 * S1 * S1 + 2.0 * Cs * S1 * S2;
    R1 := Dns * S1;
    IF R3 >= 0.0 THEN
        Sg3 := 1.0;
    ELSE
        Sg3 := -1.0;
    END_IF;
    Sg1 := Sg3 * R1;  (* Sg*|R1| *)
    R3 := ABS(R3);
    IF R3 > 0.0 THEN
        Tn := EXP(LN(R3 / RateLim) / 3.0) + MAX(Sg1, 0.0) / RateLim;
        FOR It := 1 TO 3 DO
            Fv := (RateLim * Tn - Sg1) * Tn * Tn - R3;
            Dv := (3.0 * RateLim * Tn - 2.0 * Sg1) * Tn;
            IF Dv > 0.0 THEN
                Tn := Tn - Fv / Dv;
            END_IF;
        END_FOR;
        Res.TReq := MAX(Res.TReq, Tn);
        IF (TRef > 0.0) AND (Dv > 0.0) THEN
            (* implicit: dT = SIGN(R3)*(dR3 + T^2*dR1)/(3*RateLim*T^2 - 2*Sg*|R1|*T) *)
            Wp := F_SplinePowInt(MIN(Tn / TRef, Cap), PInt - 1);
            Res.PSum := Res.PSum + Wp * Tn / TRef;
            Dq := Sg3 * Wp / (TRef * Dv);
            Res.GS := Res.GS + Dq * (D2ms * S1 * S2 + Dms * S3 + D2cs * S1 * S1 * S1 + 2.0 * Dcs * S1 * S2
                                     + Tn * Tn * D2ns * S1);
            Res.G1 := Res.G1 + Dq * (Dms * S2 + 3.0 * Dcs * S1 * S1 + 2.0 * Cs * S2 + Tn * Tn * Dns);
            Res.G2 := Res.G2 + Dq * (Dms * S1 + 2.0 * Cs * S1);
            Res.G3 := Res.G3 + Dq * Ms;
        END_IF;
    END_IF;
    IF X > 0.0 THEN
        Res.Tau[I] := ABS(Aq * X * X + Ns);
        Tr := (Dms * S1 * S2 + Ms * S3 + Dcs * S1 * S1 * S1 + 2.0 * Cs * S1 * S2) * X * X * X + Dns * S1 * X;
        Res.Rate[I] := ABS(Tr);
    END_IF;
END_FOR;
F_SplineSampleAt := Res;
END_FUNCTION

(* F_SplineObjectiveAt - over the 301 planner samples: the largest required T
   and the p-norm F = TRef*(SUM((T_c/TRef)^P)/301)^(1/P) over every torque
   and torque-rate bound, a smooth stand-in for the maximum that the planner
   descends, with its gradient in the free coefficients *)
FUNCTION F_SplineObjectiveAt : ST_SplineObjective
VAR_IN_OUT
    Tab   : ST_PlanPathTable;     (* finished path table *)
    Bt    : ST_SplineBasisTable;  (* basis at the samples *)
    Prof  : ST_SplineProfile;     (* shape *)
    Grad  : T_SplineFree;         (* dF/dCoef[3..28], s *)
END_VAR
VAR_INPUT
    Model    : ST_PlanModel;  (* bounds (derated) *)
    RateLim  : LREAL;         (* bound of |dtau/dt|, N*m/s *)
    PInt     : INT;           (* exponent of the p-norm, - *)
    TRef     : LREAL;         (* scale (about the expected T), s *)
END_VAR
VAR
    Res : ST_SplineObjective;
    Smp : ST_SplineSample;
    K, J, C : INT;
    Sum, Gc, Fac : LREAL;
END_VAR
VAR CONSTANT
    GC_SplineSamples : INT := 300;  (* intervals of the planner's samples *)
END_VAR
FOR K := 1 TO 26 DO
    Grad[K] := 0.0;
END_FOR;
Sum := 0.0;
FOR K := 0 TO GC_SplineSamples DO
    Smp := F_SplineSampleAt(Tab := Tab, Basis := Bt.B[K], Prof := Prof, Model := Model, RateLim := RateLim,
                            X := 0.0, TRef := TRef, PInt := PInt);
    Res.TMax := MAX(Res.TMax, Smp.TReq);
    Sum := Sum + Smp.PSum;
    IF Smp.Infeasible THEN
        Res.Infeasible := TRUE;
    END_IF;
    FOR J := 0 TO 5 DO
        C := Bt.B[K].Span - 5 + J;
        IF (C >= 3) AND (C <= 28) THEN
            Gc := Smp.GS * Bt.B[K].D[0, J] + Smp.G1 * Bt.B[K].D[1, J]
                  + Smp.G2 * Bt.B[K].D[2, J] + Smp.G3 * Bt.B[K].D[3, J];
            Grad[C - 2] := Grad[C - 2] + Gc;
        END_IF;
    END_FOR;
END_FOR;
IF Sum > 0.0 THEN
    Res.Smooth := TRef * EXP(LN(Sum / INT_TO_LREAL(GC_SplineSamples + 1)) / INT_TO_LREAL(PInt));
    Fac := Res.Smooth / Sum;
    FOR K := 1 TO 26 DO
        Grad[K] := Grad[K] * Fac;
    END_FOR;
END_IF;
F_SplineObjectiveAt := Res;
END_FUNCTION

(* F_SplineBfgsDir - BFGS: updates the inverse-Hessian estimate H with the
   last step (Iter > 0) and returns the slope G.D of the new direction D =
   -H*G; restarts from a scaled gradient step when that is not a descent
   direction (the slope is 0 only for a zero gradient) *)
FUNCTION F_SplineBfgsDir : LREAL
VAR_IN_OUT
    H    : T_SplineHess;  (* inverse-Hessian estimate *)
    Xv   : T_SplineFree;  (* current point *)
    Xold : T_SplineFree;  (* previous point *)
    Gv   : T_SplineFree;  (* gradient at Xv *)
    Gold : T_SplineFree;  (* gradient at Xold *)
    Dv   : T_SplineFree;  (* direction (output) *)
END_VAR
VAR_INPUT
    Iter      : INT;    (* accepted steps of this stage so far *)
    FirstStep : LREAL;  (* length of a gradient step, - *)
END_VAR
VAR
    Sv, Yv, Hy : T_SplineFree;
    I, J : INT;
    Gn, Sy, Yy, YHy, Slope : LREAL;
END_VAR
Gn := 0.0;
FOR I := 1 TO 26 DO
    Gn := Gn + Gv[I] * Gv[I];
END_FOR;
Gn := SQRT(Gn);
Sy := 0.0;
Yy := 0.0;
IF Iter > 0 THEN
    FOR I := 1 TO 26 DO
        Sv[I] := Xv[I] - Xold[I];
        Yv[I] := Gv[I] - Gold[I];
        Sy := Sy + Sv[I] * Yv[I];
        Yy := Yy + Yv[I] * Yv[I];
    END_FOR;
END_IF;
IF (Iter = 0) OR (Gn <= 0.0) THEN
    FOR I := 1 TO 26 DO
        FOR J := 1 TO 26 DO
            H[I, J] := 0.0;
        END_FOR;
        IF Gn > 0.0 THEN
            H[I, I] := FirstStep / Gn;
        END_IF;
    END_FOR;
ELSIF (Sy > 1.0E-30) AND (Yy > 0.0) THEN
    IF Iter = 1 THEN
        FOR I := 1 TO 26 DO
            FOR J := 1 TO 26 DO
                H[I, J] := 0.0;
            END_FOR;
            H[I, I] := Sy / Yy;  (* Shanno-Phua scaling *)
        END_FOR;
    END_IF;
    YHy := 0.0;
    FOR I := 1 TO 26 DO
        Hy[I] := 0.0;
        FOR J := 1 TO 26 DO
            Hy[I] := Hy[I] + H[I, J] * Yv[J];
        END_FOR;
        YHy := YHy + Yv[I] * Hy[I];
    END_FOR;
    FOR I := 1 TO 26 DO
        FOR J := 1 TO 26 DO
            H[I, J] := H[I, J] + (Sy + YHy) * Sv[I] * Sv[J] / (Sy * Sy) - (Hy[I] * Sv[J] + Sv[I] * Hy[J]) / Sy;
        END_FOR;
    END_FOR;
END_IF;
Slope := 0.0;
FOR I := 1 TO 26 DO
    Dv[I] := 0.0;
    FOR J := 1 TO 26 DO
        Dv[I] := Dv[I] - H[I, J] * Gv[J];
    END_FOR;
    Slope := Slope + Gv[I] * Dv[I];
END_FOR;
IF NOT (Slope < 0.0) THEN
    Slope := 0.0;
    FOR I := 1 TO 26 DO
        IF Gn > 0.0 THEN
            Dv[I] := -FirstStep * Gv[I] / Gn;
        ELSE
            Dv[I] := 0.0;
        END_IF;
        Slope := Slope + Gv[I] * Dv[I];
    END_FOR;
END_IF;
F_SplineBfgsDir := Slope;
END_FUNCTION

(* F_SplineFromFree - the coefficients of a shape from its 26 free ones
   (Coef[3..28]; the ends are fixed at rest) *)
FUNCTION F_SplineFromFree : ST_SplineProfile
VAR_INPUT
    Free : T_SplineFree;  (* Coef[3..28], - *)
END_VAR
VAR
    Res : ST_SplineProfile;
    K : INT;
END_VAR
FOR K := 1 TO 26 DO
    Res.Coef[K + 2] := Free[K];
END_FOR;
Res.Coef[29] := 1.0;
Res.Coef[30] := 1.0;
Res.Coef[31] := 1.0;
F_SplineFromFree := Res;
END_FUNCTION

(* F_PlanLimitsSpline - the limits of section 3.4.2 (F_PlanLimitsThesis) for
   FB_SplineTimeScaling: no margin, since its final T is set on 1001 samples
   with the exact bounds and the bounds between them hold to ~2e-4 (tests/
   planning measure it on 4000 points with the model of sim/) *)
FUNCTION F_PlanLimitsSpline : ST_PlanLimits
VAR_INPUT
    TorqueFactor : LREAL;  (* torque bound as a multiple of the rated 36.358 N*m (the thesis: 1.5), - *)
END_VAR
VAR
    Res : ST_PlanLimits;
END_VAR
Res.TorqueMax := TorqueFactor * 36.358;
Res.VelMax := 39.27;
Res.AccMax := 1937.5;
Res.Margin := 0.0;
F_PlanLimitsSpline := Res;
END_FUNCTION
