(* ===========================================================================
   F_DeltaJacobian - velocity Jacobians of the Delta robot
   (eq. 3-15 ... 3-20):   Jx * Xdot = Jq * qdot,   Xdot = J * qdot,
       Jq = a * diag(Cz_i*COS(t_i) - Cx_i*SIN(t_i))          (eq. 3-16, 3-17)
       row i of Jx = (X - B_i)^T (the passive-rod vector)    (eq. 3-18, 3-19)
       J = Jx^-1 * Jq                                         (eq. 3-20)
   Jx^-1 by the adjugate: its columns are (r2 x r3, r3 x r1, r1 x r2)/det,
   r_i the rows of Jx.
   Theta and Pos must be a consistent pair (from F_DeltaIk / F_DeltaFk).
   Singularity measures (both dimensionless in [0, 1]; callers compare them
   with a threshold to refuse motion near singular poses):
       ParallelMeasure = ABS(det Jx)/b^3  (0: parallel/direct singularity)
       SerialMeasure   = MIN ABS(Jq_ii)/(a*b)  (0: serial/inverse singularity;
                         J^-1 and the task-space dynamics need it > 0)
   Error = KinSingular when ParallelMeasure <= 1.0E-12 (then JxInv, J are zero);
   KinNotFinite for NaN / ABS > 1.0E6 inputs.
   =========================================================================== *)
FUNCTION F_DeltaJacobian : ST_DeltaJacobian
VAR_INPUT
    Geo   : ST_DeltaGeometry;  (* robot geometry (m, rad) *)
    Theta : T_Joint3;          (* actuated angles theta_1i, rad *)
    Pos   : ST_Vec3;           (* platform centre, base frame, m *)
END_VAR
VAR
    Res  : ST_DeltaJacobian;
    Offs : LREAL;     (* R - r, m *)
    Rho  : LREAL;     (* a*COS(t) + R - r, m *)
    Cx   : LREAL;     (* C_xi, m *)
    R1x, R1y, R1z : LREAL;   (* row 1 of Jx, m *)
    R2x, R2y, R2z : LREAL;   (* row 2 of Jx, m *)
    R3x, R3y, R3z : LREAL;   (* row 3 of Jx, m *)
    K1x, K1y, K1z : LREAL;   (* r2 x r3, m^2 *)
    K2x, K2y, K2z : LREAL;   (* r3 x r1, m^2 *)
    K3x, K3y, K3z : LREAL;   (* r1 x r2, m^2 *)
    Det    : LREAL;   (* det Jx, m^3 *)
    InvDet : LREAL;   (* 1/det, 1/m^3 *)
    Jq1, Jq2, Jq3 : LREAL;   (* diagonal of Jq, m^2 *)
    Bcube  : LREAL;   (* b^3, m^3 *)
END_VAR

IF NOT (F_IsFiniteBounded(Pos.X, 1.0E6) AND F_IsFiniteBounded(Pos.Y, 1.0E6)
        AND F_IsFiniteBounded(Pos.Z, 1.0E6) AND F_IsFiniteBounded(Theta[1], 1.0E6)
        AND F_IsFiniteBounded(Theta[2], 1.0E6) AND F_IsFiniteBounded(Theta[3], 1.0E6)) THEN
    Res.Error := KinNotFinite;
    F_DeltaJacobian := Res;
    RETURN;
END_IF;

Res.Theta := Theta;
Res.Pos := Pos;
Offs := Geo.BaseRadius - Geo.PlatformRadius;

(* ---- arm 1 ---- *)
Res.CosTheta[1] := COS(Theta[1]);
Res.SinTheta[1] := SIN(Theta[1]);
Rho := Geo.ActiveArm * Res.CosTheta[1] + Offs;
R1x := Pos.X - Rho * Geo.CosAzimuth[1];                       (* eq. 3-19 *)
R1y := Pos.Y - Rho * Geo.SinAzimuth[1];
R1z := Pos.Z - Geo.ActiveArm * Res.SinTheta[1];
Cx := Geo.CosAzimuth[1] * Pos.X + Geo.SinAzimuth[1] * Pos.Y - Offs;   (* eq. 3-2 *)
Res.ArmX[1] := Cx;
Jq1 := Geo.ActiveArm * (Pos.Z * Res.CosTheta[1] - Cx * Res.SinTheta[1]);   (* eq. 3-17 *)

(* ---- arm 2 ---- *)
Res.CosTheta[2] := COS(Theta[2]);
Res.SinTheta[2] := SIN(Theta[2]);
Rho := Geo.ActiveArm * Res.CosTheta[2] + Offs;
R2x := Pos.X - Rho * Geo.CosAzimuth[2];
R2y := Pos.Y - Rho * Geo.SinAzimuth[2];
R2z := Pos.Z - Geo.ActiveArm * Res.SinTheta[2];
Cx := Geo.CosAzimuth[2] * Pos.X + Geo.SinAzimuth[2] * Pos.Y - Offs;
Res.ArmX[2] := Cx;
Jq2 := Geo.ActiveArm * (Pos.Z * Res.CosTheta[2] - Cx * Res.SinTheta[2]);

(* ---- arm 3 ---- *)
Res.CosTheta[3] := COS(Theta[3]);
Res.SinTheta[3] := SIN(Theta[3]);
Rho := Geo.ActiveArm * Res.CosTheta[3] + Offs;
R3x := Pos.X - Rho * Geo.CosAzimuth[3];
R3y := Pos.Y - Rho * Geo.SinAzimuth[3];
R3z := Pos.Z - Geo.ActiveArm * Res.SinTheta[3];
Cx := Geo.CosAzimuth[3] * Pos.X + Geo.SinAzimuth[3] * Pos.Y - Offs;
Res.ArmX[3] := Cx;
Jq3 := Geo.ActiveArm * (Pos.Z * Res.CosTheta[3] - Cx * Res.SinTheta[3]);

Res.Jq[1] := Jq1;
Res.Jq[2] := Jq2;
Res.Jq[3] := Jq3;
Res.Jx.M[1, 1] := R1x;  Res.Jx.M[1, 2] := R1y;  Res.Jx.M[1, 3] := R1z;
Res.Jx.M[2, 1] := R2x;  Res.Jx.M[2, 2] := R2y;  Res.Jx.M[2, 3] := R2z;
Res.Jx.M[3, 1] := R3x;  Res.Jx.M[3, 2] := R3y;  Res.Jx.M[3, 3] := R3z;

(* adjugate of Jx: columns r2 x r3, r3 x r1, r1 x r2 *)
K1x := R2y * R3z - R2z * R3y;
K1y := R2z * R3x - R2x * R3z;
K1z := R2x * R3y - R2y * R3x;
K2x := R3y * R1z - R3z * R1y;
K2y := R3z * R1x - R3x * R1z;
K2z := R3x * R1y - R3y * R1x;
K3x := R1y * R2z - R1z * R2y;
K3y := R1z * R2x - R1x * R2z;
K3z := R1x * R2y - R1y * R2x;
Det := R1x * K1x + R1y * K1y + R1z * K1z;
Res.DetJx := Det;
Bcube := Geo.PassiveArm * Geo.PassiveArm * Geo.PassiveArm;
Res.ParallelMeasure := ABS(Det) / Bcube;
Res.SerialMeasure := MIN(ABS(Jq1), ABS(Jq2), ABS(Jq3)) / (Geo.ActiveArm * Geo.PassiveArm);
IF NOT (Res.ParallelMeasure > 1.0E-12) THEN
    Res.Error := KinSingular;
    F_DeltaJacobian := Res;
    RETURN;
END_IF;
InvDet := 1.0 / Det;
Res.JxInv.M[1, 1] := K1x * InvDet;  Res.JxInv.M[1, 2] := K2x * InvDet;  Res.JxInv.M[1, 3] := K3x * InvDet;
Res.JxInv.M[2, 1] := K1y * InvDet;  Res.JxInv.M[2, 2] := K2y * InvDet;  Res.JxInv.M[2, 3] := K3y * InvDet;
Res.JxInv.M[3, 1] := K1z * InvDet;  Res.JxInv.M[3, 2] := K2z * InvDet;  Res.JxInv.M[3, 3] := K3z * InvDet;

(* J = Jx^-1 * diag(Jq): column j of Jx^-1 scaled by Jq_j, eq. 3-20 *)
Res.J.M[1, 1] := Res.JxInv.M[1, 1] * Jq1;  Res.J.M[1, 2] := Res.JxInv.M[1, 2] * Jq2;  Res.J.M[1, 3] := Res.JxInv.M[1, 3] * Jq3;
Res.J.M[2, 1] := Res.JxInv.M[2, 1] * Jq1;  Res.J.M[2, 2] := Res.JxInv.M[2, 2] * Jq2;  Res.J.M[2, 3] := Res.JxInv.M[2, 3] * Jq3;
Res.J.M[3, 1] := Res.JxInv.M[3, 1] * Jq1;  Res.J.M[3, 2] := Res.JxInv.M[3, 2] * Jq2;  Res.J.M[3, 3] := Res.JxInv.M[3, 3] * Jq3;

Res.Error := KinOk;
F_DeltaJacobian := Res;
END_FUNCTION
