(* ===========================================================================
   F_DeltaIkPassive - passive joint angles theta_2i, theta_3i of eq. 3-1 for
   a consistent pair (Theta, Pos) (e.g. from F_DeltaIk or F_DeltaFk).
       theta_3i = ACOS(Cy_i / b)                                   (eq. 3-3)
       theta_1i + theta_2i = F_Atan2(Cz - a*SIN(t1), Cx - a*COS(t1))
   (the signed form of eq. 3-4, valid because SIN(theta_3i) >= 0); theta_2i
   is wrapped into (-pi, pi].  ABS(Cy_i) > b -> KinUnreachable.
   Not needed by the dynamics; for display, limits and collision checks.
   =========================================================================== *)
FUNCTION F_DeltaIkPassive : ST_IkPassiveResult
VAR_INPUT
    Geo   : ST_DeltaGeometry;  (* robot geometry (m, rad) *)
    Theta : T_Joint3;          (* actuated angles theta_1i, rad *)
    Pos   : ST_Vec3;           (* platform centre, base frame, m *)
END_VAR
VAR
    Res    : ST_IkPassiveResult;
    I      : INT;    (* arm index *)
    Offs   : LREAL;  (* R - r, m *)
    Cx     : LREAL;  (* C_xi, m *)
    Cy     : LREAL;  (* C_yi, m *)
    Ratio  : LREAL;  (* Cy/b, - *)
    Sum12  : LREAL;  (* theta_1i + theta_2i, rad *)
END_VAR

IF NOT (F_IsFiniteBounded(Pos.X, 1.0E6) AND F_IsFiniteBounded(Pos.Y, 1.0E6)
        AND F_IsFiniteBounded(Pos.Z, 1.0E6) AND F_IsFiniteBounded(Theta[1], 1.0E6)
        AND F_IsFiniteBounded(Theta[2], 1.0E6) AND F_IsFiniteBounded(Theta[3], 1.0E6)) THEN
    Res.Error := KinNotFinite;
    F_DeltaIkPassive := Res;
    RETURN;
END_IF;

Offs := Geo.BaseRadius - Geo.PlatformRadius;
FOR I := 1 TO 3 DO
    Cx := Geo.CosAzimuth[I] * Pos.X + Geo.SinAzimuth[I] * Pos.Y - Offs;   (* eq. 3-2 *)
    Cy := Geo.CosAzimuth[I] * Pos.Y - Geo.SinAzimuth[I] * Pos.X;
    Ratio := Cy / Geo.PassiveArm;
    IF ABS(Ratio) > 1.0 THEN
        Res.Error := KinUnreachable;
        Res.Theta2[1] := 0.0; Res.Theta2[2] := 0.0; Res.Theta2[3] := 0.0;
        Res.Theta3[1] := 0.0; Res.Theta3[2] := 0.0; Res.Theta3[3] := 0.0;
        F_DeltaIkPassive := Res;
        RETURN;
    END_IF;
    Res.Theta3[I] := ACOS(Ratio);                                        (* eq. 3-3 *)
    Sum12 := F_Atan2(Pos.Z - Geo.ActiveArm * SIN(Theta[I]),
                     Cx - Geo.ActiveArm * COS(Theta[I]));                  (* eq. 3-1 *)
    Res.Theta2[I] := F_WrapPi(Sum12 - Theta[I]);
END_FOR;
Res.Error := KinOk;
F_DeltaIkPassive := Res;
END_FUNCTION
