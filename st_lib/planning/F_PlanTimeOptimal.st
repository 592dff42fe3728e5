(* ===========================================================================
   F_PlanTimeOptimal.st - building blocks of the dynamics-based time-optimal
   search (thesis section 3.4.2, eq. 3-49..3-65; DIGEST section 8).

   Along the ellipse q = q(s), and with the modified sine on unit time and a
   duration T (x = 1/T), every joint torque at a sample is
       tau = (Ms*sdd + Cs*sd^2)*x^2 + Kv*Q1*sd*x + Ns + Fc*sgn(Q1*sd*x)
   (eq. 3-52..3-55 with the viscous term scaling with 1/T, DIGEST section 8),
   q_dot = Q1*sd*x and q_ddot = (Q1*sdd + Q2*sd^2)*x^2.  For one sample and
   one bound the largest x that keeps the bound on all of [0, x] is the
   smallest positive root of a quadratic, so the smallest T of a given Af is
   a maximum over samples of closed-form roots.  Ms, Cs, Ns, Q1, Q2 come from
   the dynamics of st_lib/dynamics (F_DeltaDynTaskKin), tabulated once per
   path (they do not depend on a, Af or T) and interpolated at s(u).
   =========================================================================== *)

(* F_PlanPathCoefAt - Ms, Cs, Ns, q, q', q'' at s on the ellipse, from one
   inverse-kinematics, Jacobian and task-space dynamics call:
   F_DeltaDynTaskKin with Vel = dP/ds and Acc = d2P/ds2 returns
   Qd = q', Qdd = q'', Inertial + Bias = Cs (sd = 1, sdd = 0), Gravity = Ns,
   and Mass = Mx, so that Ms = Mx*dP/ds (eq. 3-53). *)
FUNCTION F_PlanPathCoefAt : ST_PlanPathCoef
VAR_INPUT
    Geo  : ST_DeltaGeometry;  (* robot geometry *)
    Mass : ST_DeltaMass;      (* mass parameters (friction is not used here) *)
    Path : ST_EllipsePath;    (* from F_EllipsePathMake *)
    S    : LREAL;             (* path parameter, - *)
END_VAR
VAR
    Res : ST_PlanPathCoef;
    Pt  : ST_PathPoint;
    Ik  : ST_IkResult;
    Kin : ST_DeltaJacobian;
    Dyn : ST_DeltaDynResult;
    I   : INT;
END_VAR
Res.S := S;
IF Path.Error <> PlanOk THEN
    Res.Error := PlanBadInput;
    F_PlanPathCoefAt := Res;
    RETURN;
END_IF;
Pt := F_EllipsePoint(Path, S);
Res.Pos := Pt.Pos;
Ik := F_DeltaIkVec(Geo, Pt.Pos);
IF Ik.Error <> KinOk THEN
    (* a point reachable only in the other assembly mode is outside this robot's workspace too *)
    IF Ik.Error = KinUnreachable OR Ik.Error = KinWrongAssemblyMode THEN
        Res.Error := PlanUnreachable;
    ELSE
        Res.Error := PlanBadInput;
    END_IF;
    F_PlanPathCoefAt := Res;
    RETURN;
END_IF;
Kin := F_DeltaJacobian(Geo, Ik.Theta, Pt.Pos);
Dyn := F_DeltaDynTaskKin(Geo, Mass, Kin, Pt.D1, Pt.D2);
IF Dyn.Error <> KinOk THEN
    IF Dyn.Error = KinSingular THEN
        Res.Error := PlanSingular;
    ELSE
        Res.Error := PlanBadInput;
    END_IF;
    F_PlanPathCoefAt := Res;
    RETURN;
END_IF;
FOR I := 1 TO 3 DO
    Res.Q[I] := Ik.Theta[I];
    Res.Q1[I] := Dyn.Qd[I];
    Res.Q2[I] := Dyn.Qdd[I];
    Res.Ms[I] := Dyn.Mass.M[I, 1] * Pt.D1.X + Dyn.Mass.M[I, 2] * Pt.D1.Y + Dyn.Mass.M[I, 3] * Pt.D1.Z;
    Res.Cs[I] := Dyn.Inertial[I] + Dyn.Bias[I];
    Res.Ns[I] := Dyn.Gravity[I];
END_FOR;
Res.Error := PlanOk;
F_PlanPathCoefAt := Res;
END_FUNCTION

(* F_PlanTableSetNode - stores the coefficients of node J (s = J/GC_PlanNodes) *)
FUNCTION F_PlanTableSetNode : BOOL
VAR_IN_OUT
    Tab : ST_PlanPathTable;  (* table being filled *)
END_VAR
VAR_INPUT
    J    : INT;              (* node index, 0..GC_PlanNodes *)
    Coef : ST_PlanPathCoef;  (* from F_PlanPathCoefAt at s = J/GC_PlanNodes *)
END_VAR
VAR
    I : INT;
END_VAR
VAR CONSTANT
    GC_PlanNodes : INT := 32;  (* table size, see PlanTypes.st *)
END_VAR
IF (J < 0) OR (J > GC_PlanNodes) THEN
    F_PlanTableSetNode := FALSE;
    RETURN;
END_IF;
FOR I := 1 TO 3 DO
    Tab.Val[J, I] := Coef.Ms[I];
    Tab.Val[J, 3 + I] := Coef.Cs[I];
    Tab.Val[J, 6 + I] := Coef.Ns[I];
    Tab.Val[J, 9 + I] := Coef.Q1[I];
    Tab.Val[J, 12 + I] := Coef.Q2[I];
END_FOR;
F_PlanTableSetNode := TRUE;
END_FUNCTION

(* F_PlanTableFinish - cubic coefficients for base nodes 1..GC_PlanNodes-2:
   the Lagrange cubic through nodes b-1, b, b+1, b+2 (t = -1, 0, 1, 2),
     c0 = y0, c1 = -y_1/3 - y0/2 + y1 - y2/6, c2 = y_1/2 - y0 + y1/2,
     c3 = -y_1/6 + y0/2 - y1/2 + y2/6 *)
FUNCTION F_PlanTableFinish : BOOL
VAR_IN_OUT
    Tab : ST_PlanPathTable;  (* table with every node filled *)
END_VAR
VAR
    B, Q, I, P : INT;
    Ym, Y0, Y1, Y2 : LREAL;  (* values at b-1, b, b+1, b+2 *)
    C : ARRAY[0..3] OF LREAL;
END_VAR
VAR CONSTANT
    GC_PlanNodes : INT := 32;  (* table size, see PlanTypes.st *)
END_VAR
FOR B := 1 TO GC_PlanNodes - 2 DO
    FOR Q := 1 TO 15 DO
        Ym := Tab.Val[B - 1, Q];
        Y0 := Tab.Val[B, Q];
        Y1 := Tab.Val[B + 1, Q];
        Y2 := Tab.Val[B + 2, Q];
        C[0] := Y0;
        C[1] := -Ym / 3.0 - 0.5 * Y0 + Y1 - Y2 / 6.0;
        C[2] := 0.5 * Ym - Y0 + 0.5 * Y1;
        C[3] := (Y2 - Ym) / 6.0 + 0.5 * (Y0 - Y1);
        I := (Q - 1) MOD 3 + 1;
        FOR P := 0 TO 3 DO
            CASE (Q - 1) / 3 OF
                0: Tab.Row[B].Ms[I, P] := C[P];
                1: Tab.Row[B].Cs[I, P] := C[P];
                2: Tab.Row[B].Ns[I, P] := C[P];
                3: Tab.Row[B].Q1[I, P] := C[P];
            ELSE
                Tab.Row[B].Q2[I, P] := C[P];
            END_CASE;
        END_FOR;
    END_FOR;
END_FOR;
F_PlanTableFinish := TRUE;
END_FUNCTION

(* F_PlanTableAt - quantity Q (1..15, see ST_PlanPathTable) interpolated at s *)
FUNCTION F_PlanTableAt : LREAL
VAR_IN_OUT
    Tab : ST_PlanPathTable;  (* finished table *)
END_VAR
VAR_INPUT
    S : LREAL;  (* path parameter, - *)
    Q : INT;    (* quantity index, 1..15 *)
END_VAR
VAR
    Y, Tl : LREAL;
    B : DINT;
    I, P : INT;
    C : ARRAY[0..3] OF LREAL;
END_VAR
VAR CONSTANT
    GC_PlanNodes : INT := 32;  (* table size, see PlanTypes.st *)
END_VAR
Y := S * INT_TO_LREAL(GC_PlanNodes);
B := TRUNC(Y);
IF B < 1 THEN
    B := 1;
ELSIF B > INT_TO_DINT(GC_PlanNodes) - 2 THEN
    B := INT_TO_DINT(GC_PlanNodes) - 2;
END_IF;
Tl := Y - DINT_TO_LREAL(B);
I := LIMIT(1, (Q - 1) MOD 3 + 1, 3);
FOR P := 0 TO 3 DO
    CASE (Q - 1) / 3 OF
        0: C[P] := Tab.Row[B].Ms[I, P];
        1: C[P] := Tab.Row[B].Cs[I, P];
        2: C[P] := Tab.Row[B].Ns[I, P];
        3: C[P] := Tab.Row[B].Q1[I, P];
    ELSE
        C[P] := Tab.Row[B].Q2[I, P];
    END_CASE;
END_FOR;
F_PlanTableAt := C[0] + Tl * (C[1] + Tl * (C[2] + Tl * C[3]));
END_FUNCTION

(* F_PlanProfileBuild - the rising half of the modified sine for F = 1:
   GC_PlanSegSamples samples equally spaced in the phase of segment 1
   (u/F in [0, a]) and as many in segment 2 (u/F in [a, 1]); both segment
   ends are samples, so the acceleration peak u = Af*a and the speed peak
   u = Af are sampled exactly. *)
FUNCTION F_PlanProfileBuild : BOOL
VAR_IN_OUT
    Prof : ST_PlanProfileTable;  (* table to fill *)
END_VAR
VAR_INPUT
    A : LREAL;  (* jerk factor a, - *)
END_VAR
VAR
    K : INT;
    W : LREAL;
    P : ST_ProfilePoint;
END_VAR
VAR CONSTANT
    GC_PlanSegSamples : INT := 60;  (* table size, see PlanTypes.st *)
    GC_PlanHalfSamples : INT := 120;  (* table size, see PlanTypes.st *)
END_VAR
IF NOT F_ModSineValid(A, 0.5) THEN
    F_PlanProfileBuild := FALSE;
    RETURN;
END_IF;
Prof.A := A;
FOR K := 0 TO GC_PlanHalfSamples DO
    IF K <= GC_PlanSegSamples THEN
        W := A * INT_TO_LREAL(K) / INT_TO_LREAL(GC_PlanSegSamples);
        P := F_ModSineHalf(1, W, A, 1.0);
    ELSE
        W := A + (1.0 - A) * INT_TO_LREAL(K - GC_PlanSegSamples) / INT_TO_LREAL(GC_PlanSegSamples);
        P := F_ModSineHalf(2, W, A, 1.0);
    END_IF;
    Prof.UFrac[K] := W;
    Prof.Sigma[K] := P.S;
    Prof.Vel[K] := P.V;
    Prof.AccF[K] := P.A;
END_FOR;
F_PlanProfileBuild := TRUE;
END_FUNCTION

(* F_PlanEvalSample - one sample of F_PlanEvalAf: the three joints' bounds
   on T at (s, sd, sdd), folded into the running maxima of Acc.  Row holds
   the cubics around the sample, Tl its local coordinate. *)
FUNCTION F_PlanEvalSample : BOOL
VAR_IN_OUT
    Row : ST_PlanCoefRow;   (* cubics of the base node around s *)
    Acc : ST_PlanHalfAcc;   (* running maxima of the half *)
END_VAR
VAR_INPUT
    Tl    : LREAL;          (* s*GC_PlanNodes - base node, - *)
    Sd    : LREAL;          (* ds/du, - *)
    Sdd   : LREAL;          (* d2s/du2, - *)
    K     : INT;            (* sample index in the half *)
    Model : ST_PlanModel;   (* friction and bounds *)
    XRef  : LREAL;          (* 1/T of the Coulomb smoothing (<= 0: exact sign), 1/s *)
    XPeak : LREAL;          (* > 0: also fold |tau| at x = XPeak into Acc.Peak, 1/s *)
END_VAR
VAR
    I : INT;
    Sd2, Ms, Cs, Ns, Q1, Q2, Aq, Vq, Bq, G, Up, Dn, Disc, Tc, Coul, Qdd, Tau : LREAL;
END_VAR
Sd2 := Sd * Sd;
FOR I := 1 TO 3 DO
    Ms := Row.Ms[I, 0] + Tl * (Row.Ms[I, 1] + Tl * (Row.Ms[I, 2] + Tl * Row.Ms[I, 3]));
    Cs := Row.Cs[I, 0] + Tl * (Row.Cs[I, 1] + Tl * (Row.Cs[I, 2] + Tl * Row.Cs[I, 3]));
    Ns := Row.Ns[I, 0] + Tl * (Row.Ns[I, 1] + Tl * (Row.Ns[I, 2] + Tl * Row.Ns[I, 3]));
    Q1 := Row.Q1[I, 0] + Tl * (Row.Q1[I, 1] + Tl * (Row.Q1[I, 2] + Tl * Row.Q1[I, 3]));
    Aq := Ms * Sdd + Cs * Sd2;
    Vq := Q1 * Sd;
    Bq := Model.Viscous * Vq;
    IF XRef > 0.0 THEN
        Coul := Model.Coulomb * F_SmoothSign(Vq * XRef, Model.Eps);
    ELSIF Vq > 0.0 THEN
        Coul := Model.Coulomb;
    ELSIF Vq < 0.0 THEN
        Coul := -Model.Coulomb;
    ELSE
        Coul := 0.0;
    END_IF;
    G := Ns + Coul;
    Up := Model.TauLim - G;
    Dn := Model.TauLim + G;
    IF (Up > 0.0) AND (Dn > 0.0) THEN
        Disc := Bq * Bq + 4.0 * Aq * Up;
        IF Disc >= 0.0 THEN
            Tc := (Bq + SQRT(Disc)) / (2.0 * Up);
            IF Tc > Acc.TTau THEN
                Acc.TTau := Tc;  Acc.BindT := BindTorqueMax;  Acc.BindI := I;  Acc.BindK := K;
            END_IF;
        END_IF;
        Disc := Bq * Bq - 4.0 * Aq * Dn;
        IF Disc >= 0.0 THEN
            Tc := (SQRT(Disc) - Bq) / (2.0 * Dn);
            IF Tc > Acc.TTau THEN
                Acc.TTau := Tc;  Acc.BindT := BindTorqueMin;  Acc.BindI := I;  Acc.BindK := K;
            END_IF;
        END_IF;
    ELSE
        Acc.Infeasible := TRUE;
    END_IF;
    IF ABS(Vq) > Acc.VMax THEN
        Acc.VMax := ABS(Vq);  Acc.VelI := I;  Acc.VelK := K;
    END_IF;
    IF XPeak > 0.0 THEN
        Tau := (Aq * XPeak + Bq) * XPeak + Ns + Model.Coulomb * F_SmoothSign(Vq * XPeak, Model.Eps);
        Acc.Peak[I] := MAX(Acc.Peak[I], ABS(Tau));
    END_IF;
    Q2 := Row.Q2[I, 0] + Tl * (Row.Q2[I, 1] + Tl * (Row.Q2[I, 2] + Tl * Row.Q2[I, 3]));
    Qdd := ABS(Q1 * Sdd + Q2 * Sd2);
    IF Qdd > Acc.AMax THEN
        Acc.AMax := Qdd;  Acc.AccI := I;  Acc.AccK := K;
    END_IF;
END_FOR;
F_PlanEvalSample := TRUE;
END_FUNCTION

(* F_PlanEvalAf - the smallest T of each half of the motion for a given Af
   (eq. 3-65 at every sample).  With x = 1/T, per sample and joint:
     tau(x) = Aq*x^2 + Bq*x + G,  Aq = Ms*sdd + Cs*sd^2,  Bq = Kv*Q1*sd,
     G = Ns + Fc*sgn(Q1*sd)   (sgn smoothed at x = XRef when XRef > 0)
   tau <= L on [0, x]:  T >= (Bq + SQRT(Bq^2 + 4*Aq*(L - G)))/(2*(L - G))
   tau >= -L on [0, x]: T >= (SQRT(Bq^2 - 4*Aq*(L + G)) - Bq)/(2*(L + G))
   (no bound when the root is complex or negative), |Q1*sd|*x <= VelLim,
   |Q1*sdd + Q2*sd^2|*x^2 <= AccLim.  Feasible = FALSE when |G| >= L at some
   sample (too heavy to hold, whatever T).  The samples of a half are
   monotone in s, so the loop runs over the table rows (s increasing in the
   rising half, decreasing in the falling half). *)
FUNCTION F_PlanEvalAf : ST_PlanEval
VAR_IN_OUT
    Tab  : ST_PlanPathTable;     (* finished path table *)
    Prof : ST_PlanProfileTable;  (* profile table for the jerk factor a *)
END_VAR
VAR_INPUT
    Af    : LREAL;         (* asymmetry factor, - *)
    Model : ST_PlanModel;  (* friction and the bounds at the samples *)
    XRef  : LREAL;         (* 1/T at which the Coulomb sign is smoothed; <= 0: exact sign (eq. 3-55), 1/s *)
    XPeak : LREAL;         (* > 0: also the peak |tau| per joint at T = 1/XPeak (smooth sign), 1/s *)
END_VAR
VAR
    Res : ST_PlanEval;
    Half, K, B, I : INT;
    F, InvF, S, Y, NodesL : LREAL;
    Acc : ST_PlanHalfAcc;
    Fresh : ST_PlanHalfAcc;
    THalf : LREAL;
    HalfBind : E_PlanBinding;
    HalfAxis : INT;
    HalfU : LREAL;
END_VAR
VAR CONSTANT
    GC_PlanNodes : INT := 32;  (* table size, see PlanTypes.st *)
    GC_PlanHalfSamples : INT := 120;  (* table size, see PlanTypes.st *)
END_VAR
NodesL := INT_TO_LREAL(GC_PlanNodes);
Res.Af := Af;
Res.Feasible := TRUE;
FOR Half := 0 TO 1 DO
    Acc := Fresh;
    K := 0;
    IF Half = 0 THEN
        F := Af;
        InvF := 1.0 / F;
        FOR B := 1 TO GC_PlanNodes - 2 DO
            WHILE K <= GC_PlanHalfSamples DO
                S := F * Prof.Sigma[K];
                Y := S * NodesL;
                IF (B < GC_PlanNodes - 2) AND (Y >= INT_TO_LREAL(B + 1)) THEN
                    EXIT;  (* next row *)
                END_IF;
                IF NOT F_PlanEvalSample(Row := Tab.Row[B], Acc := Acc, Tl := Y - INT_TO_LREAL(B),
                                        Sd := Prof.Vel[K], Sdd := Prof.AccF[K] * InvF, K := K,
                                        Model := Model, XRef := XRef, XPeak := XPeak) THEN
                    EXIT;  (* never: F_PlanEvalSample always returns TRUE *)
                END_IF;
                K := K + 1;
            END_WHILE;
        END_FOR;
    ELSE
        F := 1.0 - Af;
        InvF := 1.0 / F;
        FOR B := GC_PlanNodes - 2 TO 1 BY -1 DO
            WHILE K <= GC_PlanHalfSamples DO
                S := 1.0 - F * Prof.Sigma[K];
                Y := S * NodesL;
                IF (B > 1) AND (Y < INT_TO_LREAL(B)) THEN
                    EXIT;  (* next row down *)
                END_IF;
                IF NOT F_PlanEvalSample(Row := Tab.Row[B], Acc := Acc, Tl := Y - INT_TO_LREAL(B),
                                        Sd := Prof.Vel[K], Sdd := -Prof.AccF[K] * InvF, K := K,
                                        Model := Model, XRef := XRef, XPeak := XPeak) THEN
                    EXIT;  (* never: F_PlanEvalSample always returns TRUE *)
                END_IF;
                K := K + 1;
            END_WHILE;
        END_FOR;
    END_IF;
    IF Acc.Infeasible THEN
        Res.Feasible := FALSE;
    END_IF;
    FOR I := 1 TO 3 DO
        Res.PeakTorque[I] := MAX(Res.PeakTorque[I], Acc.Peak[I]);
    END_FOR;
    (* the binding constraint of this half *)
    THalf := Acc.TTau;  HalfBind := Acc.BindT;  HalfAxis := Acc.BindI;  HalfU := Prof.UFrac[Acc.BindK];
    IF Acc.VMax / Model.VelLim > THalf THEN
        THalf := Acc.VMax / Model.VelLim;  HalfBind := BindVelocity;
        HalfAxis := Acc.VelI;  HalfU := Prof.UFrac[Acc.VelK];
    END_IF;
    IF SQRT(Acc.AMax / Model.AccLim) > THalf THEN
        THalf := SQRT(Acc.AMax / Model.AccLim);  HalfBind := BindAcceleration;
        HalfAxis := Acc.AccI;  HalfU := Prof.UFrac[Acc.AccK];
    END_IF;
    IF Half = 0 THEN
        Res.TRise := THalf;
        Res.T := THalf;  Res.Binding := HalfBind;  Res.BindAxis := HalfAxis;  Res.BindU := F * HalfU;
    ELSE
        Res.TFall := THalf;
        IF THalf > Res.T THEN
            Res.T := THalf;  Res.Binding := HalfBind;  Res.BindAxis := HalfAxis;  Res.BindU := 1.0 - F * HalfU;
        END_IF;
    END_IF;
END_FOR;
F_PlanEvalAf := Res;
END_FUNCTION

(* F_PlanLimitsThesis - the limits of section 3.4.2: 1.5 x the rated output
   torque 36.358 N*m, 39.27 rad/s, 1937.5 rad/s^2, with the given margin at
   the samples (1e-3 in the thesis set) *)
FUNCTION F_PlanLimitsThesis : ST_PlanLimits
VAR_INPUT
    Margin : LREAL;  (* relative margin kept below every limit, - (1.0E-3 in the thesis set) *)
END_VAR
VAR
    Res : ST_PlanLimits;
END_VAR
Res.TorqueMax := 1.5 * 36.358;
Res.VelMax := 39.27;
Res.AccMax := 1937.5;
Res.Margin := Margin;
F_PlanLimitsThesis := Res;
END_FUNCTION
