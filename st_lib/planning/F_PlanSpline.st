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
   cubic (torque rate, |R3|/T^3 + |R1|/T <= RateMax, a conservative bound of
   the sum); the smallest T of a shape S is the largest over the samples.
   The path table is the one of the thesis's search (ST_PlanPathTable,
   32 cubic pieces in s); its cubics also give the derivatives in s.
   =========================================================================== *)

TYPE
    (* The ten free coefficients Coef[3..12] of a shape *)
    T_SplineFree : ARRAY[1..10] OF LREAL;

    (* Basis functions of the planner's samples u = K/200 (K = 0..200) *)
    ST_SplineBasisTable :
    STRUCT
        B : ARRAY[0..200] OF ST_SplineBasis;  (* basis at sample K *)
    END_STRUCT;

    (* One sample of a shape: the smallest T it allows, and (at a given T)
       its torques and torque rates *)
    ST_SplineSample :
    STRUCT
        TReq       : LREAL;     (* smallest T meeting every bound at the sample, s *)
        Infeasible : BOOL;      (* gravity alone exceeds the torque bound *)
        Tau        : T_Joint3;  (* |tau| per joint at the given T, N*m *)
        Rate       : T_Joint3;  (* |dtau/dt| per joint at the given T, N*m/s *)
        Sd         : LREAL;     (* dS/du, - *)
    END_STRUCT;

    (* Smooth and exact maximum of the required T over the samples *)
    ST_SplineObjective :
    STRUCT
        Smooth     : LREAL;  (* p-norm mean of the required T over the samples, s *)
        TMax       : LREAL;  (* largest required T, s *)
        Infeasible : BOOL;   (* gravity alone exceeds the torque bound somewhere *)
    END_STRUCT;
END_TYPE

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
END_VAR
VAR CONSTANT
    GC_PlanNodes : INT := 32;  (* table size, see PlanTypes.st *)
END_VAR
VAR
    Res : ST_SplineSample;
    Pt : ST_ProfilePoint;
    Y, Tl, S, S1, S2, S3, Ms, Cs, Ns, Q1, Q2, Dms, Dcs, Dns, Aq, Up, Dn, Tr, R3, R1, Tn, Fv, Dv : LREAL;
    B : DINT;
    I, It : INT;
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
    (* torque: Aq*x^2 + Ns within +-TauLim *)
    Aq := Ms * S2 + Cs * S1 * S1;
    Up := Model.TauLim - Ns;
    Dn := Model.TauLim + Ns;
    IF (Up <= 0.0) OR (Dn <= 0.0) THEN
        Res.Infeasible := TRUE;
    ELSIF Aq > 0.0 THEN
        Res.TReq := MAX(Res.TReq, SQRT(Aq / Up));
    ELSE
        Res.TReq := MAX(Res.TReq, SQRT(-Aq / Dn));
    END_IF;
    (* joint speed and acceleration *)
    Res.TReq := MAX(Res.TReq, ABS(Q1 * S1) / Model.VelLim);
    Res.TReq := MAX(Res.TReq, SQRT(ABS(Q1 * S2 + Q2 * S1 * S1) / Model.AccLim));
    (* torque rate: RateLim*T^3 - R1*T^2 - R3 = 0, Newton from above (convex, increasing) *)
    R3 := ABS(Dms * S1 * S2 + Ms * S3 + Dcs * S1 * S1 * S1 + 2.0 * Cs * S1 * S2);
    R1 := ABS(Dns * S1);
    IF R3 + R1 > 0.0 THEN
        IF R3 > 0.0 THEN
            Tn := EXP(LN(R3 / RateLim) / 3.0) + R1 / RateLim;
        ELSE
            Tn := R1 / RateLim;
        END_IF;
        FOR It := 1 TO 6 DO
            Fv := (RateLim * Tn - R1) * Tn * Tn - R3;
            Dv := (3.0 * RateLim * Tn - 2.0 * R1) * Tn;
            IF Dv > 0.0 THEN
                Tn := Tn - Fv / Dv;
            END_IF;
        END_FOR;
        Res.TReq := MAX(Res.TReq, Tn);
    END_IF;
    IF X > 0.0 THEN
        Res.Tau[I] := ABS(Aq * X * X + Ns);
        Tr := (Dms * S1 * S2 + Ms * S3 + Dcs * S1 * S1 * S1 + 2.0 * Cs * S1 * S2) * X * X * X + Dns * S1 * X;
        Res.Rate[I] := ABS(Tr);
    END_IF;
END_FOR;
F_SplineSampleAt := Res;
END_FUNCTION

(* F_SplineObjectiveAt - over the 201 planner samples: the largest required T
   and its p-norm mean (MEAN((T_k/TMax)^P))^(1/P)*TMax, a smooth stand-in
   for the maximum that the planner descends *)
FUNCTION F_SplineObjectiveAt : ST_SplineObjective
VAR_IN_OUT
    Tab   : ST_PlanPathTable;     (* finished path table *)
    Bt    : ST_SplineBasisTable;  (* basis at the samples *)
    Prof  : ST_SplineProfile;     (* shape *)
END_VAR
VAR_INPUT
    Model   : ST_PlanModel;  (* bounds (derated) *)
    RateLim : LREAL;         (* bound of |dtau/dt|, N*m/s *)
    P       : LREAL;         (* exponent of the p-norm, - *)
END_VAR
VAR CONSTANT
    GC_SplineSamples : INT := 200;  (* intervals of the planner's samples *)
END_VAR
VAR
    Res : ST_SplineObjective;
    Req : ARRAY[0..200] OF LREAL;
    Smp : ST_SplineSample;
    K : INT;
    Sum, Ratio : LREAL;
END_VAR
FOR K := 0 TO GC_SplineSamples DO
    Smp := F_SplineSampleAt(Tab := Tab, Basis := Bt.B[K], Prof := Prof, Model := Model, RateLim := RateLim, X := 0.0);
    Req[K] := Smp.TReq;
    Res.TMax := MAX(Res.TMax, Smp.TReq);
    IF Smp.Infeasible THEN
        Res.Infeasible := TRUE;
    END_IF;
END_FOR;
Sum := 0.0;
IF Res.TMax > 0.0 THEN
    FOR K := 0 TO GC_SplineSamples DO
        Ratio := Req[K] / Res.TMax;
        IF Ratio > 0.02 THEN
            Sum := Sum + EXP(P * LN(Ratio));
        END_IF;
    END_FOR;
    Res.Smooth := Res.TMax * EXP(LN(Sum / INT_TO_LREAL(GC_SplineSamples + 1)) / P);
END_IF;
F_SplineObjectiveAt := Res;
END_FUNCTION

(* F_SplineFromFree - the coefficients of a shape from its ten free ones
   (Coef[3..12]; the ends are fixed at rest) *)
FUNCTION F_SplineFromFree : ST_SplineProfile
VAR_INPUT
    Free : T_SplineFree;  (* Coef[3..12], - *)
END_VAR
VAR
    Res : ST_SplineProfile;
    K : INT;
END_VAR
FOR K := 1 TO 10 DO
    Res.Coef[K + 2] := Free[K];
END_FOR;
Res.Coef[13] := 1.0;
Res.Coef[14] := 1.0;
Res.Coef[15] := 1.0;
F_SplineFromFree := Res;
END_FUNCTION
