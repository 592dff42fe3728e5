(* ===========================================================================
   DeltaTypes.st - data types of the Delta robot library (deltaplc st_lib).

   Conventions (thesis ch. 3, DIGEST sections 2-5):
   - Base frame o-xyz at the centre of the fixed platform, z pointing DOWN
     towards the moving platform; gravity is +g along z.
   - Arm i (1..3) lies in the vertical plane at azimuth Azimuth[i]
     (0, 120, 240 deg for the thesis robot).  Theta[i] (the actuated angle)
     is measured from the horizontal, radially outward, positive downward:
     the elbow is at height ActiveArm*SIN(Theta[i]).
   - Joint triples are T_Joint3 (index = arm number), Cartesian vectors are
     ST_Vec3, 3x3 matrices are ST_Mat3 with M[row, column].
   - Units: SI throughout (m, rad, s, kg, N*m, kg*m^2), LREAL everywhere.
   =========================================================================== *)

TYPE
    (* Error code of every kinematic / dynamic result *)
    E_KinError :
    (
        KinOk,           (* result is valid *)
        KinUnreachable,  (* pose outside the workspace: no real solution *)
        KinNotFinite,    (* an input is NaN, infinite or beyond the sanity bound *)
        KinSingular,     (* a matrix that must be inverted is (nearly) singular *)
        KinWrongAssemblyMode  (* IK: the point is reachable only in the other assembly
                              mode (platform above the plane of the elbows); F_DeltaFk
                              of the angles would give its mirror image *)
    );

    (* Joint-space triple, index = arm number 1..3 (rad, rad/s, N*m, ...) *)
    T_Joint3 : ARRAY[1..3] OF LREAL;

    (* Cartesian vector in the base frame (m, m/s, m/s^2, N, ...) *)
    ST_Vec3 :
    STRUCT
        X : LREAL;  (* x component *)
        Y : LREAL;  (* y component *)
        Z : LREAL;  (* z component (positive downward) *)
    END_STRUCT;

    (* 3x3 matrix, M[row, column] *)
    ST_Mat3 :
    STRUCT
        M : ARRAY[1..3, 1..3] OF LREAL;  (* elements, M[row, column] *)
    END_STRUCT;

    (* Result of a 3x3 inversion *)
    ST_Mat3InvResult :
    STRUCT
        Error : E_KinError;  (* KinOk or KinSingular *)
        Inv   : ST_Mat3;     (* inverse (zero when KinSingular) *)
        Det   : LREAL;       (* determinant of the input *)
    END_STRUCT;

    (* Result of a 3x3 linear solve *)
    ST_Vec3Result :
    STRUCT
        Error : E_KinError;  (* KinOk or KinSingular *)
        V     : ST_Vec3;     (* solution (zero when KinSingular) *)
    END_STRUCT;

    (* Geometry of the Delta robot (tables 3-1, 3-2, 5-1).
       Build it with F_DeltaGeometryMake so that CosAzimuth/SinAzimuth
       are consistent with Azimuth. *)
    ST_DeltaGeometry :
    STRUCT
        BaseRadius     : LREAL;     (* R, fixed platform radius, m *)
        ActiveArm      : LREAL;     (* a, active arm length, m *)
        PassiveArm     : LREAL;     (* b, passive arm length, m *)
        PlatformRadius : LREAL;     (* r, moving platform radius, m *)
        Azimuth        : T_Joint3;  (* phi_i, arm azimuths, rad *)
        CosAzimuth     : T_Joint3;  (* COS(phi_i), precomputed, - *)
        SinAzimuth     : T_Joint3;  (* SIN(phi_i), precomputed, - *)
    END_STRUCT;

    (* Mass, inertia and friction parameters (tables 3-1, 3-2, 5-1) *)
    ST_DeltaMass :
    STRUCT
        MotorInertia    : LREAL;  (* Im, motor rotor inertia at the MOTOR side, kg*m^2 *)
        GearRatio       : LREAL;  (* reducer ratio N (motor/joint), Im*N^2 at the joint, - *)
        ArmMass         : LREAL;  (* ma, active arm (uniform rod), kg *)
        ElbowMass       : LREAL;  (* me, elbow (point mass at distance a), kg *)
        RodMass         : LREAL;  (* mb, passive arm pair of ONE chain (uniform rods), kg *)
        PlatformMass    : LREAL;  (* mp, moving platform incl. payload, kg *)
        ViscousFriction : LREAL;  (* Kv, joint viscous friction, N*m/(rad/s) *)
        CoulombFriction : LREAL;  (* Fc, joint Coulomb friction, N*m *)
        FrictionEps     : LREAL;  (* eps of the smooth sign v/SQRT(v^2+eps^2), rad/s *)
        Gravity         : LREAL;  (* g, along +z, m/s^2 *)
    END_STRUCT;

    (* Inverse kinematics result *)
    ST_IkResult :
    STRUCT
        Error : E_KinError;  (* KinOk, KinUnreachable, KinNotFinite or KinWrongAssemblyMode *)
        Theta : T_Joint3;    (* actuated angles theta_1i, rad (zero on error) *)
    END_STRUCT;

    (* Passive joint angles of eq. 3-1 (theta_2i, theta_3i) *)
    ST_IkPassiveResult :
    STRUCT
        Error  : E_KinError;  (* KinOk, KinUnreachable or KinNotFinite *)
        Theta2 : T_Joint3;    (* theta_2i, rod angle relative to the arm in the arm plane, rad *)
        Theta3 : T_Joint3;    (* theta_3i, rod angle to the arm-plane normal (eq. 3-3), rad *)
    END_STRUCT;

    (* Forward kinematics result *)
    ST_FkResult :
    STRUCT
        Error : E_KinError;  (* KinOk, KinUnreachable, KinNotFinite or KinSingular *)
        Pos   : ST_Vec3;     (* platform centre in the base frame, m (zero on error) *)
    END_STRUCT;

    (* Jacobian and the kinematic quantities the dynamics reuse (eq. 3-15..3-20) *)
    ST_DeltaJacobian :
    STRUCT
        Error           : E_KinError;  (* KinOk, KinNotFinite or KinSingular (det Jx ~ 0) *)
        Theta           : T_Joint3;    (* joint angles the Jacobian was built at, rad *)
        Pos             : ST_Vec3;     (* platform position it was built at, m *)
        CosTheta        : T_Joint3;    (* COS(theta_1i), - *)
        SinTheta        : T_Joint3;    (* SIN(theta_1i), - *)
        ArmX            : T_Joint3;    (* C_xi of eq. 3-2 (radial coordinate minus R-r), m *)
        Jx              : ST_Mat3;     (* eq. 3-18/3-19, row i = (X - B_i)^T, m *)
        JxInv           : ST_Mat3;     (* inverse of Jx, 1/m *)
        DetJx           : LREAL;       (* det(Jx), m^3 *)
        Jq              : T_Joint3;    (* diagonal of Jq, eq. 3-16/3-17, m^2 *)
        J               : ST_Mat3;     (* J = Jx^-1 * Jq (eq. 3-20), Xdot = J*qdot, m/rad *)
        ParallelMeasure : LREAL;       (* ABS(det Jx)/b^3 in [0,1]; 0 = parallel singularity, - *)
        SerialMeasure   : LREAL;       (* MIN_i ABS(Jq_ii)/(a*b) in [0,1]; 0 = serial singularity, - *)
    END_STRUCT;

    (* Analytic time derivatives of the Jacobians (eq. 3-35) *)
    ST_DeltaJacobianDot :
    STRUCT
        Error : E_KinError;  (* copied from the Jacobian *)
        JxDot : ST_Mat3;     (* d/dt Jx, m/s *)
        JqDot : T_Joint3;    (* d/dt diag(Jq), m^2/s *)
        JDot  : ST_Mat3;     (* d/dt J = Jx^-1*(JqDot - JxDot*J), m/(rad*s) *)
    END_STRUCT;

    (* Inverse dynamics result.  Total = Inertial + Bias + Gravity + Friction.
       Joint-space functions: Inertial = Mass*Qdd, Mass = M(q) in kg*m^2.
       Task-space functions:  Inertial = Mass*Acc, Mass = Mx(X) in kg*m
       (so computed-torque control in task space is
        Total = Mass*(Acc_d + Kv*de + Kp*e) + Bias + Gravity + Friction). *)
    ST_DeltaDynResult :
    STRUCT
        Error    : E_KinError;  (* KinOk, KinUnreachable, KinNotFinite, KinSingular or (task space, from
                                   F_DeltaIk) KinWrongAssemblyMode *)
        Inertial : T_Joint3;    (* mass-matrix times acceleration, N*m *)
        Bias     : T_Joint3;    (* velocity-product terms, N*m *)
        Gravity  : T_Joint3;    (* gravity terms (torque needed to hold), N*m *)
        Friction : T_Joint3;    (* Kv*qd + Fc*sgn_eps(qd), N*m *)
        Total    : T_Joint3;    (* sum of the four parts, N*m *)
        Mass     : ST_Mat3;     (* M(q) (kg*m^2) or Mx(X) (kg*m), see above *)
        Theta    : T_Joint3;    (* joint angles, rad *)
        Qd       : T_Joint3;    (* joint velocities, rad/s *)
        Qdd      : T_Joint3;    (* joint accelerations, rad/s^2 *)
        Pos      : ST_Vec3;     (* platform position, m *)
        Vel      : ST_Vec3;     (* platform velocity, m/s *)
        Acc      : ST_Vec3;     (* platform acceleration, m/s^2 *)
    END_STRUCT;
END_TYPE
