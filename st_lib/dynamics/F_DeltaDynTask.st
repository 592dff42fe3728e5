(* ===========================================================================
   F_DeltaDynTaskKin - non-simplified Delta dynamics, task space.
   Task-space inverse dynamics from a precomputed Jacobian (eq. 3-37).
   Given X (in Kin), Xd, Xdd:  qd = J^-1*Xd,
     qdd = J^-1*Xdd + Jq^-1*(JxDot*Xd - JqDot*qd)              (eq. 3-36).
   Parts: Inertial = Mx*Xdd with Mx = M(q)*J^-1 =
     (Iat + (1/6)*J^T*Ju*mb)*J^-1 + J^T*(mp+mb) + (1/6)*Ju^T*mb  (in Mass),
   Bias = (Iat + (1/6)*J^T*Ju*mb)*Jq^-1*(JxDot*Xd - JqDot*qd) + (1/6)*J^T*Ju2*mb*qd^2,
   Gravity, Friction; Total = their sum.  For computed-torque control in task
   space call it with Acc = the commanded acceleration.
   Errors: Kin.Error passed through; KinSingular when Kin.SerialMeasure <= 1.0E-12;
   KinNotFinite for NaN / ABS > 1.0E6 inputs.
   Model (non-simplified, eq. 3-30 with the digest's corrections; uniform
   thin rods; motor inertia reflected as Im*N^2):
     tau = (Iat + (1/6)*J^T*Ju*mb)*qdd + [J^T*(mp+mb) + (1/6)*Ju^T*mb]*Xdd
           + (1/6)*J^T*Ju2*mb*qd^2 - Gpt - Gat + tau_f
     Iat = Im*N^2 + a^2*(ma/3 + me + mb/3)                  (eq. 3-31, 3-32)
     Gat_i = a*(ma/2 + me + mb/2)*g*COS(theta_i)            (eq. 3-33)
     Gpt = J^T*(mp + 3/2*mb)*[0, 0, g]^T                    (eq. 3-34)
     tau_f = Kv*qd + Fc*sgn_eps(qd)     (section 3.4.2, output side)
   Ju has columns a*t_i (elbow tangents), Ju2 columns a*n_i (centripetal
   directions), qd^2 element-wise (eq. 3-28, 3-29 corrected).
   =========================================================================== *)
FUNCTION F_DeltaDynTaskKin : ST_DeltaDynResult
VAR_INPUT
    Geo  : ST_DeltaGeometry;  (* robot geometry (m, rad) *)
    Mass : ST_DeltaMass;      (* mass / friction parameters (kg, kg*m^2, N*m) *)
    Kin  : ST_DeltaJacobian;  (* F_DeltaJacobian at the current (theta, X) *)
    Vel  : ST_Vec3;           (* platform velocity, m/s *)
    Acc  : ST_Vec3;           (* platform acceleration, m/s^2 *)
END_VAR
VAR
    Res  : ST_DeltaDynResult;
    ArmA : LREAL;                  (* a, m *)
    Grav : LREAL;                  (* g, m/s^2 *)
    Tx1, Ty1, Tz1 : LREAL;         (* elbow tangent t_1 (unit), - *)
    Tx2, Ty2, Tz2 : LREAL;         (* elbow tangent t_2 (unit), - *)
    Tx3, Ty3, Tz3 : LREAL;         (* elbow tangent t_3 (unit), - *)
    Qd1, Qd2, Qd3 : LREAL;         (* joint velocities, rad/s *)
    Vx, Vy, Vz : LREAL;            (* platform velocity, m/s *)
    VelSq : LREAL;                 (* |Xd|^2, m^2/s^2 *)
    Rhs1, Rhs2, Rhs3 : LREAL;      (* (JqDot*qd - JxDot*Xd)_i, m^2/s^2 *)
    Iat  : LREAL;                  (* joint-side arm inertia, kg*m^2 *)
    Mpb  : LREAL;                  (* mp + mb, kg *)
    S11, S12, S13, S22, S23, S33 : LREAL;  (* J^T*J, m^2 *)
    GravP : LREAL;                 (* platform-side weight, N *)
    GravA : LREAL;                 (* arm-side gravity moment factor, N*m *)
    Mb6a : LREAL;                  (* mb*a/6, kg*m *)
    P11, P12, P13, P21, P22, P23, P31, P32, P33 : LREAL;  (* J(:,i).t_j, m *)
    Q1s, Q2s, Q3s : LREAL;         (* mb*a/6*qd_i^2, kg*m/s^2 *)
    Wx, Wy, Wz : LREAL;            (* (mb/6)*Ju2*qd^2, N *)
    Fx, Fy, Fz : LREAL;            (* force-like sums, N *)
    Qb1, Qb2, Qb3 : LREAL;         (* velocity part of qdd, rad/s^2 *)
    Ji1x, Ji1y, Ji1z : LREAL;      (* row 1 of J^-1, rad/m *)
    Ji2x, Ji2y, Ji2z : LREAL;      (* row 2 of J^-1, rad/m *)
    Ji3x, Ji3y, Ji3z : LREAL;      (* row 3 of J^-1, rad/m *)
    Mq : ST_Mat3;                  (* joint-space mass matrix, kg*m^2 *)
END_VAR

IF Kin.Error <> KinOk THEN
    Res.Error := Kin.Error;
    F_DeltaDynTaskKin := Res;
    RETURN;
END_IF;
IF NOT (F_IsFiniteBounded(Vel.X, 1.0E6) AND F_IsFiniteBounded(Vel.Y, 1.0E6)
        AND F_IsFiniteBounded(Vel.Z, 1.0E6) AND F_IsFiniteBounded(Acc.X, 1.0E6)
        AND F_IsFiniteBounded(Acc.Y, 1.0E6) AND F_IsFiniteBounded(Acc.Z, 1.0E6)) THEN
    Res.Error := KinNotFinite;
    F_DeltaDynTaskKin := Res;
    RETURN;
END_IF;
(* serial singularity: J^-1 = Jq^-1 * Jx needs Jq_ii <> 0 *)
IF NOT (Kin.SerialMeasure > 1.0E-12) THEN
    Res.Error := KinSingular;
    F_DeltaDynTaskKin := Res;
    RETURN;
END_IF;

ArmA := Geo.ActiveArm;
Grav := Mass.Gravity;

(* elbow tangents t_i (columns of Ju / a) and normals n_i (columns of Ju2 / a), eq. 3-28, 3-29 *)
Tx1 := -Kin.SinTheta[1] * Geo.CosAzimuth[1];  Ty1 := -Kin.SinTheta[1] * Geo.SinAzimuth[1];  Tz1 := Kin.CosTheta[1];
Tx2 := -Kin.SinTheta[2] * Geo.CosAzimuth[2];  Ty2 := -Kin.SinTheta[2] * Geo.SinAzimuth[2];  Tz2 := Kin.CosTheta[2];
Tx3 := -Kin.SinTheta[3] * Geo.CosAzimuth[3];  Ty3 := -Kin.SinTheta[3] * Geo.SinAzimuth[3];  Tz3 := Kin.CosTheta[3];

(* joint velocities qd = J^-1 * Xd = Jq^-1 * Jx * Xd *)
Qd1 := (Kin.Jx.M[1, 1] * Vel.X + Kin.Jx.M[1, 2] * Vel.Y + Kin.Jx.M[1, 3] * Vel.Z) / Kin.Jq[1];
Qd2 := (Kin.Jx.M[2, 1] * Vel.X + Kin.Jx.M[2, 2] * Vel.Y + Kin.Jx.M[2, 3] * Vel.Z) / Kin.Jq[2];
Qd3 := (Kin.Jx.M[3, 1] * Vel.X + Kin.Jx.M[3, 2] * Vel.Y + Kin.Jx.M[3, 3] * Vel.Z) / Kin.Jq[3];
Vx := Vel.X;  Vy := Vel.Y;  Vz := Vel.Z;

(* Rhs_i = (JqDot*qd - JxDot*Xd)_i = 2a*qd_i*(t_i.Xd) - a*(Cz*SIN(t)+Cx*COS(t))*qd_i^2 - |Xd|^2, eq. 3-35 *)
VelSq := Vx * Vx + Vy * Vy + Vz * Vz;
Rhs1 := ArmA * Qd1 * (2.0 * (Tx1 * Vx + Ty1 * Vy + Tz1 * Vz)
        - (Kin.Pos.Z * Kin.SinTheta[1] + Kin.ArmX[1] * Kin.CosTheta[1]) * Qd1) - VelSq;
Rhs2 := ArmA * Qd2 * (2.0 * (Tx2 * Vx + Ty2 * Vy + Tz2 * Vz)
        - (Kin.Pos.Z * Kin.SinTheta[2] + Kin.ArmX[2] * Kin.CosTheta[2]) * Qd2) - VelSq;
Rhs3 := ArmA * Qd3 * (2.0 * (Tx3 * Vx + Ty3 * Vy + Tz3 * Vz)
        - (Kin.Pos.Z * Kin.SinTheta[3] + Kin.ArmX[3] * Kin.CosTheta[3]) * Qd3) - VelSq;

(* qdd = J^-1*Xdd + Qb, Qb = Jq^-1*(JxDot*Xd - JqDot*qd) = -Rhs_i/Jq_ii, eq. 3-36 *)
Qb1 := -Rhs1 / Kin.Jq[1];
Qb2 := -Rhs2 / Kin.Jq[2];
Qb3 := -Rhs3 / Kin.Jq[3];
(* J^-1 = Jq^-1 * Jx: row i of Jx divided by Jq_ii *)
Ji1x := Kin.Jx.M[1, 1] / Kin.Jq[1];  Ji1y := Kin.Jx.M[1, 2] / Kin.Jq[1];  Ji1z := Kin.Jx.M[1, 3] / Kin.Jq[1];
Ji2x := Kin.Jx.M[2, 1] / Kin.Jq[2];  Ji2y := Kin.Jx.M[2, 2] / Kin.Jq[2];  Ji2z := Kin.Jx.M[2, 3] / Kin.Jq[2];
Ji3x := Kin.Jx.M[3, 1] / Kin.Jq[3];  Ji3y := Kin.Jx.M[3, 2] / Kin.Jq[3];  Ji3z := Kin.Jx.M[3, 3] / Kin.Jq[3];
Res.Qdd[1] := Ji1x * Acc.X + Ji1y * Acc.Y + Ji1z * Acc.Z + Qb1;
Res.Qdd[2] := Ji2x * Acc.X + Ji2y * Acc.Y + Ji2z * Acc.Z + Qb2;
Res.Qdd[3] := Ji3x * Acc.X + Ji3y * Acc.Y + Ji3z * Acc.Z + Qb3;

(* eq. 3-31, 3-32 with the motor inertia reflected through the reducer *)
Iat := Mass.MotorInertia * Mass.GearRatio * Mass.GearRatio
     + ArmA * ArmA * (Mass.ArmMass / 3.0 + Mass.ElbowMass + Mass.RodMass / 3.0);
Mpb := Mass.PlatformMass + Mass.RodMass;
Mb6a := Mass.RodMass * ArmA / 6.0;

(* M(q) = Iat*I + (mb/6)*(J^T*Ju + Ju^T*J) + (mp+mb)*J^T*J, from eq. 3-30 with Xdd = J*qdd + ... *)
(* S_ij = J(:,i).J(:,j) (J^T*J) *)
S11 := Kin.J.M[1, 1] * Kin.J.M[1, 1] + Kin.J.M[2, 1] * Kin.J.M[2, 1] + Kin.J.M[3, 1] * Kin.J.M[3, 1];
S12 := Kin.J.M[1, 1] * Kin.J.M[1, 2] + Kin.J.M[2, 1] * Kin.J.M[2, 2] + Kin.J.M[3, 1] * Kin.J.M[3, 2];
S13 := Kin.J.M[1, 1] * Kin.J.M[1, 3] + Kin.J.M[2, 1] * Kin.J.M[2, 3] + Kin.J.M[3, 1] * Kin.J.M[3, 3];
S22 := Kin.J.M[1, 2] * Kin.J.M[1, 2] + Kin.J.M[2, 2] * Kin.J.M[2, 2] + Kin.J.M[3, 2] * Kin.J.M[3, 2];
S23 := Kin.J.M[1, 2] * Kin.J.M[1, 3] + Kin.J.M[2, 2] * Kin.J.M[2, 3] + Kin.J.M[3, 2] * Kin.J.M[3, 3];
S33 := Kin.J.M[1, 3] * Kin.J.M[1, 3] + Kin.J.M[2, 3] * Kin.J.M[2, 3] + Kin.J.M[3, 3] * Kin.J.M[3, 3];
(* P_ij = J(:,i).t_j (J^T*Ju / a) *)
P11 := Kin.J.M[1, 1] * Tx1 + Kin.J.M[2, 1] * Ty1 + Kin.J.M[3, 1] * Tz1;
P12 := Kin.J.M[1, 1] * Tx2 + Kin.J.M[2, 1] * Ty2 + Kin.J.M[3, 1] * Tz2;
P13 := Kin.J.M[1, 1] * Tx3 + Kin.J.M[2, 1] * Ty3 + Kin.J.M[3, 1] * Tz3;
P21 := Kin.J.M[1, 2] * Tx1 + Kin.J.M[2, 2] * Ty1 + Kin.J.M[3, 2] * Tz1;
P22 := Kin.J.M[1, 2] * Tx2 + Kin.J.M[2, 2] * Ty2 + Kin.J.M[3, 2] * Tz2;
P23 := Kin.J.M[1, 2] * Tx3 + Kin.J.M[2, 2] * Ty3 + Kin.J.M[3, 2] * Tz3;
P31 := Kin.J.M[1, 3] * Tx1 + Kin.J.M[2, 3] * Ty1 + Kin.J.M[3, 3] * Tz1;
P32 := Kin.J.M[1, 3] * Tx2 + Kin.J.M[2, 3] * Ty2 + Kin.J.M[3, 3] * Tz2;
P33 := Kin.J.M[1, 3] * Tx3 + Kin.J.M[2, 3] * Ty3 + Kin.J.M[3, 3] * Tz3;
Res.Mass.M[1, 1] := Iat + Mpb * S11 + 2.0 * Mb6a * P11;
Res.Mass.M[1, 2] := Mpb * S12 + Mb6a * (P12 + P21);
Res.Mass.M[1, 3] := Mpb * S13 + Mb6a * (P13 + P31);
Res.Mass.M[2, 2] := Iat + Mpb * S22 + 2.0 * Mb6a * P22;
Res.Mass.M[2, 3] := Mpb * S23 + Mb6a * (P23 + P32);
Res.Mass.M[3, 3] := Iat + Mpb * S33 + 2.0 * Mb6a * P33;
Res.Mass.M[2, 1] := Res.Mass.M[1, 2];
Res.Mass.M[3, 1] := Res.Mass.M[1, 3];
Res.Mass.M[3, 2] := Res.Mass.M[2, 3];

(* task-space mass matrix Mx = M(q) * J^-1 (eq. 3-37: (Iat + J^T*Ju*mb/6)*J^-1 + J^T*(mp+mb) + Ju^T*mb/6) *)
Mq := Res.Mass;
Res.Mass.M[1, 1] := Mq.M[1, 1] * Ji1x + Mq.M[1, 2] * Ji2x + Mq.M[1, 3] * Ji3x;
Res.Mass.M[1, 2] := Mq.M[1, 1] * Ji1y + Mq.M[1, 2] * Ji2y + Mq.M[1, 3] * Ji3y;
Res.Mass.M[1, 3] := Mq.M[1, 1] * Ji1z + Mq.M[1, 2] * Ji2z + Mq.M[1, 3] * Ji3z;
Res.Mass.M[2, 1] := Mq.M[2, 1] * Ji1x + Mq.M[2, 2] * Ji2x + Mq.M[2, 3] * Ji3x;
Res.Mass.M[2, 2] := Mq.M[2, 1] * Ji1y + Mq.M[2, 2] * Ji2y + Mq.M[2, 3] * Ji3y;
Res.Mass.M[2, 3] := Mq.M[2, 1] * Ji1z + Mq.M[2, 2] * Ji2z + Mq.M[2, 3] * Ji3z;
Res.Mass.M[3, 1] := Mq.M[3, 1] * Ji1x + Mq.M[3, 2] * Ji2x + Mq.M[3, 3] * Ji3x;
Res.Mass.M[3, 2] := Mq.M[3, 1] * Ji1y + Mq.M[3, 2] * Ji2y + Mq.M[3, 3] * Ji3y;
Res.Mass.M[3, 3] := Mq.M[3, 1] * Ji1z + Mq.M[3, 2] * Ji2z + Mq.M[3, 3] * Ji3z;

(* inertial part Mx*Xdd *)
Res.Inertial[1] := Res.Mass.M[1, 1] * Acc.X + Res.Mass.M[1, 2] * Acc.Y + Res.Mass.M[1, 3] * Acc.Z;
Res.Inertial[2] := Res.Mass.M[2, 1] * Acc.X + Res.Mass.M[2, 2] * Acc.Y + Res.Mass.M[2, 3] * Acc.Z;
Res.Inertial[3] := Res.Mass.M[3, 1] * Acc.X + Res.Mass.M[3, 2] * Acc.Y + Res.Mass.M[3, 3] * Acc.Z;

(* bias: (Iat + (1/6)*J^T*Ju*mb)*Qb + (1/6)*J^T*Ju2*mb*qd^2, eq. 3-37 *)
(* W = (mb/6)*Ju2*qd^2 = (mb/6)*SUM a*qd_i^2*n_i, n_i = [-COS(t)COS(phi), -COS(t)SIN(phi), -SIN(t)] *)
Q1s := Mb6a * Qd1 * Qd1;  Q2s := Mb6a * Qd2 * Qd2;  Q3s := Mb6a * Qd3 * Qd3;
Wx := -(Q1s * Kin.CosTheta[1] * Geo.CosAzimuth[1] + Q2s * Kin.CosTheta[2] * Geo.CosAzimuth[2] + Q3s * Kin.CosTheta[3] * Geo.CosAzimuth[3]);
Wy := -(Q1s * Kin.CosTheta[1] * Geo.SinAzimuth[1] + Q2s * Kin.CosTheta[2] * Geo.SinAzimuth[2] + Q3s * Kin.CosTheta[3] * Geo.SinAzimuth[3]);
Wz := -(Q1s * Kin.SinTheta[1] + Q2s * Kin.SinTheta[2] + Q3s * Kin.SinTheta[3]);
(* add (mb/6)*Ju*Qb = (mb/6)*SUM a*Qb_i*t_i *)
Fx := Wx + Mb6a * (Qb1 * Tx1 + Qb2 * Tx2 + Qb3 * Tx3);
Fy := Wy + Mb6a * (Qb1 * Ty1 + Qb2 * Ty2 + Qb3 * Ty3);
Fz := Wz + Mb6a * (Qb1 * Tz1 + Qb2 * Tz2 + Qb3 * Tz3);
Res.Bias[1] := Iat * Qb1 + Kin.J.M[1, 1] * Fx + Kin.J.M[2, 1] * Fy + Kin.J.M[3, 1] * Fz;
Res.Bias[2] := Iat * Qb2 + Kin.J.M[1, 2] * Fx + Kin.J.M[2, 2] * Fy + Kin.J.M[3, 2] * Fz;
Res.Bias[3] := Iat * Qb3 + Kin.J.M[1, 3] * Fx + Kin.J.M[2, 3] * Fy + Kin.J.M[3, 3] * Fz;

(* gravity: -Gpt - Gat, eq. 3-33, 3-34 (the rod is split 1/2 : 1/2) *)
GravP := (Mass.PlatformMass + 1.5 * Mass.RodMass) * Grav;
GravA := ArmA * (0.5 * Mass.ArmMass + Mass.ElbowMass + 0.5 * Mass.RodMass) * Grav;
Res.Gravity[1] := -GravP * Kin.J.M[3, 1] - GravA * Kin.CosTheta[1];
Res.Gravity[2] := -GravP * Kin.J.M[3, 2] - GravA * Kin.CosTheta[2];
Res.Gravity[3] := -GravP * Kin.J.M[3, 3] - GravA * Kin.CosTheta[3];

(* joint friction at the output side: Kv*qd + Fc*sgn_eps(qd) *)
Res.Friction[1] := Mass.ViscousFriction * Qd1 + Mass.CoulombFriction * F_SmoothSign(Qd1, Mass.FrictionEps);
Res.Friction[2] := Mass.ViscousFriction * Qd2 + Mass.CoulombFriction * F_SmoothSign(Qd2, Mass.FrictionEps);
Res.Friction[3] := Mass.ViscousFriction * Qd3 + Mass.CoulombFriction * F_SmoothSign(Qd3, Mass.FrictionEps);

Res.Total[1] := Res.Inertial[1] + Res.Bias[1] + Res.Gravity[1] + Res.Friction[1];
Res.Total[2] := Res.Inertial[2] + Res.Bias[2] + Res.Gravity[2] + Res.Friction[2];
Res.Total[3] := Res.Inertial[3] + Res.Bias[3] + Res.Gravity[3] + Res.Friction[3];
Res.Theta := Kin.Theta;
Res.Pos := Kin.Pos;
Res.Vel.X := Vx;  Res.Vel.Y := Vy;  Res.Vel.Z := Vz;
Res.Qd[1] := Qd1;  Res.Qd[2] := Qd2;  Res.Qd[3] := Qd3;
Res.Acc := Acc;
Res.Error := KinOk;
F_DeltaDynTaskKin := Res;
END_FUNCTION

(* ===========================================================================
   F_DeltaDynTask - non-simplified task-space inverse dynamics from (X, Xd, Xdd).
   Runs F_DeltaIk and F_DeltaJacobian, then F_DeltaDynTaskKin (see there).
   Errors of the inverse kinematics are passed through.
   =========================================================================== *)
FUNCTION F_DeltaDynTask : ST_DeltaDynResult
VAR_INPUT
    Geo  : ST_DeltaGeometry;  (* robot geometry (m, rad) *)
    Mass : ST_DeltaMass;      (* mass / friction parameters (kg, kg*m^2, N*m) *)
    Pos  : ST_Vec3;           (* platform position, m *)
    Vel  : ST_Vec3;           (* platform velocity, m/s *)
    Acc  : ST_Vec3;           (* platform acceleration, m/s^2 *)
END_VAR
VAR
    Res : ST_DeltaDynResult;
    Ik  : ST_IkResult;
END_VAR

Ik := F_DeltaIk(Geo, Pos.X, Pos.Y, Pos.Z);
IF Ik.Error <> KinOk THEN
    Res.Error := Ik.Error;
    F_DeltaDynTask := Res;
    RETURN;
END_IF;
F_DeltaDynTask := F_DeltaDynTaskKin(Geo, Mass, F_DeltaJacobian(Geo, Ik.Theta, Pos), Vel, Acc);
END_FUNCTION
