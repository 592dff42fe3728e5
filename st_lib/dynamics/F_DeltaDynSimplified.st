(* ===========================================================================
   F_DeltaDynSimpJointKin - SIMPLIFIED Delta dynamics, joint space.
   Same interface, parts and errors as F_DeltaDynJointKin; Mass = Ia + (mp+mb)*J^T*J.
   Model (the common simplified one, for comparison): 1/3 of each passive
   arm pair's mass is moved to the platform, 2/3 to the elbow:
     tau = Ia*qdd + (mp+mb)*J^T*(Xdd - [0,0,g]^T) - Ga + tau_f
     Ia = Im*N^2 + a^2*(ma/3 + me + 2*mb/3)
     Ga_i = a*(ma/2 + me + 2*mb/3)*g*COS(theta_i)
   =========================================================================== *)
FUNCTION F_DeltaDynSimpJointKin : ST_DeltaDynResult
VAR_INPUT
    Geo  : ST_DeltaGeometry;  (* robot geometry (m, rad) *)
    Mass : ST_DeltaMass;      (* mass / friction parameters (kg, kg*m^2, N*m) *)
    Kin  : ST_DeltaJacobian;  (* F_DeltaJacobian at the current (theta, X) *)
    Qd   : T_Joint3;          (* joint velocities, rad/s *)
    Qdd  : T_Joint3;          (* joint accelerations, rad/s^2 *)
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
    Xbx, Xby, Xbz : LREAL;         (* velocity part of Xdd, m/s^2 *)
END_VAR

IF Kin.Error <> KinOk THEN
    Res.Error := Kin.Error;
    F_DeltaDynSimpJointKin := Res;
    RETURN;
END_IF;
IF NOT (F_IsFiniteBounded(Qd[1], 1.0E6) AND F_IsFiniteBounded(Qd[2], 1.0E6)
        AND F_IsFiniteBounded(Qd[3], 1.0E6) AND F_IsFiniteBounded(Qdd[1], 1.0E6)
        AND F_IsFiniteBounded(Qdd[2], 1.0E6) AND F_IsFiniteBounded(Qdd[3], 1.0E6)) THEN
    Res.Error := KinNotFinite;
    F_DeltaDynSimpJointKin := Res;
    RETURN;
END_IF;

ArmA := Geo.ActiveArm;
Grav := Mass.Gravity;

(* elbow tangents t_i (columns of Ju / a) and normals n_i (columns of Ju2 / a), eq. 3-28, 3-29 *)
Tx1 := -Kin.SinTheta[1] * Geo.CosAzimuth[1];  Ty1 := -Kin.SinTheta[1] * Geo.SinAzimuth[1];  Tz1 := Kin.CosTheta[1];
Tx2 := -Kin.SinTheta[2] * Geo.CosAzimuth[2];  Ty2 := -Kin.SinTheta[2] * Geo.SinAzimuth[2];  Tz2 := Kin.CosTheta[2];
Tx3 := -Kin.SinTheta[3] * Geo.CosAzimuth[3];  Ty3 := -Kin.SinTheta[3] * Geo.SinAzimuth[3];  Tz3 := Kin.CosTheta[3];

Qd1 := Qd[1];  Qd2 := Qd[2];  Qd3 := Qd[3];
(* platform velocity Xd = J * qd, eq. 3-20 *)
Vx := Kin.J.M[1, 1] * Qd1 + Kin.J.M[1, 2] * Qd2 + Kin.J.M[1, 3] * Qd3;
Vy := Kin.J.M[2, 1] * Qd1 + Kin.J.M[2, 2] * Qd2 + Kin.J.M[2, 3] * Qd3;
Vz := Kin.J.M[3, 1] * Qd1 + Kin.J.M[3, 2] * Qd2 + Kin.J.M[3, 3] * Qd3;

(* Rhs_i = (JqDot*qd - JxDot*Xd)_i = 2a*qd_i*(t_i.Xd) - a*(Cz*SIN(t)+Cx*COS(t))*qd_i^2 - |Xd|^2, eq. 3-35 *)
VelSq := Vx * Vx + Vy * Vy + Vz * Vz;
Rhs1 := ArmA * Qd1 * (2.0 * (Tx1 * Vx + Ty1 * Vy + Tz1 * Vz)
        - (Kin.Pos.Z * Kin.SinTheta[1] + Kin.ArmX[1] * Kin.CosTheta[1]) * Qd1) - VelSq;
Rhs2 := ArmA * Qd2 * (2.0 * (Tx2 * Vx + Ty2 * Vy + Tz2 * Vz)
        - (Kin.Pos.Z * Kin.SinTheta[2] + Kin.ArmX[2] * Kin.CosTheta[2]) * Qd2) - VelSq;
Rhs3 := ArmA * Qd3 * (2.0 * (Tx3 * Vx + Ty3 * Vy + Tz3 * Vz)
        - (Kin.Pos.Z * Kin.SinTheta[3] + Kin.ArmX[3] * Kin.CosTheta[3]) * Qd3) - VelSq;

(* Xdd = J*qdd + Xb, Xb = Jx^-1 * Rhs (eq. 3-35) *)
Xbx := Kin.JxInv.M[1, 1] * Rhs1 + Kin.JxInv.M[1, 2] * Rhs2 + Kin.JxInv.M[1, 3] * Rhs3;
Xby := Kin.JxInv.M[2, 1] * Rhs1 + Kin.JxInv.M[2, 2] * Rhs2 + Kin.JxInv.M[2, 3] * Rhs3;
Xbz := Kin.JxInv.M[3, 1] * Rhs1 + Kin.JxInv.M[3, 2] * Rhs2 + Kin.JxInv.M[3, 3] * Rhs3;
Res.Acc.X := Kin.J.M[1, 1] * Qdd[1] + Kin.J.M[1, 2] * Qdd[2] + Kin.J.M[1, 3] * Qdd[3] + Xbx;
Res.Acc.Y := Kin.J.M[2, 1] * Qdd[1] + Kin.J.M[2, 2] * Qdd[2] + Kin.J.M[2, 3] * Qdd[3] + Xby;
Res.Acc.Z := Kin.J.M[3, 1] * Qdd[1] + Kin.J.M[3, 2] * Qdd[2] + Kin.J.M[3, 3] * Qdd[3] + Xbz;

(* simplified model: 1/3 of each rod on the platform, 2/3 on the elbow *)
Iat := Mass.MotorInertia * Mass.GearRatio * Mass.GearRatio
     + ArmA * ArmA * (Mass.ArmMass / 3.0 + Mass.ElbowMass + 2.0 * Mass.RodMass / 3.0);
Mpb := Mass.PlatformMass + Mass.RodMass;

(* M(q) = Iat*I + (mp+mb)*J^T*J *)
(* S_ij = J(:,i).J(:,j) (J^T*J) *)
S11 := Kin.J.M[1, 1] * Kin.J.M[1, 1] + Kin.J.M[2, 1] * Kin.J.M[2, 1] + Kin.J.M[3, 1] * Kin.J.M[3, 1];
S12 := Kin.J.M[1, 1] * Kin.J.M[1, 2] + Kin.J.M[2, 1] * Kin.J.M[2, 2] + Kin.J.M[3, 1] * Kin.J.M[3, 2];
S13 := Kin.J.M[1, 1] * Kin.J.M[1, 3] + Kin.J.M[2, 1] * Kin.J.M[2, 3] + Kin.J.M[3, 1] * Kin.J.M[3, 3];
S22 := Kin.J.M[1, 2] * Kin.J.M[1, 2] + Kin.J.M[2, 2] * Kin.J.M[2, 2] + Kin.J.M[3, 2] * Kin.J.M[3, 2];
S23 := Kin.J.M[1, 2] * Kin.J.M[1, 3] + Kin.J.M[2, 2] * Kin.J.M[2, 3] + Kin.J.M[3, 2] * Kin.J.M[3, 3];
S33 := Kin.J.M[1, 3] * Kin.J.M[1, 3] + Kin.J.M[2, 3] * Kin.J.M[2, 3] + Kin.J.M[3, 3] * Kin.J.M[3, 3];
Res.Mass.M[1, 1] := Iat + Mpb * S11;
Res.Mass.M[1, 2] := Mpb * S12;
Res.Mass.M[1, 3] := Mpb * S13;
Res.Mass.M[2, 2] := Iat + Mpb * S22;
Res.Mass.M[2, 3] := Mpb * S23;
Res.Mass.M[3, 3] := Iat + Mpb * S33;
Res.Mass.M[2, 1] := Res.Mass.M[1, 2];
Res.Mass.M[3, 1] := Res.Mass.M[1, 3];
Res.Mass.M[3, 2] := Res.Mass.M[2, 3];

(* inertial part M(q)*qdd *)
Res.Inertial[1] := Res.Mass.M[1, 1] * Qdd[1] + Res.Mass.M[1, 2] * Qdd[2] + Res.Mass.M[1, 3] * Qdd[3];
Res.Inertial[2] := Res.Mass.M[2, 1] * Qdd[1] + Res.Mass.M[2, 2] * Qdd[2] + Res.Mass.M[2, 3] * Qdd[3];
Res.Inertial[3] := Res.Mass.M[3, 1] * Qdd[1] + Res.Mass.M[3, 2] * Qdd[2] + Res.Mass.M[3, 3] * Qdd[3];

(* bias: (mp+mb)*J^T*Xb *)
Res.Bias[1] := Mpb * (Kin.J.M[1, 1] * Xbx + Kin.J.M[2, 1] * Xby + Kin.J.M[3, 1] * Xbz);
Res.Bias[2] := Mpb * (Kin.J.M[1, 2] * Xbx + Kin.J.M[2, 2] * Xby + Kin.J.M[3, 2] * Xbz);
Res.Bias[3] := Mpb * (Kin.J.M[1, 3] * Xbx + Kin.J.M[2, 3] * Xby + Kin.J.M[3, 3] * Xbz);

(* gravity, simplified split *)
GravP := (Mass.PlatformMass + Mass.RodMass) * Grav;
GravA := ArmA * (0.5 * Mass.ArmMass + Mass.ElbowMass + 2.0 * Mass.RodMass / 3.0) * Grav;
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
Res.Qd := Qd;
Res.Qdd := Qdd;
Res.Error := KinOk;
F_DeltaDynSimpJointKin := Res;
END_FUNCTION

(* ===========================================================================
   F_DeltaDynSimpJoint - simplified joint-space inverse dynamics from (q, qd, qdd).
   Runs F_DeltaFk and F_DeltaJacobian, then F_DeltaDynSimpJointKin.
   =========================================================================== *)
FUNCTION F_DeltaDynSimpJoint : ST_DeltaDynResult
VAR_INPUT
    Geo   : ST_DeltaGeometry;  (* robot geometry (m, rad) *)
    Mass  : ST_DeltaMass;      (* mass / friction parameters (kg, kg*m^2, N*m) *)
    Theta : T_Joint3;          (* joint angles, rad *)
    Qd    : T_Joint3;          (* joint velocities, rad/s *)
    Qdd   : T_Joint3;          (* joint accelerations, rad/s^2 *)
END_VAR
VAR
    Res : ST_DeltaDynResult;
    Fk  : ST_FkResult;
END_VAR

Fk := F_DeltaFk(Geo, Theta);
IF Fk.Error <> KinOk THEN
    Res.Error := Fk.Error;
    F_DeltaDynSimpJoint := Res;
    RETURN;
END_IF;
F_DeltaDynSimpJoint := F_DeltaDynSimpJointKin(Geo, Mass, F_DeltaJacobian(Geo, Theta, Fk.Pos), Qd, Qdd);
END_FUNCTION

(* ===========================================================================
   F_DeltaDynSimpTaskKin - SIMPLIFIED Delta dynamics, task space.
   Same interface, parts and errors as F_DeltaDynTaskKin; Mass = Ia*J^-1 + (mp+mb)*J^T.
   Model (the common simplified one, for comparison): 1/3 of each passive
   arm pair's mass is moved to the platform, 2/3 to the elbow:
     tau = Ia*qdd + (mp+mb)*J^T*(Xdd - [0,0,g]^T) - Ga + tau_f
     Ia = Im*N^2 + a^2*(ma/3 + me + 2*mb/3)
     Ga_i = a*(ma/2 + me + 2*mb/3)*g*COS(theta_i)
   =========================================================================== *)
FUNCTION F_DeltaDynSimpTaskKin : ST_DeltaDynResult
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
    Qb1, Qb2, Qb3 : LREAL;         (* velocity part of qdd, rad/s^2 *)
    Ji1x, Ji1y, Ji1z : LREAL;      (* row 1 of J^-1, rad/m *)
    Ji2x, Ji2y, Ji2z : LREAL;      (* row 2 of J^-1, rad/m *)
    Ji3x, Ji3y, Ji3z : LREAL;      (* row 3 of J^-1, rad/m *)
    Mq : ST_Mat3;                  (* joint-space mass matrix, kg*m^2 *)
END_VAR

IF Kin.Error <> KinOk THEN
    Res.Error := Kin.Error;
    F_DeltaDynSimpTaskKin := Res;
    RETURN;
END_IF;
IF NOT (F_IsFiniteBounded(Vel.X, 1.0E6) AND F_IsFiniteBounded(Vel.Y, 1.0E6)
        AND F_IsFiniteBounded(Vel.Z, 1.0E6) AND F_IsFiniteBounded(Acc.X, 1.0E6)
        AND F_IsFiniteBounded(Acc.Y, 1.0E6) AND F_IsFiniteBounded(Acc.Z, 1.0E6)) THEN
    Res.Error := KinNotFinite;
    F_DeltaDynSimpTaskKin := Res;
    RETURN;
END_IF;
(* serial singularity: J^-1 = Jq^-1 * Jx needs Jq_ii <> 0 *)
IF NOT (Kin.SerialMeasure > 1.0E-12) THEN
    Res.Error := KinSingular;
    F_DeltaDynSimpTaskKin := Res;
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

(* simplified model: 1/3 of each rod on the platform, 2/3 on the elbow *)
Iat := Mass.MotorInertia * Mass.GearRatio * Mass.GearRatio
     + ArmA * ArmA * (Mass.ArmMass / 3.0 + Mass.ElbowMass + 2.0 * Mass.RodMass / 3.0);
Mpb := Mass.PlatformMass + Mass.RodMass;

(* M(q) = Iat*I + (mp+mb)*J^T*J *)
(* S_ij = J(:,i).J(:,j) (J^T*J) *)
S11 := Kin.J.M[1, 1] * Kin.J.M[1, 1] + Kin.J.M[2, 1] * Kin.J.M[2, 1] + Kin.J.M[3, 1] * Kin.J.M[3, 1];
S12 := Kin.J.M[1, 1] * Kin.J.M[1, 2] + Kin.J.M[2, 1] * Kin.J.M[2, 2] + Kin.J.M[3, 1] * Kin.J.M[3, 2];
S13 := Kin.J.M[1, 1] * Kin.J.M[1, 3] + Kin.J.M[2, 1] * Kin.J.M[2, 3] + Kin.J.M[3, 1] * Kin.J.M[3, 3];
S22 := Kin.J.M[1, 2] * Kin.J.M[1, 2] + Kin.J.M[2, 2] * Kin.J.M[2, 2] + Kin.J.M[3, 2] * Kin.J.M[3, 2];
S23 := Kin.J.M[1, 2] * Kin.J.M[1, 3] + Kin.J.M[2, 2] * Kin.J.M[2, 3] + Kin.J.M[3, 2] * Kin.J.M[3, 3];
S33 := Kin.J.M[1, 3] * Kin.J.M[1, 3] + Kin.J.M[2, 3] * Kin.J.M[2, 3] + Kin.J.M[3, 3] * Kin.J.M[3, 3];
Res.Mass.M[1, 1] := Iat + Mpb * S11;
Res.Mass.M[1, 2] := Mpb * S12;
Res.Mass.M[1, 3] := Mpb * S13;
Res.Mass.M[2, 2] := Iat + Mpb * S22;
Res.Mass.M[2, 3] := Mpb * S23;
Res.Mass.M[3, 3] := Iat + Mpb * S33;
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

(* bias: Iat*Qb *)
Res.Bias[1] := Iat * Qb1;
Res.Bias[2] := Iat * Qb2;
Res.Bias[3] := Iat * Qb3;

(* gravity, simplified split *)
GravP := (Mass.PlatformMass + Mass.RodMass) * Grav;
GravA := ArmA * (0.5 * Mass.ArmMass + Mass.ElbowMass + 2.0 * Mass.RodMass / 3.0) * Grav;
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
F_DeltaDynSimpTaskKin := Res;
END_FUNCTION

(* ===========================================================================
   F_DeltaDynSimpTask - simplified task-space inverse dynamics from (X, Xd, Xdd).
   Runs F_DeltaIk and F_DeltaJacobian, then F_DeltaDynSimpTaskKin.
   =========================================================================== *)
FUNCTION F_DeltaDynSimpTask : ST_DeltaDynResult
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
    F_DeltaDynSimpTask := Res;
    RETURN;
END_IF;
F_DeltaDynSimpTask := F_DeltaDynSimpTaskKin(Geo, Mass, F_DeltaJacobian(Geo, Ik.Theta, Pos), Vel, Acc);
END_FUNCTION
