(* ===========================================================================
   F_DeltaIk - inverse kinematics of the Delta robot (eq. 3-1 ... 3-5).

   For arm i the platform point in the arm frame is (eq. 3-2)
       C_i = Rz(-phi_i) * X - [R - r, 0, 0]
   and theta_1i solves (eq. 3-5)
       Cx*COS(t) + Cz*SIN(t) = K,  K = (|C|^2 + a^2 - b^2) / (2a).
   Half-angle substitution u = TAN(t/2) gives (K+Cx)u^2 - 2Cz*u + (K-Cx) = 0;
   the elbow-out root (elbow radially outward, the smaller t) is taken in
   the cancellation-free form
       u = Num/Den,  Num = K - Cx,  Den = Cz + SQRT(Cx^2 + Cz^2 - K^2),
   evaluated with every length multiplied by 2a (Num, Den, Cx, Cz, K; u is
   unchanged), so that K needs no division.
   Cx^2 + Cz^2 - K^2 < 0 on any arm -> KinUnreachable.  A NaN input or one with
   magnitude > 1.0E6 m -> KinNotFinite.

   Assembly mode.  The same angles also reach the mirror image of X in the
   plane of the elbows B_i (eq. 3-6: both points are at distance b from every
   B_i); F_DeltaFk returns the one with the larger z, i.e. the side of the
   normal N = (B_2 - B_1) x (B_3 - B_1) with N_z >= 0 (the N side if N_z = 0).
   A point on the other side (platform above the elbow plane, the other
   assembly mode) -> KinWrongAssemblyMode, so F_DeltaFk(F_DeltaIk(X)) = X for
   every KinOk result.  With r_i = X - B_i (row i of Jx, eq. 3-18), u_i its
   horizontal part and h_i = a*SIN(t_i):
       N_z = sum over (i,j,k) = (1,2,3), (2,3,1), (3,1,2) of (u_j x u_k)_z,
       (X - B_1) . N = det Jx = Z*N_z - sum of h_i*(u_j x u_k)_z,
   and X is on F_DeltaFk's side iff both have the same sign, N_z = 0 counting
   as positive (det Jx = 0, the platform in the elbow plane, is accepted).
   The test needs no trigonometry: from u = TAN(t/2),
       Q*COS(t) = Den^2 - Num^2,  Q*SIN(t) = 2*Num*Den,  Q = Den^2 + Num^2,
   so each elbow is used in homogeneous form with the weight Q_i > 0, which
   multiplies N_z and det Jx by Q_1*Q_2*Q_3 and leaves their signs.  (On the
   curve Num = Den = 0, where t = 0 is returned, the weight is 0 and the
   test accepts the point.)
   On error Theta is zero.
   =========================================================================== *)
FUNCTION F_DeltaIk : ST_IkResult
VAR_INPUT
    Geo : ST_DeltaGeometry;  (* robot geometry (m, rad) *)
    X   : LREAL;             (* platform centre x, base frame, m *)
    Y   : LREAL;             (* platform centre y, base frame, m *)
    Z   : LREAL;             (* platform centre z (positive downward), m *)
END_VAR
VAR
    Res     : ST_IkResult;
    Offs    : LREAL;  (* R - r, m *)
    ConstK  : LREAL;  (* (R-r)^2 + a^2 - b^2, m^2 *)
    APlusO  : LREAL;  (* a + (R-r), m *)
    OMinusA : LREAL;  (* (R-r) - a, m *)
    TwoA    : LREAL;  (* 2a, m *)
    SumSq   : LREAL;  (* x^2 + y^2 + z^2 + ConstK, m^2 *)
    Radial  : LREAL;  (* COS(phi)*x + SIN(phi)*y, m *)
    Cxa     : LREAL;  (* 2a*C_xi (eq. 3-2), m^2 *)
    Ka      : LREAL;  (* 2a*K of eq. 3-5, m^2 *)
    TwoOffs : LREAL;  (* 2*(R - r), m *)
    Za      : LREAL;  (* 2a*z, m^2 *)
    ZaSq    : LREAL;  (* (2a*z)^2, m^4 *)
    Disc    : LREAL;  (* (2a)^2*(Cx^2 + Cz^2 - K^2), m^4 *)
    Num1, Num2, Num3 : LREAL;  (* 2a*(K - Cx) of arm i, m^2 *)
    Den1, Den2, Den3 : LREAL;  (* 2a*Cz + SQRT(Disc) of arm i, m^2 *)
    NumSq, DenSq : LREAL;      (* Num^2, Den^2 of the current arm, m^4 *)
    Q1, Q2, Q3 : LREAL;        (* weights Den^2 + Num^2 of the elbows, m^4 *)
    Qrho    : LREAL;           (* Q*(a*COS(t) + R - r), radial elbow coordinate times Q, m^5 *)
    Nd1, Nd2, Nd3 : LREAL;     (* Num*Den = Q*SIN(t)/2 of arm i, m^4 *)
    U1x, U1y, U2x, U2y, U3x, U3y : LREAL;  (* Q_i * (horizontal part of X - B_i), m^5 *)
    A1, A2, A3 : LREAL;        (* (U2 x U3)_z, (U3 x U1)_z, (U1 x U2)_z, m^10 *)
    NzQ     : LREAL;           (* Q1*Q2*Q3 * N_z, m^14 *)
    DetQ    : LREAL;           (* Q1*Q2*Q3 * det Jx, m^15 *)
    InRange : BOOL;            (* |X|, |Y|, |Z| <= 1.0E6 (FALSE for NaN) *)
END_VAR

(* reject infinite / absurd inputs and NaN (x <> x) *)
InRange := (ABS(X) <= 1.0E6) AND (ABS(Y) <= 1.0E6) AND (ABS(Z) <= 1.0E6);
IF NOT InRange OR (X <> X) OR (Y <> Y) OR (Z <> Z) THEN
    Res.Error := KinNotFinite;
    F_DeltaIk := Res;
    RETURN;
END_IF;

Offs := Geo.BaseRadius - Geo.PlatformRadius;
ConstK := Offs * Offs + Geo.ActiveArm * Geo.ActiveArm - Geo.PassiveArm * Geo.PassiveArm;
APlusO := Geo.ActiveArm + Offs;
OMinusA := Offs - Geo.ActiveArm;
TwoA := 2.0 * Geo.ActiveArm;
TwoOffs := 2.0 * Offs;
Za := TwoA * Z;
ZaSq := Za * Za;
SumSq := X * X + Y * Y + Z * Z + ConstK;

(* ---- arm 1: eq. 3-2, 3-5, then the elbow (eq. 3-7) in homogeneous form ---- *)
Radial := Geo.CosAzimuth[1] * X + Geo.SinAzimuth[1] * Y;
Cxa := TwoA * (Radial - Offs);
Ka := SumSq - TwoOffs * Radial;
Disc := Cxa * Cxa + ZaSq - Ka * Ka;
IF Disc < 0.0 THEN
    Res.Error := KinUnreachable;
    F_DeltaIk := Res;
    RETURN;
END_IF;
Num1 := Ka - Cxa;
Den1 := Za + SQRT(Disc);
NumSq := Num1 * Num1;
DenSq := Den1 * Den1;
Q1 := DenSq + NumSq;
Qrho := APlusO * DenSq + OMinusA * NumSq;
U1x := Q1 * X - Qrho * Geo.CosAzimuth[1];
U1y := Q1 * Y - Qrho * Geo.SinAzimuth[1];
Nd1 := Num1 * Den1;

(* ---- arm 2 ---- *)
Radial := Geo.CosAzimuth[2] * X + Geo.SinAzimuth[2] * Y;
Cxa := TwoA * (Radial - Offs);
Ka := SumSq - TwoOffs * Radial;
Disc := Cxa * Cxa + ZaSq - Ka * Ka;
IF Disc < 0.0 THEN
    Res.Error := KinUnreachable;
    F_DeltaIk := Res;
    RETURN;
END_IF;
Num2 := Ka - Cxa;
Den2 := Za + SQRT(Disc);
NumSq := Num2 * Num2;
DenSq := Den2 * Den2;
Q2 := DenSq + NumSq;
Qrho := APlusO * DenSq + OMinusA * NumSq;
U2x := Q2 * X - Qrho * Geo.CosAzimuth[2];
U2y := Q2 * Y - Qrho * Geo.SinAzimuth[2];
Nd2 := Num2 * Den2;

(* ---- arm 3 ---- *)
Radial := Geo.CosAzimuth[3] * X + Geo.SinAzimuth[3] * Y;
Cxa := TwoA * (Radial - Offs);
Ka := SumSq - TwoOffs * Radial;
Disc := Cxa * Cxa + ZaSq - Ka * Ka;
IF Disc < 0.0 THEN
    Res.Error := KinUnreachable;
    F_DeltaIk := Res;
    RETURN;
END_IF;
Num3 := Ka - Cxa;
Den3 := Za + SQRT(Disc);
NumSq := Num3 * Num3;
DenSq := Den3 * Den3;
Q3 := DenSq + NumSq;
Qrho := APlusO * DenSq + OMinusA * NumSq;
U3x := Q3 * X - Qrho * Geo.CosAzimuth[3];
U3y := Q3 * Y - Qrho * Geo.SinAzimuth[3];
Nd3 := Num3 * Den3;

(* ---- assembly mode: X on the side of the elbow plane F_DeltaFk returns ---- *)
A1 := U2x * U3y - U2y * U3x;
A2 := U3x * U1y - U3y * U1x;
A3 := U1x * U2y - U1y * U2x;
NzQ := Q1 * A1 + Q2 * A2 + Q3 * A3;
DetQ := Z * NzQ - TwoA * (Nd1 * A1 + Nd2 * A2 + Nd3 * A3);
IF ((NzQ >= 0.0) AND (DetQ < 0.0)) OR ((NzQ < 0.0) AND (DetQ > 0.0)) THEN
    Res.Error := KinWrongAssemblyMode;
    F_DeltaIk := Res;
    RETURN;
END_IF;

(* ---- angles t = 2*ATAN(Num/Den), eq. 3-5 (ATAN2 form when Den <= 0) ---- *)
IF Den1 > 0.0 THEN
    Res.Theta[1] := 2.0 * ATAN(Num1 / Den1);
ELSE
    Res.Theta[1] := F_WrapPi(2.0 * F_Atan2(Num1, Den1));
END_IF;
IF Den2 > 0.0 THEN
    Res.Theta[2] := 2.0 * ATAN(Num2 / Den2);
ELSE
    Res.Theta[2] := F_WrapPi(2.0 * F_Atan2(Num2, Den2));
END_IF;
IF Den3 > 0.0 THEN
    Res.Theta[3] := 2.0 * ATAN(Num3 / Den3);
ELSE
    Res.Theta[3] := F_WrapPi(2.0 * F_Atan2(Num3, Den3));
END_IF;

Res.Error := KinOk;
F_DeltaIk := Res;
END_FUNCTION

(* ===========================================================================
   F_DeltaIkVec - F_DeltaIk with the position given as an ST_Vec3.
   =========================================================================== *)
FUNCTION F_DeltaIkVec : ST_IkResult
VAR_INPUT
    Geo : ST_DeltaGeometry;  (* robot geometry (m, rad) *)
    Pos : ST_Vec3;           (* platform centre, base frame, m *)
END_VAR
F_DeltaIkVec := F_DeltaIk(Geo, Pos.X, Pos.Y, Pos.Z);
END_FUNCTION
