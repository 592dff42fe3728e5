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
   PSum += r^P, G += r^(P-1)*A/TRef, and the Gauss-Newton matrix
   M += r^(P-2)*A*A'/TRef^2; 1 when added, 0 when left out *)
FUNCTION F_SplineAddBound : INT
VAR_IN_OUT
    Res : ST_SplineSample;  (* sample being summed *)
END_VAR
VAR_INPUT
    Tc   : LREAL;  (* required T of the bound, s *)
    TRef : LREAL;  (* scale, s *)
    PInt : INT;    (* exponent P, - *)
    Cap  : LREAL;  (* largest r used (no overflow), - *)
    RMin : LREAL;  (* smaller r are left out: EXP(-18/(P-1)), r^(P-1) < 1.5e-8, - *)
    AS0  : LREAL;  (* dT_c/dS, s *)
    AS1  : LREAL;  (* dT_c/dS', s *)
    AS2  : LREAL;  (* dT_c/dS'', s *)
    AS3  : LREAL;  (* dT_c/dS''', s *)
END_VAR
VAR
    R, Wp, Wm : LREAL;
    Av : ARRAY[0..3] OF LREAL;
    I, J : INT;
END_VAR
R := MIN(Tc / TRef, Cap);
IF R <= 0.0 THEN
    F_SplineAddBound := 0;
    RETURN;
END_IF;
IF R < RMin THEN
    F_SplineAddBound := 0;  (* r^(P-1) < 1.5e-8: no visible share in the sums (the binding r are ~1) *)
    RETURN;
END_IF;
Wp := F_SplinePowInt(R, PInt - 1);
Res.PSum := Res.PSum + Wp * R;
Res.GS := Res.GS + Wp * AS0 / TRef;
Res.G1 := Res.G1 + Wp * AS1 / TRef;
Res.G2 := Res.G2 + Wp * AS2 / TRef;
Res.G3 := Res.G3 + Wp * AS3 / TRef;
Wm := Wp / (R * TRef * TRef);
Av[0] := AS0;
Av[1] := AS1;
Av[2] := AS2;
Av[3] := AS3;
FOR I := 0 TO 3 DO
    FOR J := 0 TO 3 DO
        Res.M[I, J] := Res.M[I, J] + Wm * Av[I] * Av[J];
    END_FOR;
END_FOR;
F_SplineAddBound := 1;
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
    D2ms, D2cs, D2ns, Nl, Tc, Dq, Sg3, Sg1, Das, Wg, Cap, RMin : LREAL;
    Added : INT;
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
RMin := EXP(-18.0 / INT_TO_LREAL(MAX(PInt - 1, 1)));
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
            Wg := 1.0 / (2.0 * Tc);  (* dT/d(Aq/Up) *)
            Added := Added + F_SplineAddBound(Res := Res, Tc := Tc, TRef := TRef, PInt := PInt, Cap := Cap, RMin := RMin,
                                   AS0 := Wg * (Das / Up + Aq * Dns / (Up * Up)), AS1 := Wg * 2.0 * Cs * S1 / Up,
                                   AS2 := Wg * Ms / Up, AS3 := 0.0);
        END_IF;
    ELSIF Aq < 0.0 THEN
        Tc := SQRT(-Aq / Dn);
        Res.TReq := MAX(Res.TReq, Tc);
        IF TRef > 0.0 THEN
            Wg := 1.0 / (2.0 * Tc);
            Added := Added + F_SplineAddBound(Res := Res, Tc := Tc, TRef := TRef, PInt := PInt, Cap := Cap, RMin := RMin,
                                   AS0 := Wg * (-Das / Dn + Aq * Dns / (Dn * Dn)), AS1 := -Wg * 2.0 * Cs * S1 / Dn,
                                   AS2 := -Wg * Ms / Dn, AS3 := 0.0);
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
            Dq := Sg3 / Dv;
            Added := Added + F_SplineAddBound(Res := Res, Tc := Tn, TRef := TRef, PInt := PInt, Cap := Cap, RMin := RMin,
                                   AS0 := Dq * (D2ms * S1 * S2 + Dms * S3 + D2cs * S1 * S1 * S1 + 2.0 * Dcs * S1 * S2
                                                + Tn * Tn * D2ns * S1),
                                   AS1 := Dq * (Dms * S2 + 3.0 * Dcs * S1 * S1 + 2.0 * Cs * S2 + Tn * Tn * Dns),
                                   AS2 := Dq * (Dms * S1 + 2.0 * Cs * S1), AS3 := Dq * Ms);
        END_IF;
    END_IF;
    IF X > 0.0 THEN
        Res.Tau[I] := ABS(Aq * X * X + Ns);
        Tr := (Dms * S1 * S2 + Ms * S3 + Dcs * S1 * S1 * S1 + 2.0 * Cs * S1 * S2) * X * X * X + Dns * S1 * X;
        Res.Rate[I] := ABS(Tr);
    END_IF;
END_FOR;
Res.Active := Added > 0;
F_SplineSampleAt := Res;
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
   its gradient and Gauss-Newton matrix in the free coefficients *)
FUNCTION F_SplineObjectiveAt : ST_SplineObjective
VAR_IN_OUT
    Tab   : ST_PlanPathTable;     (* finished path table *)
    Bt    : ST_SplineBasisTable;  (* basis at the samples *)
    Prof  : ST_SplineProfile;     (* shape *)
    Grad  : T_SplineFree;         (* dF/dCoef[3..28], s *)
    Hess  : T_SplineHess;         (* Gauss-Newton estimate of d2F/dCoef2 (second derivatives of the T_c left out), s *)
END_VAR
VAR_INPUT
    Model    : ST_PlanModel;  (* bounds (derated) *)
    RateLim  : LREAL;         (* bound of |dtau/dt|, N*m/s *)
    PInt     : INT;           (* exponent of the p-norm, - *)
    TRef     : LREAL;         (* scale (about the expected T), s *)
    Samples  : INT;           (* Bt holds u = K/Samples, K = 0..Samples (1..300), - *)
    Stride   : INT;           (* use every Stride-th of them (>= 1; Samples a multiple of it), - *)
END_VAR
VAR
    Res : ST_SplineObjective;
    Smp : ST_SplineSample;
    K, J, C, N, A, L, St, SpanCur : INT;
    Sum, Gc, Fac : LREAL;
    E : ARRAY[0..3, 0..5] OF LREAL;
    Blk : T_SplineBlock;
    Bk : ST_SplineBasis;
END_VAR
N := MIN(MAX(Samples, 1), 300);
St := MAX(Stride, 1);
FOR K := 1 TO 26 DO
    Grad[K] := 0.0;
    FOR J := 1 TO 26 DO
        Hess[K, J] := 0.0;
    END_FOR;
END_FOR;
Sum := 0.0;
SpanCur := -1;
FOR K := 0 TO N BY St DO
    Bk := Bt.B[K];
    Smp := F_SplineSampleAt(Tab := Tab, Basis := Bk, Prof := Prof, Model := Model, RateLim := RateLim,
                            X := 0.0, TRef := TRef, PInt := PInt);
    Res.TMax := MAX(Res.TMax, Smp.TReq);
    Sum := Sum + Smp.PSum;
    IF Smp.Infeasible THEN
        Res.Infeasible := TRUE;
    END_IF;
    FOR J := 0 TO 5 DO
        C := Bk.Span - 5 + J;
        IF (C >= 3) AND (C <= 28) THEN
            Gc := Smp.GS * Bk.D[0, J] + Smp.G1 * Bk.D[1, J] + Smp.G2 * Bk.D[2, J] + Smp.G3 * Bk.D[3, J];
            Grad[C - 2] := Grad[C - 2] + Gc;
        END_IF;
    END_FOR;
    (* Hess += D'*M*D, summed per knot span in the 6 x 6 block Blk of its coefficients (the samples
       come span by span) and added to Hess when the span changes; a sample far below the binding
       ones adds nothing (F_SplineAddBound drops bounds with r^(P-1) < 1.5e-8) *)
    IF Bk.Span <> SpanCur THEN
        SpanCur := F_SplineAddBlock(Hess := Hess, Blk := Blk, Span := SpanCur, NextSpan := Bk.Span);
    END_IF;
    IF Smp.Active THEN
        FOR A := 0 TO 3 DO
            FOR J := 0 TO 5 DO
                E[A, J] := Smp.M[A, 0] * Bk.D[0, J] + Smp.M[A, 1] * Bk.D[1, J]
                           + Smp.M[A, 2] * Bk.D[2, J] + Smp.M[A, 3] * Bk.D[3, J];
            END_FOR;
        END_FOR;
        FOR J := 0 TO 5 DO
            FOR L := J TO 5 DO  (* the upper triangle; mirrored at the end *)
                Blk[J, L] := Blk[J, L] + Bk.D[0, J] * E[0, L] + Bk.D[1, J] * E[1, L]
                             + Bk.D[2, J] * E[2, L] + Bk.D[3, J] * E[3, L];
            END_FOR;
        END_FOR;
    END_IF;
END_FOR;
SpanCur := F_SplineAddBlock(Hess := Hess, Blk := Blk, Span := SpanCur, NextSpan := -1);
IF Sum > 0.0 THEN
    Res.Smooth := TRef * EXP(LN(Sum / INT_TO_LREAL(N / St + 1)) / INT_TO_LREAL(PInt));
    Fac := Res.Smooth / Sum;
    FOR K := 1 TO 26 DO
        Grad[K] := Grad[K] * Fac;
    END_FOR;
    (* d2F = (P-1)*(Fac*SUM(r^(P-2)*g*g'/TRef^2) - dF*dF'/F), positive semi-definite *)
    FOR K := 1 TO 26 DO
        FOR J := K TO 26 DO
            Hess[K, J] := INT_TO_LREAL(PInt - 1) * (Fac * Hess[K, J] - Grad[K] * Grad[J] / Res.Smooth);
            Hess[J, K] := Hess[K, J];
        END_FOR;
    END_FOR;
END_IF;
F_SplineObjectiveAt := Res;
END_FUNCTION

(* F_SplineLmStep - the Levenberg-Marquardt step D of the planner: solves
   (H + Lambda*(diag(H) + 1e-12*max(diag(H)))) D = -G by Cholesky; FALSE when
   the matrix is not positive definite (then D is 0) *)
FUNCTION F_SplineLmStep : BOOL
VAR_IN_OUT
    H  : T_SplineHess;  (* Gauss-Newton matrix (not changed) *)
    Gv : T_SplineFree;  (* gradient *)
    Dv : T_SplineFree;  (* step (output) *)
END_VAR
VAR_INPUT
    Lambda : LREAL;  (* damping, - *)
END_VAR
VAR
    L : T_SplineHess;
    Y : T_SplineFree;
    I, J, K : INT;
    Dmax, Acc : LREAL;
    Ok : BOOL;
END_VAR
Dmax := 0.0;
FOR I := 1 TO 26 DO
    Dmax := MAX(Dmax, H[I, I]);
    Dv[I] := 0.0;
END_FOR;
Ok := Dmax > 0.0;
FOR J := 1 TO 26 DO
    IF Ok THEN
        Acc := H[J, J] + Lambda * (H[J, J] + 1.0E-12 * Dmax);
        FOR K := 1 TO J - 1 DO
            Acc := Acc - L[J, K] * L[J, K];
        END_FOR;
        IF Acc > 0.0 THEN
            L[J, J] := SQRT(Acc);
            FOR I := J + 1 TO 26 DO
                Acc := H[I, J];
                FOR K := 1 TO J - 1 DO
                    Acc := Acc - L[I, K] * L[J, K];
                END_FOR;
                L[I, J] := Acc / L[J, J];
            END_FOR;
        ELSE
            Ok := FALSE;
        END_IF;
    END_IF;
END_FOR;
IF Ok THEN
    FOR I := 1 TO 26 DO
        Acc := -Gv[I];
        FOR K := 1 TO I - 1 DO
            Acc := Acc - L[I, K] * Y[K];
        END_FOR;
        Y[I] := Acc / L[I, I];
    END_FOR;
    FOR I := 26 TO 1 BY -1 DO
        Acc := Y[I];
        FOR K := I + 1 TO 26 DO
            Acc := Acc - L[K, I] * Dv[K];
        END_FOR;
        Dv[I] := Acc / L[I, I];
    END_FOR;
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
