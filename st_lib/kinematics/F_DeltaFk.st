(* ===========================================================================
   F_DeltaFk - closed-form forward kinematics of the Delta robot
   (eq. 3-6, 3-7: intersection of three spheres of radius b).

   Sphere centres (elbows shifted by the platform radius, eq. 3-7):
       B_i = [(a*COS(t_i) + R - r)*COS(phi_i), (a*COS(t_i) + R - r)*SIN(phi_i), a*SIN(t_i)]
   The platform point is equidistant (b) from B_1, B_2, B_3, so it lies on
   the line through the circumcentre O of the triangle B_1 B_2 B_3 along the
   triangle's normal N, at the distance SQRT(b^2 - rho^2) from O, rho being
   the circumradius.  With the edges U = B_2 - B_1, V = B_3 - B_1,
   E = B_3 - B_2 and O = B_1 + Alpha*U + Beta*V, the conditions
   (O - B_1).U = U.U/2 and (O - B_1).V = V.V/2 give (Gram system, its
   determinant is |U x V|^2)
       Alpha = V.V * (U.(B_2 - B_3)) / (2*|N|^2)
       Beta  = U.U * (V.E)           / (2*|N|^2),     N = U x V,
   and the two solutions X = O +- SQRT((b^2 - rho^2)/|N|^2) * N.  The one
   below the base (larger z, z points down) is returned: the sign is that
   of N_z.  If N_z = 0 exactly (elbow plane vertical, both solutions at the
   same height) the solution on the side of N = (B_2 - B_1) x (B_3 - B_1)
   is returned; F_DeltaIk applies the same rule.
   The computation does not divide by any projection of the triangle, so it
   is equally accurate for every orientation of the elbow plane.
   Errors: KinNotFinite (NaN or ABS(theta) > 1.0E6 rad), KinSingular (elbows
   (nearly) collinear: |N| <= 1.0E-12*b^2), KinUnreachable (spheres do not
   intersect: rho > b).
   =========================================================================== *)
FUNCTION F_DeltaFk : ST_FkResult
VAR_INPUT
    Geo   : ST_DeltaGeometry;  (* robot geometry (m, rad) *)
    Theta : T_Joint3;          (* actuated angles theta_1i, rad *)
END_VAR
VAR
    Res  : ST_FkResult;
    Offs : LREAL;                 (* R - r, m *)
    Ca, Sa : LREAL;               (* COS, SIN of theta_1i, - *)
    Rho  : LREAL;                 (* a*COS(theta) + R - r, m *)
    B1x, B1y, B1z : LREAL;        (* sphere centre 1, m *)
    B2x, B2y, B2z : LREAL;        (* sphere centre 2, m *)
    B3x, B3y, B3z : LREAL;        (* sphere centre 3, m *)
    Ux, Uy, Uz : LREAL;           (* U = B2 - B1, m *)
    Vx, Vy, Vz : LREAL;           (* V = B3 - B1, m *)
    Ex, Ey, Ez : LREAL;           (* E = B3 - B2, m *)
    Nx, Ny, Nz : LREAL;           (* N = U x V (normal of the elbow plane), m^2 *)
    N2 : LREAL;                   (* |N|^2, m^4 *)
    InvN2 : LREAL;                (* 1/|N|^2, 1/m^4 *)
    Uu, Vv : LREAL;               (* U.U, V.V, m^2 *)
    Pu, Pv : LREAL;               (* U.(B2 - B3), V.(B3 - B2), m^2 *)
    Alpha, Beta : LREAL;          (* circumcentre O = B1 + Alpha*U + Beta*V, - *)
    Ox, Oy, Oz : LREAL;           (* O - B1, m *)
    H2 : LREAL;                   (* b^2 - rho^2 (squared distance from O), m^2 *)
    Gain    : LREAL;              (* signed SQRT(H2)/|N|, 1/m *)
    InRange : BOOL;               (* every |theta| <= 1.0E6 (FALSE for NaN) *)
END_VAR

InRange := (ABS(Theta[1]) <= 1.0E6) AND (ABS(Theta[2]) <= 1.0E6) AND (ABS(Theta[3]) <= 1.0E6);
IF (Theta[1] <> Theta[1]) OR (Theta[2] <> Theta[2]) OR (Theta[3] <> Theta[3]) OR NOT InRange THEN
    Res.Error := KinNotFinite;
    F_DeltaFk := Res;
    RETURN;
END_IF;

Offs := Geo.BaseRadius - Geo.PlatformRadius;

(* sphere centres, eq. 3-7 *)
Ca := COS(Theta[1]);
Sa := SIN(Theta[1]);
Rho := Geo.ActiveArm * Ca + Offs;
B1x := Rho * Geo.CosAzimuth[1];
B1y := Rho * Geo.SinAzimuth[1];
B1z := Geo.ActiveArm * Sa;

Ca := COS(Theta[2]);
Sa := SIN(Theta[2]);
Rho := Geo.ActiveArm * Ca + Offs;
B2x := Rho * Geo.CosAzimuth[2];
B2y := Rho * Geo.SinAzimuth[2];
B2z := Geo.ActiveArm * Sa;

Ca := COS(Theta[3]);
Sa := SIN(Theta[3]);
Rho := Geo.ActiveArm * Ca + Offs;
B3x := Rho * Geo.CosAzimuth[3];
B3y := Rho * Geo.SinAzimuth[3];
B3z := Geo.ActiveArm * Sa;

(* edges of the elbow triangle and its normal *)
Ux := B2x - B1x;  Uy := B2y - B1y;  Uz := B2z - B1z;
Vx := B3x - B1x;  Vy := B3y - B1y;  Vz := B3z - B1z;
Ex := B3x - B2x;  Ey := B3y - B2y;  Ez := B3z - B2z;
Nx := Uy * Vz - Uz * Vy;
Ny := Uz * Vx - Ux * Vz;
Nz := Ux * Vy - Uy * Vx;
N2 := Nx * Nx + Ny * Ny + Nz * Nz;
IF NOT (N2 > 1.0E-24 * Geo.PassiveArm * Geo.PassiveArm * Geo.PassiveArm * Geo.PassiveArm) THEN
    Res.Error := KinSingular;   (* elbows collinear: a circle of solutions *)
    F_DeltaFk := Res;
    RETURN;
END_IF;
InvN2 := 1.0 / N2;

(* circumcentre of the elbow triangle (eq. 3-6 minus sphere 1) *)
Uu := Ux * Ux + Uy * Uy + Uz * Uz;
Vv := Vx * Vx + Vy * Vy + Vz * Vz;
Pu := -(Ux * Ex + Uy * Ey + Uz * Ez);
Pv := Vx * Ex + Vy * Ey + Vz * Ez;
Alpha := 0.5 * Vv * Pu * InvN2;
Beta := 0.5 * Uu * Pv * InvN2;
Ox := Alpha * Ux + Beta * Vx;
Oy := Alpha * Uy + Beta * Vy;
Oz := Alpha * Uz + Beta * Vz;

(* distance from the circumcentre along the normal (sphere 1, eq. 3-6) *)
H2 := Geo.PassiveArm * Geo.PassiveArm - (Ox * Ox + Oy * Oy + Oz * Oz);
IF NOT (H2 >= 0.0) THEN
    Res.Error := KinUnreachable;
    F_DeltaFk := Res;
    RETURN;
END_IF;
Gain := SQRT(H2 * InvN2);
IF Nz < 0.0 THEN
    Gain := -Gain;   (* the solution with the larger z *)
END_IF;

Res.Pos.X := B1x + Ox + Gain * Nx;
Res.Pos.Y := B1y + Oy + Gain * Ny;
Res.Pos.Z := B1z + Oz + Gain * Nz;
Res.Error := KinOk;
F_DeltaFk := Res;
END_FUNCTION
