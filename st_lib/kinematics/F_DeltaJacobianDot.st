(* ===========================================================================
   F_DeltaJacobianDot - analytic time derivatives of the Jacobians, as needed
   by eq. 3-35 (Jq*qdd + JqDot*qd = Jx*Xdd + JxDot*Xd) and eq. 3-36.
   With the elbow tangent t_i = [-SIN(t)COS(phi), -SIN(t)SIN(phi), COS(t)]:
       row i of JxDot = (Xd - a*qd_i*t_i)^T                 (d/dt of eq. 3-19)
       JqDot_ii = a*((t_i . Xd) - (Cz*SIN(t) + Cx*COS(t))*qd_i)  (d/dt of 3-17)
       JDot = Jx^-1 * (diag(JqDot) - JxDot*J)               (d/dt of eq. 3-20)
   Qd and Vel must be consistent (Vel = J*Qd); this is not checked.
   Error is copied from Jac (the matrices are zero unless Jac.Error = KinOk).
   =========================================================================== *)
FUNCTION F_DeltaJacobianDot : ST_DeltaJacobianDot
VAR_INPUT
    Geo : ST_DeltaGeometry;  (* robot geometry (m, rad) *)
    Jac : ST_DeltaJacobian;  (* Jacobians at the current pose *)
    Qd  : T_Joint3;          (* joint velocities, rad/s *)
    Vel : ST_Vec3;           (* platform velocity, m/s *)
END_VAR
VAR
    Res : ST_DeltaJacobianDot;
    I   : INT;     (* arm index *)
    K   : INT;     (* column index *)
    Tx, Ty, Tz : LREAL;   (* elbow tangent t_i, - *)
    Ad  : LREAL;   (* a*qd_i, m/s *)
    Tmp : ST_Mat3; (* diag(JqDot) - JxDot*J, m^2/s *)
END_VAR

Res.Error := Jac.Error;
IF Jac.Error <> KinOk THEN
    F_DeltaJacobianDot := Res;
    RETURN;
END_IF;

FOR I := 1 TO 3 DO
    Tx := -Jac.SinTheta[I] * Geo.CosAzimuth[I];
    Ty := -Jac.SinTheta[I] * Geo.SinAzimuth[I];
    Tz := Jac.CosTheta[I];
    Ad := Geo.ActiveArm * Qd[I];
    Res.JxDot.M[I, 1] := Vel.X - Ad * Tx;
    Res.JxDot.M[I, 2] := Vel.Y - Ad * Ty;
    Res.JxDot.M[I, 3] := Vel.Z - Ad * Tz;
    Res.JqDot[I] := Geo.ActiveArm * (Tx * Vel.X + Ty * Vel.Y + Tz * Vel.Z)
                  - Ad * (Jac.Pos.Z * Jac.SinTheta[I] + Jac.ArmX[I] * Jac.CosTheta[I]);
END_FOR;

FOR I := 1 TO 3 DO
    FOR K := 1 TO 3 DO
        Tmp.M[I, K] := -(Res.JxDot.M[I, 1] * Jac.J.M[1, K]
                       + Res.JxDot.M[I, 2] * Jac.J.M[2, K]
                       + Res.JxDot.M[I, 3] * Jac.J.M[3, K]);
    END_FOR;
    Tmp.M[I, I] := Tmp.M[I, I] + Res.JqDot[I];
END_FOR;
Res.JDot := F_Mat3Mul(Jac.JxInv, Tmp);
F_DeltaJacobianDot := Res;
END_FUNCTION
