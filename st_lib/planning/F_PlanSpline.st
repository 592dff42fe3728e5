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
   bound in (S, S', S'', S''') times the basis, and its Gauss-Newton matrix
   (P-1)*((F/SUM)*SUM(r^(P-2)*g*g'/TRef^2) - dF*dF'/F) for the
   Levenberg-Marquardt steps (F_SplineLmStep).  Speed and acceleration are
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

(* F_SplineAddBound - adds one bound c of a sample (its required T_c and
   A = dT_c/d(S, S', S'', S''')) to the sums of the p-norm, r = T_c/TRef:
   PSum += r^P, G += r^(P-1)*A/TRef, and keeps A with its Gauss-Newton
   weight r^(P-2)/TRef^2 for F_SplineObjectiveAt; 1 when added, 0 when
   left out *)
FUNCTION F_SplineAddBound : INT
VAR_IN_OUT
    Res : ST_SplineSample;  (* sample being summed *)
END_VAR
VAR_INPUT
    Tc      : LREAL;  (* required T of the bound, s *)
    InvTRef : LREAL;  (* 1/TRef, TRef the scale, 1/s *)
    PInt    : INT;    (* exponent P, - *)
    Cap  : LREAL;  (* largest r used (no overflow), - *)
    RMin : LREAL;  (* smaller r are left out: EXP(-18/(P-1)), r^(P-1) < 1.5e-8, - *)
    AS0  : LREAL;  (* dT_c/dS, s *)
    AS1  : LREAL;  (* dT_c/dS', s *)
    AS2  : LREAL;  (* dT_c/dS'', s *)
    AS3  : LREAL;  (* dT_c/dS''', s *)
END_VAR
VAR
    R, Wq, Wp, Wt : LREAL;
    N : INT;
END_VAR
R := MIN(Tc * InvTRef, Cap);
IF (R <= 0.0) OR (R < RMin) OR (Res.NBound >= 6) THEN
    F_SplineAddBound := 0;  (* r^(P-1) < 1.5e-8: no visible share in the sums (the binding r are ~1) *)
    RETURN;
END_IF;
IF PInt >= 2 THEN
    Wq := F_SplinePowInt(R, PInt - 2);  (* r^(P-2) *)
ELSE
    Wq := 1.0 / R;
END_IF;
Wp := Wq * R;
Wt := Wp * InvTRef;
Res.PSum := Res.PSum + Wp * R;
Res.GS := Res.GS + Wt * AS0;
Res.G1 := Res.G1 + Wt * AS1;
Res.G2 := Res.G2 + Wt * AS2;
Res.G3 := Res.G3 + Wt * AS3;
N := Res.NBound + 1;
Res.NBound := N;
Res.BW[N] := Wq * InvTRef * InvTRef;
Res.BA[N, 0] := AS0;
Res.BA[N, 1] := AS1;
Res.BA[N, 2] := AS2;
Res.BA[N, 3] := AS3;
F_SplineAddBound := 1;
END_FUNCTION

(* F_SplineSampleAt - the required T of the shape at one sample, and with
   X > 0 the torques and torque rates at T = 1/X.  Model holds the bounds
   (already derated by the margin), RateLim the torque-rate bound.
   A bound whose T is below TSkip is only compared with it, not solved (no
   square or cube root, no Newton steps) and not summed: TReq then holds
   the largest of the others (0 when none reaches TSkip).  With
   TSkip <= RMin*TRef the sums are the same as with TSkip = 0, since
   F_SplineAddBound leaves such bounds out; the caller checks that the
   largest T over its samples reached TSkip (else it was not exact).
   TRUE when some bound entered the sums (r^(P-1) >= 1.5e-8). *)
FUNCTION F_SplineSampleAt : BOOL
VAR_IN_OUT
    Res   : ST_SplineSample;   (* the sample (reset here; Tau and Rate only written when X > 0) *)
    Tab   : ST_PlanPathTable;  (* finished path table *)
    Basis : ST_SplineBasis;    (* basis at the sample *)
    Prof  : ST_SplineProfile;  (* shape *)
    Warm  : T_Joint3;          (* torque-rate roots found at this sample last time (0: none), updated, s *)
END_VAR
VAR_INPUT
    Model   : ST_PlanModel;  (* bounds of torque, speed, acceleration (friction unused) *)
    RateLim : LREAL;         (* bound of |dtau/dt|, N*m/s *)
    X       : LREAL;         (* > 0: also Tau and Rate at T = 1/X, 1/s *)
    TRef    : LREAL;         (* > 0: also PSum and the G sums with this scale, s *)
    PInt    : INT;           (* exponent P of the p-norm, 1..1000 *)
    RMin    : LREAL;         (* bounds with T_c/TRef below it are left out of the sums (F_SplineAddBound), - *)
    TSkip   : LREAL;         (* bounds with a T below it are neither solved nor summed (0: all), s *)
END_VAR
VAR
    Pt : ST_ProfilePoint;
    Y, Tl, S, S1, S2, S3, Ms, Cs, Ns, Q1, Q2, Dms, Dcs, Dns, Aq, Up, Dn, Tr, R3, R1, Tn, Fv, Dv : LREAL;
    D2ms, D2cs, D2ns, Nl, Tc, Dq, Sg3, Sg1, Das, Wg, Cap, Skip2, Qv, Qa, Wi, Qr, InvTRef : LREAL;
    Added : INT;
    B : DINT;
    I, It : INT;
END_VAR
VAR CONSTANT
    GC_PlanNodes : INT := 32;  (* table size, see PlanTypes.st *)
END_VAR
Res.TReq := 0.0;
Res.Infeasible := FALSE;
Res.PSum := 0.0;
Res.GS := 0.0;
Res.G1 := 0.0;
Res.G2 := 0.0;
Res.G3 := 0.0;
Res.NBound := 0;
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
Skip2 := TSkip * TSkip;
IF TRef > 0.0 THEN
    InvTRef := 1.0 / TRef;
END_IF;
FOR I := 1 TO 3 DO
    Ms := Tab.Row[B].Ms[I, 0] + Tl * (Tab.Row[B].Ms[I, 1] + Tl * (Tab.Row[B].Ms[I, 2] + Tl * Tab.Row[B].Ms[I, 3]));
    Cs := Tab.Row[B].Cs[I, 0] + Tl * (Tab.Row[B].Cs[I, 1] + Tl * (Tab.Row[B].Cs[I, 2] + Tl * Tab.Row[B].Cs[I, 3]));
    Ns := Tab.Row[B].Ns[I, 0] + Tl * (Tab.Row[B].Ns[I, 1] + Tl * (Tab.Row[B].Ns[I, 2] + Tl * Tab.Row[B].Ns[I, 3]));
    Q1 := Tab.Row[B].Q1[I, 0] + Tl * (Tab.Row[B].Q1[I, 1] + Tl * (Tab.Row[B].Q1[I, 2] + Tl * Tab.Row[B].Q1[I, 3]));
    Q2 := Tab.Row[B].Q2[I, 0] + Tl * (Tab.Row[B].Q2[I, 1] + Tl * (Tab.Row[B].Q2[I, 2] + Tl * Tab.Row[B].Q2[I, 3]));
    (* derivatives in s of the cubics: d/ds = GC_PlanNodes * d/dTl *)
    Dms := (Tab.Row[B].Ms[I, 1] + Tl * (2.0 * Tab.Row[B].Ms[I, 2] + 3.0 * Tl * Tab.Row[B].Ms[I, 3])) * Nl;
    Dcs := (Tab.Row[B].Cs[I, 1] + Tl * (2.0 * Tab.Row[B].Cs[I, 2] + 3.0 * Tl * Tab.Row[B].Cs[I, 3])) * Nl;
    Dns := (Tab.Row[B].Ns[I, 1] + Tl * (2.0 * Tab.Row[B].Ns[I, 2] + 3.0 * Tl * Tab.Row[B].Ns[I, 3])) * Nl;
    (* torque: Aq*x^2 + Ns within +-TauLim; T = SQRT(Aq/Up) or SQRT(-Aq/Dn), >= TSkip when Aq >= TSkip^2*Up *)
    Aq := Ms * S2 + Cs * S1 * S1;
    Up := Model.TauLim - Ns;
    Dn := Model.TauLim + Ns;
    IF (Up <= 0.0) OR (Dn <= 0.0) THEN
        Res.Infeasible := TRUE;
    ELSIF (Aq > 0.0) AND (Aq >= Skip2 * Up) THEN
        Wi := 1.0 / Up;
        Qr := Aq * Wi;  (* T^2 *)
        Tc := SQRT(Qr);
        Res.TReq := MAX(Res.TReq, Tc);
        IF TRef > 0.0 THEN
            Das := Dms * S2 + Dcs * S1 * S1;  (* dAq/dS *)
            Wg := 0.5 / Tc * Wi;  (* dT/dAq *)
            Added := Added + F_SplineAddBound(Res := Res, Tc := Tc, InvTRef := InvTRef, PInt := PInt, Cap := Cap, RMin := RMin,
                                   AS0 := Wg * (Das + Qr * Dns), AS1 := Wg * 2.0 * Cs * S1, AS2 := Wg * Ms, AS3 := 0.0);
        END_IF;
    ELSIF (Aq < 0.0) AND (-Aq >= Skip2 * Dn) THEN
        Wi := 1.0 / Dn;
        Qr := -Aq * Wi;
        Tc := SQRT(Qr);
        Res.TReq := MAX(Res.TReq, Tc);
        IF TRef > 0.0 THEN
            Das := Dms * S2 + Dcs * S1 * S1;
            Wg := 0.5 / Tc * Wi;
            Added := Added + F_SplineAddBound(Res := Res, Tc := Tc, InvTRef := InvTRef, PInt := PInt, Cap := Cap, RMin := RMin,
                                   AS0 := -Wg * (Das + Qr * Dns), AS1 := -Wg * 2.0 * Cs * S1, AS2 := -Wg * Ms, AS3 := 0.0);
        END_IF;
    END_IF;
    (* joint speed and acceleration (far from binding on the thesis robot: TReq only) *)
    Qv := ABS(Q1 * S1);
    IF Qv >= TSkip * Model.VelLim THEN
        Res.TReq := MAX(Res.TReq, Qv / Model.VelLim);
    END_IF;
    Qa := ABS(Q1 * S2 + Q2 * S1 * S1);
    IF Qa >= Skip2 * Model.AccLim THEN
        Res.TReq := MAX(Res.TReq, SQRT(Qa / Model.AccLim));
    END_IF;
    (* torque rate |R3*x^3 + R1*x| <= RateLim: with Sg = SIGN(R3*R1), the smallest T on the growing
       branch solves f(T) = RateLim*T^3 - Sg*|R1|*T^2 - |R3| = 0 (Newton from above: convex, increasing;
       the other branch would need |R1| comparable to RateLim, the gravity rate is far smaller).
       f(0) < 0 and f has one positive root, so f(TSkip) > 0 means the root is below TSkip. *)
    R3 := Dms * S1 * S2 + Ms * S3 + Dcs * S1 * S1 * S1 + 2.0 * Cs * S1 * S2;
    R1 := Dns * S1;
    IF R3 >= 0.0 THEN
        Sg3 := 1.0;
    ELSE
        Sg3 := -1.0;
    END_IF;
    Sg1 := Sg3 * R1;  (* Sg*|R1| *)
    Tr := R3;
    R3 := ABS(R3);
    IF (R3 > 0.0) AND ((RateLim * TSkip - Sg1) * Skip2 - R3 <= 0.0) THEN
        (* Newton from the root of the last evaluation at this sample (a planner step changes it
           little: two or three steps), else from above; from below, the first step lands above the
           root of the convex branch.  Ends when a step is below 1e-8 of T: the error is then ~1e-16. *)
        Tn := Warm[I];
        IF NOT (Tn > 0.0) OR ((3.0 * RateLim * Tn - 2.0 * Sg1) <= 0.0) THEN
            Tn := EXP(LN(R3 / RateLim) / 3.0) + MAX(Sg1, 0.0) / RateLim;
        END_IF;
        FOR It := 1 TO 8 DO
            Fv := (RateLim * Tn - Sg1) * Tn * Tn - R3;
            Dv := (3.0 * RateLim * Tn - 2.0 * Sg1) * Tn;
            IF Dv > 0.0 THEN
                Fv := Fv / Dv;
                Tn := Tn - Fv;
                IF ABS(Fv) <= 1.0E-8 * Tn THEN
                    EXIT;
                END_IF;
            ELSE
                EXIT;
            END_IF;
        END_FOR;
        Dv := (3.0 * RateLim * Tn - 2.0 * Sg1) * Tn;  (* f' at the root, for the derivative below *)
        Warm[I] := Tn;
        Res.TReq := MAX(Res.TReq, Tn);
        IF (TRef > 0.0) AND (Dv > 0.0) THEN
            D2ms := (2.0 * Tab.Row[B].Ms[I, 2] + 6.0 * Tl * Tab.Row[B].Ms[I, 3]) * Nl * Nl;
            D2cs := (2.0 * Tab.Row[B].Cs[I, 2] + 6.0 * Tl * Tab.Row[B].Cs[I, 3]) * Nl * Nl;
            D2ns := (2.0 * Tab.Row[B].Ns[I, 2] + 6.0 * Tl * Tab.Row[B].Ns[I, 3]) * Nl * Nl;
            (* implicit: dT = SIGN(R3)*(dR3 + T^2*dR1)/(3*RateLim*T^2 - 2*Sg*|R1|*T) *)
            Dq := Sg3 / Dv;
            Added := Added + F_SplineAddBound(Res := Res, Tc := Tn, InvTRef := InvTRef, PInt := PInt, Cap := Cap, RMin := RMin,
                                   AS0 := Dq * (D2ms * S1 * S2 + Dms * S3 + D2cs * S1 * S1 * S1 + 2.0 * Dcs * S1 * S2
                                                + Tn * Tn * D2ns * S1),
                                   AS1 := Dq * (Dms * S2 + 3.0 * Dcs * S1 * S1 + 2.0 * Cs * S2 + Tn * Tn * Dns),
                                   AS2 := Dq * (Dms * S1 + 2.0 * Cs * S1), AS3 := Dq * Ms);
        END_IF;
    END_IF;
    IF X > 0.0 THEN
        Res.Tau[I] := ABS(Aq * X * X + Ns);
        Res.Rate[I] := ABS(Tr * X * X * X + Dns * S1 * X);
    END_IF;
END_FOR;
F_SplineSampleAt := Added > 0;
END_FUNCTION

(* F_SplineAddBlock - adds the upper triangle of the 6 x 6 block of knot span
   Span (coefficients Span-5 .. Span; Span < 5: none) to the free part of
   Hess, clears the block and returns NextSpan, the span the block is for now *)
FUNCTION F_SplineAddBlock : INT
VAR_IN_OUT
    Hess : T_SplineHess;   (* free coefficients 3..28 as 1..26 *)
    Blk  : T_SplineBlock;  (* block, cleared *)
END_VAR
VAR_INPUT
    Span     : INT;  (* knot span of the block, 5..31, or < 5 *)
    NextSpan : INT;  (* knot span of the next samples, - *)
END_VAR
VAR
    J, L, C, Cl : INT;
END_VAR
FOR J := 0 TO 5 DO
    C := Span - 5 + J;
    FOR L := J TO 5 DO
        Cl := Span - 5 + L;
        IF (Span >= 5) AND (C >= 3) AND (Cl <= 28) THEN
            Hess[C - 2, Cl - 2] := Hess[C - 2, Cl - 2] + Blk[J, L];
        END_IF;
        Blk[J, L] := 0.0;
    END_FOR;
END_FOR;
F_SplineAddBlock := NextSpan;
END_FUNCTION

(* F_SplineObjectiveAt - over the planner samples (every Stride-th of the
   Samples + 1 in Bt): the largest required T and the p-norm
   F = TRef*(SUM((T_c/TRef)^P)/M)^(1/P) over every torque and torque-rate
   bound, a smooth stand-in for the maximum that the planner descends, with
   its gradient and Gauss-Newton matrix in the free coefficients.
   Bounds below TSkip = MIN(RMin*TRef, TFloor) are not solved (they have no
   share in the sums, see F_SplineSampleAt); if the largest T stays below
   TSkip, the samples are evaluated again with every bound solved. *)
FUNCTION F_SplineObjectiveAt : ST_SplineObjective
VAR_IN_OUT
    Tab   : ST_PlanPathTable;     (* finished path table *)
    Bt    : ST_SplineBasisTable;  (* basis at the samples *)
    Prof  : ST_SplineProfile;     (* shape *)
    Grad  : T_SplineFree;         (* dF/dCoef[3..28], s *)
    Hess  : T_SplineHess;         (* Gauss-Newton estimate of d2F/dCoef2 (second derivatives of the T_c left out)
                                     is Hess - RankOne*Grad*Grad': its band |K-J| <= 5 (the rest 0), s *)
    Warm  : T_SplineWarm;         (* torque-rate roots per sample, from the last evaluation (0: none), s *)
END_VAR
VAR_INPUT
    Model    : ST_PlanModel;  (* bounds (derated) *)
    RateLim  : LREAL;         (* bound of |dtau/dt|, N*m/s *)
    PInt     : INT;           (* exponent of the p-norm, - *)
    TRef     : LREAL;         (* scale (about the expected T), s *)
    Samples  : INT;           (* Bt holds u = K/Samples, K = 0..Samples (1..300), - *)
    Stride   : INT;           (* use every Stride-th of them (>= 1; Samples a multiple of it), - *)
    TFloor   : LREAL;         (* expected lower bound of the largest T (0: none; a wrong guess costs a second pass), s *)
END_VAR
VAR
    Res : ST_SplineObjective;
    Smp : ST_SplineSample;
    K, J, C, N, A, L, St, SpanCur : INT;
    Sum, Gc, Fac, RMin, TSkip, Wv : LREAL;
    V : ARRAY[0..5] OF LREAL;
    Blk : T_SplineBlock;
    Again, Summed : BOOL;
END_VAR
N := MIN(MAX(Samples, 1), 300);
St := MAX(Stride, 1);
RMin := EXP(-18.0 / INT_TO_LREAL(MAX(PInt - 1, 1)));  (* r^(P-1) < 1.5e-8 below it *)
TSkip := MAX(MIN(RMin * TRef, TFloor), 0.0);
REPEAT
    FOR K := 1 TO 26 DO
        Grad[K] := 0.0;
        FOR J := 1 TO 26 DO
            Hess[K, J] := 0.0;
        END_FOR;
    END_FOR;
    Sum := 0.0;
    SpanCur := -1;
    FOR K := 0 TO N BY St DO
        Summed := F_SplineSampleAt(Res := Smp, Tab := Tab, Basis := Bt.B[K], Prof := Prof, Warm := Warm[K], Model := Model,
                                   RateLim := RateLim, X := 0.0, TRef := TRef, PInt := PInt, RMin := RMin, TSkip := TSkip);
        Res.TMax := MAX(Res.TMax, Smp.TReq);
        IF Smp.Infeasible THEN
            Res.Infeasible := TRUE;
        END_IF;
        (* Hess += SUM(w*(D'*A)*(D'*A)') over the sample's bounds, summed per knot span in the 6 x 6
           block Blk of its coefficients (the samples come span by span) and added to Hess when the
           span changes; a sample far below the binding ones adds nothing (F_SplineAddBound drops
           bounds with r^(P-1) < 1.5e-8) *)
        IF Bt.B[K].Span <> SpanCur THEN
            SpanCur := F_SplineAddBlock(Hess := Hess, Blk := Blk, Span := SpanCur, NextSpan := Bt.B[K].Span);
        END_IF;
        IF Summed THEN
            Sum := Sum + Smp.PSum;
            FOR J := 0 TO 5 DO
                C := Bt.B[K].Span - 5 + J;
                IF (C >= 3) AND (C <= 28) THEN
                    Gc := Smp.GS * Bt.B[K].D[0, J] + Smp.G1 * Bt.B[K].D[1, J] + Smp.G2 * Bt.B[K].D[2, J]
                          + Smp.G3 * Bt.B[K].D[3, J];
                    Grad[C - 2] := Grad[C - 2] + Gc;
                END_IF;
            END_FOR;
            FOR A := 1 TO Smp.NBound DO
                FOR J := 0 TO 5 DO
                    V[J] := Bt.B[K].D[0, J] * Smp.BA[A, 0] + Bt.B[K].D[1, J] * Smp.BA[A, 1]
                            + Bt.B[K].D[2, J] * Smp.BA[A, 2] + Bt.B[K].D[3, J] * Smp.BA[A, 3];
                END_FOR;
                FOR J := 0 TO 5 DO
                    Wv := Smp.BW[A] * V[J];
                    FOR L := J TO 5 DO  (* the upper triangle; mirrored at the end *)
                        Blk[J, L] := Blk[J, L] + Wv * V[L];
                    END_FOR;
                END_FOR;
            END_FOR;
        END_IF;
    END_FOR;
    SpanCur := F_SplineAddBlock(Hess := Hess, Blk := Blk, Span := SpanCur, NextSpan := -1);
    Again := (TSkip > 0.0) AND (Res.TMax < TSkip);  (* the largest T is not known exactly: once more *)
    IF Again THEN
        TSkip := 0.0;
        Res.TMax := 0.0;
        Res.Infeasible := FALSE;
        Res.Repeated := TRUE;
    END_IF;
UNTIL NOT Again
END_REPEAT;
IF Sum > 0.0 THEN
    Res.Smooth := TRef * EXP(LN(Sum / INT_TO_LREAL(N / St + 1)) / INT_TO_LREAL(PInt));
    Fac := Res.Smooth / Sum;
    FOR K := 1 TO 26 DO
        Grad[K] := Grad[K] * Fac;
    END_FOR;
    (* d2F = (P-1)*(Fac*SUM(r^(P-2)*g*g'/TRef^2) - dF*dF'/F), positive semi-definite: Hess keeps the
       banded first part (a quintic B-spline couples coefficients at most 5 apart), RankOne the weight
       (P-1)/F of the second, so that F_SplineLmStep solves with a band instead of a dense matrix *)
    FOR K := 1 TO 26 DO
        FOR J := K TO MIN(K + 5, 26) DO
            Hess[K, J] := INT_TO_LREAL(PInt - 1) * Fac * Hess[K, J];
            Hess[J, K] := Hess[K, J];
        END_FOR;
    END_FOR;
    Res.RankOne := INT_TO_LREAL(PInt - 1) / Res.Smooth;
END_IF;
F_SplineObjectiveAt := Res;
END_FUNCTION

(* F_SplineLmStep - the Levenberg-Marquardt step D of the planner: solves
   (H + Lambda*(diag(H) + 1e-12*max(diag(H)))) D = -G, H = Hb - C*G*G' with
   Hb banded (|I-J| <= 5, F_SplineObjectiveAt).  With A the damped band:
   (A - C*G*G') D = -G gives D = -Z/(1 - C*G'Z), A*Z = G (Sherman-Morrison,
   the right-hand side being G itself), one band Cholesky instead of a
   dense one; FALSE when the matrix is not positive definite (A is not, or
   1 - C*G'Z <= 0; then D is 0) *)
FUNCTION F_SplineLmStep : BOOL
VAR_IN_OUT
    H  : T_SplineHess;  (* band part Hb of the Gauss-Newton matrix (not changed) *)
    Gv : T_SplineFree;  (* gradient G *)
    Dv : T_SplineFree;  (* step (output) *)
END_VAR
VAR_INPUT
    Lambda : LREAL;  (* damping, - *)
    C      : LREAL;  (* weight of the rank-one part, 1/s *)
END_VAR
VAR
    L : ARRAY[1..26, 0..5] OF LREAL;  (* band Cholesky factor: L[I, I-K] is row I, column K *)
    Z : T_SplineFree;
    I, J, K : INT;
    Dmax, Acc, Den : LREAL;
    Ok : BOOL;
END_VAR
Dmax := 0.0;
FOR I := 1 TO 26 DO
    Dmax := MAX(Dmax, H[I, I] - C * Gv[I] * Gv[I]);
    Dv[I] := 0.0;
END_FOR;
Ok := Dmax > 0.0;
FOR J := 1 TO 26 DO
    IF Ok THEN
        Acc := H[J, J] + Lambda * ((H[J, J] - C * Gv[J] * Gv[J]) + 1.0E-12 * Dmax);
        FOR K := MAX(1, J - 5) TO J - 1 DO
            Acc := Acc - L[J, J - K] * L[J, J - K];
        END_FOR;
        IF Acc > 0.0 THEN
            L[J, 0] := SQRT(Acc);
            FOR I := J + 1 TO MIN(J + 5, 26) DO
                Acc := H[I, J];
                FOR K := MAX(1, I - 5) TO J - 1 DO
                    Acc := Acc - L[I, I - K] * L[J, J - K];
                END_FOR;
                L[I, I - J] := Acc / L[J, 0];
            END_FOR;
        ELSE
            Ok := FALSE;
        END_IF;
    END_IF;
END_FOR;
IF Ok THEN
    FOR I := 1 TO 26 DO
        Acc := Gv[I];
        FOR K := MAX(1, I - 5) TO I - 1 DO
            Acc := Acc - L[I, I - K] * Z[K];
        END_FOR;
        Z[I] := Acc / L[I, 0];
    END_FOR;
    FOR I := 26 TO 1 BY -1 DO
        Acc := Z[I];
        FOR K := I + 1 TO MIN(I + 5, 26) DO
            Acc := Acc - L[K, K - I] * Z[K];
        END_FOR;
        Z[I] := Acc / L[I, 0];
    END_FOR;
    Den := 1.0;
    FOR I := 1 TO 26 DO
        Den := Den - C * Gv[I] * Z[I];
    END_FOR;
    IF Den > 0.0 THEN
        FOR I := 1 TO 26 DO
            Dv[I] := -Z[I] / Den;
        END_FOR;
    ELSE
        Ok := FALSE;
    END_IF;
END_IF;
F_SplineLmStep := Ok;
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
