(* ===========================================================================
   Sizes of the time-optimal planner's tables (literal array bounds: a library cannot declare
   global variables in portable ST, so the POUs that loop over the tables repeat them as local
   VAR CONSTANTs GC_PlanNodes = 32, GC_PlanSegSamples = 60, GC_PlanHalfSamples = 120).

   GC_PlanNodes: the path (P1 -> P2) is tabulated at GC_PlanNodes + 1
   equally spaced values of s (one inverse kinematics + Jacobian + dynamics
   call each, eq. 3-53..3-55); in between, every coefficient is interpolated
   by the cubic through the four nearest nodes.  The coefficients are smooth
   in s (the ellipse is analytic); with 32 intervals the interpolated
   coefficients are within ~2e-5 (relative) of the dynamics and the optimal T
   within ~2e-5 of a search on the exact dynamics (tests/planning measure it).
   GC_PlanSegSamples: samples per segment of the modified sine (four
   segments, 4*GC_PlanSegSamples + 1 = 241 samples per stroke), equally
   spaced in the phase of each quarter-wave, so the sampling error of a peak
   depends on neither a nor Af (for a pure sine (pi/(4*60))^2/2 ~ 9e-5); on the
   thesis paths the torque between the samples (10x finer) exceeds the sampled
   peak by at most ~4e-4, which the default ST_PlanLimits.Margin (1e-3) covers.
   =========================================================================== *)

(* ===========================================================================
   PlanTypes.st - data types of the pick-and-place motion planner
   (thesis sections 2.2, 3.4; DIGEST sections 7, 8).

   Conventions: the base frame and units of st_lib (z pointing DOWN, SI).
   A motion law is a normalised profile S(u) on unit distance and unit time
   (u = t/T, S(0) = 0, S(1) = 1); V, A, J are its first three derivatives
   with respect to u.  A path maps its parameter to a position; for the
   ellipse the parameter is s in [0, 1], for the rectangle the arc length
   in m.
   =========================================================================== *)

TYPE
    (* Error code of the planning POUs (ErrorID of the function blocks) *)
    E_PlanError :
    (
        PlanOk,          (* no error *)
        PlanBadInput,        (* NaN / out-of-range parameter, degenerate path *)
        PlanUnreachable, (* a point of the path is outside the workspace *)
        PlanSingular,    (* a point of the path is (nearly) singular *)
        PlanInfeasible,      (* a limit is violated at rest (gravity + Coulomb) *)
        PlanTableFull        (* a requested size exceeds the planner's arrays *)
    );

    (* 1-D motion laws of section 2.2 and eq. 3-44 *)
    E_MotionLaw :
    (
        LawTrapezoid,    (* 2nd order: triangular velocity, acceleration +-4 *)
        LawCubic,        (* 3rd order: jerk +32, -32, +32 over 1/4, 1/2, 1/4 *)
        LawSCurve,       (* 7 segments, CV = CA = 20 % (jerk 0.1, acc 0.2, cruise 0.2) *)
        LawModifiedSine  (* eq. 3-44..3-47 with jerk factor a and asymmetry Af *)
    );

    (* Pick-and-place paths *)
    E_PickPlacePath :
    (
        PathEllipse,     (* eq. 3-38..3-43 (with B = -delta, DIGEST section 7) *)
        PathRectangle    (* section 5.3: up, quarter arc, across, quarter arc, down *)
    );

    (* Which constraint of eq. 3-65 fixes the optimal T *)
    E_PlanBinding :
    (
        BindNone,        (* not computed yet *)
        BindTorqueMax,   (* tau <= tau_max *)
        BindTorqueMin,   (* tau >= -tau_max *)
        BindVelocity,    (* |qd| <= qd_max *)
        BindAcceleration (* |qdd| <= qdd_max *)
    );

    (* One point of a normalised motion law, derivatives with respect to u *)
    ST_ProfilePoint :
    STRUCT
        S : LREAL;  (* position, - *)
        V : LREAL;  (* dS/du, - *)
        A : LREAL;  (* d2S/du2, - *)
        J : LREAL;  (* d3S/du3 (0 inside the segments of the trapezoid), - *)
    END_STRUCT;

    (* A point of a path and its derivatives with respect to the path
       parameter (s for the ellipse, arc length for the rectangle), or with
       respect to time in ST_TrajPoint *)
    ST_PathPoint :
    STRUCT
        Pos : ST_Vec3;  (* position, m *)
        D1  : ST_Vec3;  (* dPos/dparameter, m (ellipse) or - (rectangle) *)
        D2  : ST_Vec3;  (* d2Pos/dparameter2, m (ellipse) or 1/m (rectangle) *)
    END_STRUCT;

    (* Elliptical pick-and-place path, eq. 3-38..3-43 *)
    ST_EllipsePath :
    STRUCT
        Error  : E_PlanError;  (* PlanOk or PlanBadInput *)
        Center : ST_Vec3;      (* P0 = (P1 + P2)/2, eq. 3-39, m *)
        CosPhi : LREAL;        (* COS(phi), phi of eq. 3-40, - *)
        SinPhi : LREAL;        (* SIN(phi), - *)
        HalfA  : LREAL;        (* A, eq. 3-41, m *)
        LiftB  : LREAL;        (* B = -delta (z down: the lift goes towards the base), m *)
        HalfC  : LREAL;        (* C, eq. 3-43, m *)
    END_STRUCT;

    (* Rectangle comparison path of section 5.3 (corner radius = height/2),
       parametrised by arc length *)
    ST_RectPath :
    STRUCT
        Error  : E_PlanError;         (* PlanOk or PlanBadInput *)
        Start  : ST_Vec3;             (* P1, m *)
        Dir    : ST_Vec3;             (* horizontal unit vector from P1 to P2, - *)
        Radius : LREAL;               (* corner radius r = height/2, m *)
        TopZ   : LREAL;               (* z of the horizontal leg, m *)
        Ends   : ARRAY[0..5] OF LREAL; (* arc length at the end of piece k (Ends[0] = 0), m *)
        Corner1 : ST_Vec3;            (* centre of the first arc, m *)
        Corner2 : ST_Vec3;            (* centre of the second arc, m *)
        Length : LREAL;               (* total arc length, m *)
    END_STRUCT;

    (* A sampled trajectory point (time derivatives) *)
    ST_TrajPoint :
    STRUCT
        Pos : ST_Vec3;  (* X, m *)
        Vel : ST_Vec3;  (* dX/dt, m/s *)
        Acc : ST_Vec3;  (* d2X/dt2, m/s^2 *)
        U   : LREAL;    (* normalised time t/T, - *)
    END_STRUCT;

    (* Limits of eq. 3-65 (symmetric: tau_min = -tau_max, ...) *)
    ST_PlanLimits :
    STRUCT
        TorqueMax : LREAL;  (* |tau| bound per joint, N*m *)
        VelMax    : LREAL;  (* |qd| bound per joint, rad/s *)
        AccMax    : LREAL;  (* |qdd| bound per joint, rad/s^2 *)
        Margin    : LREAL;  (* relative derating of the three bounds at the samples
                               (covers the peaks between samples), - *)
    END_STRUCT;
END_TYPE

TYPE
    (* Path coefficients of eq. 3-52..3-55 at one value of s (friction excluded):
       tau = Ms*sdd + Cs*sd^2 + Ns + Kv*Q1*sd + Fc*sgn(Q1*sd) *)
    ST_PlanPathCoef :
    STRUCT
        Error : E_PlanError;  (* PlanOk, PlanUnreachable, PlanSingular or PlanBadInput *)
        S     : LREAL;        (* path parameter, - *)
        Pos   : ST_Vec3;      (* platform position, m *)
        Q     : T_Joint3;     (* joint angles q(s), rad *)
        Q1    : T_Joint3;     (* q'(s), rad *)
        Q2    : T_Joint3;     (* q''(s), rad *)
        Ms    : T_Joint3;     (* M(q)*q' (eq. 3-53), N*m *)
        Cs    : T_Joint3;     (* M(q)*q'' + C(q, q')*q' (eq. 3-54), N*m *)
        Ns    : T_Joint3;     (* gravity part N(q) of eq. 3-55 (holding torque), N*m *)
    END_STRUCT;

    (* Cubics c0 + t*(c1 + t*(c2 + t*c3)) of the five path quantities of the
       three joints around one base node ([joint, power]) *)
    ST_PlanCoefRow :
    STRUCT
        Ms : ARRAY[1..3, 0..3] OF LREAL;  (* M(q)*q', N*m *)
        Cs : ARRAY[1..3, 0..3] OF LREAL;  (* M(q)*q'' + C*q', N*m *)
        Ns : ARRAY[1..3, 0..3] OF LREAL;  (* gravity, N*m *)
        Q1 : ARRAY[1..3, 0..3] OF LREAL;  (* q', rad *)
        Q2 : ARRAY[1..3, 0..3] OF LREAL;  (* q'', rad *)
    END_STRUCT;

    (* The path tabulated for the search: node values and, per base node b
       (1..GC_PlanNodes-2), the cubics through nodes b-1..b+2 in
       t = s*GC_PlanNodes - b.  Quantity index q of Val: 1..3 Ms, 4..6 Cs,
       7..9 Ns, 10..12 Q1, 13..15 Q2. *)
    ST_PlanPathTable :
    STRUCT
        Filled : INT;  (* nodes computed so far (0..GC_PlanNodes + 1) *)
        Val : ARRAY[0..32, 1..15] OF LREAL;   (* node values *)
        Row : ARRAY[0..32] OF ST_PlanCoefRow; (* cubics per base node *)
    END_STRUCT;

    (* One half of the modified sine for F = 1 (rising half; the falling half
       is its mirror): at sample k, u = F*UFrac, s = F*Sigma, sd = Vel,
       sdd = AccF/F (DIGEST section 7: the half scales with its duration F) *)
    ST_PlanProfileTable :
    STRUCT
        A     : LREAL;                                   (* jerk factor the table was built for, - *)
        UFrac : ARRAY[0..120] OF LREAL;   (* u/F, - *)
        Sigma : ARRAY[0..120] OF LREAL;   (* s/F, - *)
        Vel   : ARRAY[0..120] OF LREAL;   (* ds/du, - *)
        AccF  : ARRAY[0..120] OF LREAL;   (* F*d2s/du2, - *)
    END_STRUCT;

    (* Model and limits of one search (eq. 3-65) *)
    ST_PlanModel :
    STRUCT
        Viscous  : LREAL;  (* Kv, N*m*s/rad (0 without friction) *)
        Coulomb  : LREAL;  (* Fc, N*m (0 without friction) *)
        Eps      : LREAL;  (* smoothing of the Coulomb sign (F_SmoothSign), rad/s *)
        TauLim   : LREAL;  (* torque bound at the samples, derated by the margin, N*m *)
        VelLim   : LREAL;  (* joint-speed bound at the samples, rad/s *)
        AccLim   : LREAL;  (* joint-acceleration bound at the samples, rad/s^2 *)
    END_STRUCT;

    (* Running maxima of one half in F_PlanEvalAf *)
    ST_PlanHalfAcc :
    STRUCT
        TTau : LREAL;           (* largest torque bound on T so far, s *)
        VMax : LREAL;           (* largest |Q1*sd|, rad *)
        AMax : LREAL;           (* largest |Q1*sdd + Q2*sd^2|, rad *)
        BindT : E_PlanBinding;  (* torque bound that set TTau *)
        BindI : INT;            (* its joint, - *)
        BindK : INT;            (* its sample, - *)
        VelI : INT;             (* joint of VMax, - *)
        VelK : INT;             (* sample of VMax, - *)
        AccI : INT;             (* joint of AMax, - *)
        AccK : INT;             (* sample of AMax, - *)
        Infeasible : BOOL;      (* |gravity + Coulomb| >= bound at some sample *)
        Peak : T_Joint3;        (* max |tau| per joint at XPeak (when asked), N*m *)
    END_STRUCT;

    (* Result of one evaluation of a given Af: the smallest T of each half *)
    ST_PlanEval :
    STRUCT
        Feasible  : BOOL;          (* FALSE: gravity + Coulomb alone exceed the torque bound *)
        Af        : LREAL;         (* asymmetry evaluated, - *)
        TRise     : LREAL;         (* smallest T allowed by the rising half (u <= Af), s *)
        TFall     : LREAL;         (* smallest T allowed by the falling half (u >= Af), s *)
        T         : LREAL;         (* MAX(TRise, TFall), s *)
        Binding   : E_PlanBinding; (* constraint that sets T *)
        BindAxis  : INT;           (* its joint, 1..3 *)
        BindU     : LREAL;         (* its sample, u = t/T *)
        PeakTorque : T_Joint3;     (* max |tau| per joint at XPeak (0 when not asked), N*m *)
    END_STRUCT;
END_TYPE

(* Types of the spline time scaling (F_SplineProfile.st) *)
TYPE
    (* Which time scaling FB_PickPlaceTrajectory uses along its path *)
    E_TimeProfile :
    (
        ProfileLaw,     (* the motion law of input Law (default: the thesis's profiles) *)
        ProfileSpline   (* the B-spline time scaling of input Spline (issue 12) *)
    );

    (* A quintic B-spline time scaling, 32 coefficients on uniform knots *)
    ST_SplineProfile :
    STRUCT
        Coef : ARRAY[0..31] OF LREAL;  (* B-spline coefficients (values of s), - *)
    END_STRUCT;

    (* The six non-zero basis functions at one u and their first three
       derivatives: N_(Span-5+J)^(K)(u) = D[K, J] *)
    ST_SplineBasis :
    STRUCT
        Span : INT;                      (* knot span, 5..31 *)
        D    : ARRAY[0..3, 0..5] OF LREAL; (* basis values (K = 0) and derivatives (K = 1..3), - *)
    END_STRUCT;
END_TYPE

(* Types of the spline time scaling (F_PlanSpline.st) *)
TYPE
    (* The 26 free coefficients Coef[3..28] of a shape *)
    T_SplineFree : ARRAY[1..26] OF LREAL;

    (* Gauss-Newton matrix of the planner's p-norm (and its Cholesky factor) *)
    T_SplineHess : ARRAY[1..26, 1..26] OF LREAL;

    (* Gauss-Newton block of the six coefficients of one knot span *)
    T_SplineBlock : ARRAY[0..5, 0..5] OF LREAL;
    (* One knot span's basis as polynomials: the Taylor coefficients of basis J about the span's
       middle, N_J(u) = SUM(C[J, M]*h^M), h = u - middle (F_SplinePolyFill, F_SplineBasisPoly) *)
    ST_SplineSpanPoly :
    STRUCT
        C : ARRAY[0..5, 0..5] OF LREAL;  (* C[J, M]: basis J, power M, 27^M *)
    END_STRUCT;
    T_SplinePoly : ARRAY[5..31] OF ST_SplineSpanPoly;  (* per knot span *)

    (* the torque-rate roots per joint at the planner's samples, kept from one evaluation to the next *)
    T_SplineWarm : ARRAY[0..300] OF T_Joint3;

    (* Basis functions of the planner's samples u = K/300 (K = 0..300) *)
    ST_SplineBasisTable :
    STRUCT
        B : ARRAY[0..300] OF ST_SplineBasis;  (* basis at sample K *)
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
        PSum       : LREAL;     (* sum of (T_c/TRef)^P over the bounds c of the sample, - *)
        GS         : LREAL;     (* sum of (T_c/TRef)^(P-1)/TRef*dT_c/dS, 1/s * s = - *)
        G1         : LREAL;     (* the same for dT_c/dS', - *)
        G2         : LREAL;     (* the same for dT_c/dS'', - *)
        G3         : LREAL;     (* the same for dT_c/dS''', - *)
        NBound     : INT;       (* bounds in the sums (at most two per joint), - *)
        BW         : ARRAY[1..6] OF LREAL;          (* their Gauss-Newton weights r^(P-2)/TRef^2, 1/s^2 *)
        BA         : ARRAY[1..6, 0..3] OF LREAL;    (* their A = dT_c/d(S, S', S'', S'''), s *)
    END_STRUCT;

    (* Smooth and exact maximum of the required T over the samples *)
    ST_SplineObjective :
    STRUCT
        Smooth     : LREAL;  (* p-norm mean of the required T over the samples, s *)
        TMax       : LREAL;  (* largest required T, s *)
        Infeasible : BOOL;   (* gravity alone exceeds the torque bound somewhere *)
        Repeated   : BOOL;   (* the largest T stayed below TSkip: evaluated a second time with every bound solved *)
        RankOne    : LREAL;  (* weight C of the Gauss-Newton matrix's rank-one part: Hess - C*Grad*Grad', 1/s *)
    END_STRUCT;
END_TYPE
