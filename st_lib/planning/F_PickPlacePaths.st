(* ===========================================================================
   F_PickPlacePaths.st - the two pick-and-place paths and their sampling
   in time (thesis eq. 3-38..3-43, section 5.3; DIGEST section 7).
   =========================================================================== *)

(* F_PlanVecFinite - TRUE when every component of V is finite and within 1.0E6 *)
FUNCTION F_PlanVecFinite : BOOL
VAR_INPUT
    V : ST_Vec3;  (* vector to check (any unit) *)
END_VAR
F_PlanVecFinite := F_IsFiniteBounded(V.X, 1.0E6) AND F_IsFiniteBounded(V.Y, 1.0E6)
                   AND F_IsFiniteBounded(V.Z, 1.0E6);
END_FUNCTION

(* F_EllipsePathMake - elliptical path from P1 to P2 with lift Height
   (eq. 3-39..3-43).  With z pointing down the lift goes towards the base:
   B = -Height (DIGEST section 7).  Departure and arrival are vertical.
   PlanBadInput (and a path at rest at the origin) for NaN / huge inputs, a
   negative height, or P1 = P2 with no lift. *)
FUNCTION F_EllipsePathMake : ST_EllipsePath
VAR_INPUT
    P1     : ST_Vec3;  (* pick point, m *)
    P2     : ST_Vec3;  (* place point, m *)
    Height : LREAL;    (* lift delta above the P1-P2 line, m *)
END_VAR
VAR
    Res : ST_EllipsePath;
    Dx, Dy : LREAL;  (* P1 - P2 in xy, m *)
END_VAR
IF NOT (F_PlanVecFinite(P1) AND F_PlanVecFinite(P2) AND F_IsFiniteBounded(Height, 1.0E6)
        AND (Height >= 0.0)) THEN
    Res.Error := PlanBadInput;
    F_EllipsePathMake := Res;
    RETURN;
END_IF;
Dx := P1.X - P2.X;
Dy := P1.Y - P2.Y;
IF (Dx = 0.0) AND (Dy = 0.0) AND (P1.Z = P2.Z) AND (Height = 0.0) THEN
    Res.Error := PlanBadInput;
    F_EllipsePathMake := Res;
    RETURN;
END_IF;
Res.Center := F_Vec3(0.5 * (P1.X + P2.X), 0.5 * (P1.Y + P2.Y), 0.5 * (P1.Z + P2.Z));  (* eq. 3-39 *)
Res.HalfA := 0.5 * SQRT(Dx * Dx + Dy * Dy);                                        (* eq. 3-41 *)
IF Res.HalfA > 0.0 THEN
    (* phi = atan2(Dy, Dx) (eq. 3-40): only its cosine and sine are needed *)
    Res.CosPhi := Dx / (2.0 * Res.HalfA);
    Res.SinPhi := Dy / (2.0 * Res.HalfA);
ELSE
    Res.CosPhi := 1.0;
    Res.SinPhi := 0.0;
END_IF;
Res.LiftB := -Height;                 (* eq. 3-42 with z down *)
Res.HalfC := 0.5 * (P1.Z - P2.Z);     (* eq. 3-43 *)
Res.Error := PlanOk;
F_EllipsePathMake := Res;
END_FUNCTION

(* F_EllipsePoint - point of the ellipse at s in [0, 1] and its first two
   derivatives with respect to s (eq. 3-38):
     P = P0 + Rz(phi)*[A*COS(pi*s), 0, C*COS(pi*s) + B*SIN(pi*s)] *)
FUNCTION F_EllipsePoint : ST_PathPoint
VAR_INPUT
    Path : ST_EllipsePath;  (* from F_EllipsePathMake *)
    S    : LREAL;           (* path parameter, - *)
END_VAR
VAR
    Res : ST_PathPoint;
    Cs, Sn : LREAL;   (* COS(pi*s), SIN(pi*s), - *)
    Vx, Vz : LREAL;   (* in-plane components, m *)
END_VAR
VAR CONSTANT
    Pi : LREAL := 3.14159265358979323846;
END_VAR
Cs := COS(Pi * S);
Sn := SIN(Pi * S);
Vx := Path.HalfA * Cs;
Vz := Path.HalfC * Cs + Path.LiftB * Sn;
Res.Pos.X := Path.Center.X + Path.CosPhi * Vx;
Res.Pos.Y := Path.Center.Y + Path.SinPhi * Vx;
Res.Pos.Z := Path.Center.Z + Vz;
Vx := -Pi * Path.HalfA * Sn;
Vz := Pi * (Path.LiftB * Cs - Path.HalfC * Sn);
Res.D1.X := Path.CosPhi * Vx;
Res.D1.Y := Path.SinPhi * Vx;
Res.D1.Z := Vz;
Vx := -Pi * Pi * Path.HalfA * Cs;
Vz := -Pi * Pi * (Path.HalfC * Cs + Path.LiftB * Sn);
Res.D2.X := Path.CosPhi * Vx;
Res.D2.Y := Path.SinPhi * Vx;
Res.D2.Z := Vz;
F_EllipsePoint := Res;
END_FUNCTION

(* F_RectPathMake - the comparison path of section 5.3: vertical up from P1
   to Height/2 below the top level, quarter arc of radius Height/2, straight
   across at the top level, quarter arc, vertical down to P2.  The top level
   is Height above the higher of P1, P2 (z down: TopZ = MIN(z1, z2) - Height).
   Arc length parametrisation; only C1 (the curvature jumps at the arcs).
   PlanBadInput for NaN / huge inputs, Height <= 0, or a horizontal distance
   shorter than Height (no room for the two arcs). *)
FUNCTION F_RectPathMake : ST_RectPath
VAR_INPUT
    P1     : ST_Vec3;  (* pick point, m *)
    P2     : ST_Vec3;  (* place point, m *)
    Height : LREAL;    (* lift of the horizontal leg above the higher end, m *)
END_VAR
VAR
    Res : ST_RectPath;
    Dx, Dy, Dist : LREAL;  (* horizontal displacement and its length, m *)
    R : LREAL;             (* corner radius, m *)
END_VAR
VAR CONSTANT
    Pi : LREAL := 3.14159265358979323846;
END_VAR
IF NOT (F_PlanVecFinite(P1) AND F_PlanVecFinite(P2) AND F_IsFiniteBounded(Height, 1.0E6)
        AND (Height > 0.0)) THEN
    Res.Error := PlanBadInput;
    F_RectPathMake := Res;
    RETURN;
END_IF;
Dx := P2.X - P1.X;
Dy := P2.Y - P1.Y;
Dist := SQRT(Dx * Dx + Dy * Dy);
IF NOT (Dist >= Height) THEN
    Res.Error := PlanBadInput;
    F_RectPathMake := Res;
    RETURN;
END_IF;
R := 0.5 * Height;
Res.Start := P1;
Res.Dir := F_Vec3(Dx / Dist, Dy / Dist, 0.0);
Res.Radius := R;
Res.TopZ := MIN(P1.Z, P2.Z) - Height;
Res.Ends[0] := 0.0;
Res.Ends[1] := (P1.Z - Res.TopZ) - R;            (* up leg *)
Res.Ends[2] := Res.Ends[1] + 0.5 * Pi * R;       (* first arc *)
Res.Ends[3] := Res.Ends[2] + Dist - 2.0 * R;     (* across *)
Res.Ends[4] := Res.Ends[3] + 0.5 * Pi * R;       (* second arc *)
Res.Ends[5] := Res.Ends[4] + (P2.Z - Res.TopZ) - R;  (* down leg *)
Res.Length := Res.Ends[5];
Res.Corner1 := F_Vec3(P1.X + R * Res.Dir.X, P1.Y + R * Res.Dir.Y, Res.TopZ + R);
Res.Corner2 := F_Vec3(P2.X - R * Res.Dir.X, P2.Y - R * Res.Dir.Y, Res.TopZ + R);
Res.Error := PlanOk;
F_RectPathMake := Res;
END_FUNCTION

(* F_RectPathPoint - point of the rectangle path at arc length L (clamped to
   [0, Length]) with the unit tangent (D1) and the curvature vector (D2),
   both with respect to arc length.  "Up" is -z. *)
FUNCTION F_RectPathPoint : ST_PathPoint
VAR_INPUT
    Path : ST_RectPath;  (* from F_RectPathMake *)
    L    : LREAL;        (* arc length from P1, m *)
END_VAR
VAR
    Res : ST_PathPoint;
    Lc  : LREAL;         (* clamped arc length, m *)
    W   : LREAL;         (* arc length inside the piece, m *)
    Beta, Cb, Sb : LREAL;  (* arc angle and its cosine, sine *)
    R   : LREAL;         (* corner radius, m *)
END_VAR
R := Path.Radius;
IF L > 0.0 THEN
    Lc := MIN(L, Path.Length);
ELSE
    Lc := 0.0;
END_IF;
IF Lc <= Path.Ends[1] THEN
    (* up: X = P1 + W*up *)
    W := Lc;
    Res.Pos := F_Vec3(Path.Start.X, Path.Start.Y, Path.Start.Z - W);
    Res.D1 := F_Vec3(0.0, 0.0, -1.0);
    Res.D2 := F_Vec3(0.0, 0.0, 0.0);
ELSIF Lc <= Path.Ends[2] THEN
    (* X = C1 - r*COS(b)*e + r*SIN(b)*up *)
    Beta := (Lc - Path.Ends[1]) / R;
    Cb := COS(Beta);
    Sb := SIN(Beta);
    Res.Pos := F_Vec3(Path.Corner1.X - R * Cb * Path.Dir.X, Path.Corner1.Y - R * Cb * Path.Dir.Y,
                      Path.Corner1.Z - R * Sb);
    Res.D1 := F_Vec3(Sb * Path.Dir.X, Sb * Path.Dir.Y, -Cb);
    Res.D2 := F_Vec3(Cb * Path.Dir.X / R, Cb * Path.Dir.Y / R, Sb / R);
ELSIF Lc <= Path.Ends[3] THEN
    W := Lc - Path.Ends[2];
    Res.Pos := F_Vec3(Path.Corner1.X + W * Path.Dir.X, Path.Corner1.Y + W * Path.Dir.Y, Path.TopZ);
    Res.D1 := Path.Dir;
    Res.D2 := F_Vec3(0.0, 0.0, 0.0);
ELSIF Lc <= Path.Ends[4] THEN
    (* X = C2 + r*SIN(b)*e + r*COS(b)*up *)
    Beta := (Lc - Path.Ends[3]) / R;
    Cb := COS(Beta);
    Sb := SIN(Beta);
    Res.Pos := F_Vec3(Path.Corner2.X + R * Sb * Path.Dir.X, Path.Corner2.Y + R * Sb * Path.Dir.Y,
                      Path.Corner2.Z - R * Cb);
    Res.D1 := F_Vec3(Cb * Path.Dir.X, Cb * Path.Dir.Y, Sb);
    Res.D2 := F_Vec3(-Sb * Path.Dir.X / R, -Sb * Path.Dir.Y / R, Cb / R);
ELSE
    (* down: X = E2 + W*(+z) *)
    W := Lc - Path.Ends[4];
    Res.Pos := F_Vec3(Path.Corner2.X + R * Path.Dir.X, Path.Corner2.Y + R * Path.Dir.Y,
                      Path.Corner2.Z + W);
    Res.D1 := F_Vec3(0.0, 0.0, 1.0);
    Res.D2 := F_Vec3(0.0, 0.0, 0.0);
END_IF;
F_RectPathPoint := Res;
END_FUNCTION

(* F_PlanChain - time derivatives of X = P(p(t)):  Xd = P'*pd,
   Xdd = P''*pd^2 + P'*pdd *)
FUNCTION F_PlanChain : ST_TrajPoint
VAR_INPUT
    Geom : ST_PathPoint;  (* P, P', P'' at the current parameter *)
    Pd   : LREAL;         (* d(parameter)/dt *)
    Pdd  : LREAL;         (* d2(parameter)/dt2 *)
END_VAR
VAR
    Res : ST_TrajPoint;
END_VAR
Res.Pos := Geom.Pos;
Res.Vel := F_Vec3(Geom.D1.X * Pd, Geom.D1.Y * Pd, Geom.D1.Z * Pd);
Res.Acc := F_Vec3(Geom.D2.X * Pd * Pd + Geom.D1.X * Pdd,
                  Geom.D2.Y * Pd * Pd + Geom.D1.Y * Pdd,
                  Geom.D2.Z * Pd * Pd + Geom.D1.Z * Pdd);
F_PlanChain := Res;
END_FUNCTION

(* F_EllipseAtTime - the ellipse timed by a motion law of duration T:
   s = S(t/T), sd = V/T, sdd = A/T^2 (eq. 3-47, 3-48) *)
FUNCTION F_EllipseAtTime : ST_TrajPoint
VAR_INPUT
    Path : ST_EllipsePath;  (* from F_EllipsePathMake *)
    Law  : E_MotionLaw;     (* motion law *)
    A    : LREAL;           (* jerk factor a (modified sine), - *)
    Af   : LREAL;           (* asymmetry factor Af (modified sine), - *)
    T    : LREAL;           (* duration, s (> 0) *)
    Tnow : LREAL;           (* time since P1, s *)
END_VAR
VAR
    Prof : ST_ProfilePoint;
    Res  : ST_TrajPoint;
END_VAR
Prof := F_MotionLaw(Law, Tnow / T, A, Af);
Res := F_PlanChain(F_EllipsePoint(Path, Prof.S), Prof.V / T, Prof.A / (T * T));
Res.U := F_PlanClampU(Tnow / T);
F_EllipseAtTime := Res;
END_FUNCTION

(* F_RectAtTime - the rectangle path timed by a motion law of duration T:
   arc length = Length*S(t/T) *)
FUNCTION F_RectAtTime : ST_TrajPoint
VAR_INPUT
    Path : ST_RectPath;   (* from F_RectPathMake *)
    Law  : E_MotionLaw;   (* motion law (section 5.3: LawSCurve) *)
    A    : LREAL;         (* jerk factor a (modified sine), - *)
    Af   : LREAL;         (* asymmetry factor Af (modified sine), - *)
    T    : LREAL;         (* duration, s (> 0) *)
    Tnow : LREAL;         (* time since P1, s *)
END_VAR
VAR
    Prof : ST_ProfilePoint;
    Res  : ST_TrajPoint;
END_VAR
Prof := F_MotionLaw(Law, Tnow / T, A, Af);
Res := F_PlanChain(F_RectPathPoint(Path, Path.Length * Prof.S),
                   Path.Length * Prof.V / T, Path.Length * Prof.A / (T * T));
Res.U := F_PlanClampU(Tnow / T);
F_RectAtTime := Res;
END_FUNCTION
