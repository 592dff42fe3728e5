(* ===========================================================================
   DeltaParams.st - geometry constructor and the thesis's parameter sets
   (tables 3-1, 3-2, 5-1; DIGEST sections 1, 2).
   =========================================================================== *)

(* F_DeltaGeometryMake - builds an ST_DeltaGeometry and precomputes the
   cosines and sines of the arm azimuths used by every kinematic POU. *)
FUNCTION F_DeltaGeometryMake : ST_DeltaGeometry
VAR_INPUT
    BaseRadius     : LREAL;  (* R, fixed platform radius, m *)
    ActiveArm      : LREAL;  (* a, active arm length, m *)
    PassiveArm     : LREAL;  (* b, passive arm length, m *)
    PlatformRadius : LREAL;  (* r, moving platform radius, m *)
    Azimuth1       : LREAL;  (* phi_1, azimuth of arm 1, rad *)
    Azimuth2       : LREAL;  (* phi_2, azimuth of arm 2, rad *)
    Azimuth3       : LREAL;  (* phi_3, azimuth of arm 3, rad *)
END_VAR
VAR
    Res : ST_DeltaGeometry;
END_VAR
Res.BaseRadius := BaseRadius;
Res.ActiveArm := ActiveArm;
Res.PassiveArm := PassiveArm;
Res.PlatformRadius := PlatformRadius;
Res.Azimuth[1] := Azimuth1;
Res.Azimuth[2] := Azimuth2;
Res.Azimuth[3] := Azimuth3;
Res.CosAzimuth[1] := COS(Azimuth1);
Res.SinAzimuth[1] := SIN(Azimuth1);
Res.CosAzimuth[2] := COS(Azimuth2);
Res.SinAzimuth[2] := SIN(Azimuth2);
Res.CosAzimuth[3] := COS(Azimuth3);
Res.SinAzimuth[3] := SIN(Azimuth3);
F_DeltaGeometryMake := Res;
END_FUNCTION

(* F_DeltaGeometryThesis - the thesis robot (tables 3-1, 3-2, 5-1):
   R = 0.200 m, a = 0.347 m, b = 0.806 m, r = 0.050 m, arms at 0/120/240 deg,
   every length times LengthScale (1.0 = the thesis robot, exactly).
   The azimuth cosines/sines are exact constants (no trig at run time). *)
FUNCTION F_DeltaGeometryThesis : ST_DeltaGeometry
VAR_INPUT
    LengthScale : LREAL;  (* factor on every length, 1.0 for the thesis robot, - *)
END_VAR
VAR
    Res : ST_DeltaGeometry;
END_VAR
Res.BaseRadius := 0.200 * LengthScale;
Res.ActiveArm := 0.347 * LengthScale;
Res.PassiveArm := 0.806 * LengthScale;
Res.PlatformRadius := 0.050 * LengthScale;
Res.Azimuth[1] := 0.0;
Res.Azimuth[2] := 2.09439510239319549231;  (* 2*pi/3 *)
Res.Azimuth[3] := 4.18879020478639098462;  (* 4*pi/3 *)
Res.CosAzimuth[1] := 1.0;
Res.SinAzimuth[1] := 0.0;
Res.CosAzimuth[2] := -0.5;
Res.SinAzimuth[2] := 0.86602540378443864676;  (* SQRT(3)/2 *)
Res.CosAzimuth[3] := -0.5;
Res.SinAzimuth[3] := -0.86602540378443864676;
F_DeltaGeometryThesis := Res;
END_FUNCTION

(* F_DeltaMassRobot - the real robot (tables 3-2, 5-1): Sanyo R2AA08075F
   motors with 16:1 reducers, friction of table 3-2. *)
FUNCTION F_DeltaMassRobot : ST_DeltaMass
VAR_INPUT
    Gravity : LREAL;  (* local gravitational acceleration, m/s^2 (9.81 in the thesis) *)
END_VAR
VAR
    Res : ST_DeltaMass;
END_VAR
Res.MotorInertia := 2.0733E-4;
Res.GearRatio := 16.0;
Res.ArmMass := 0.80294;
Res.ElbowMass := 0.532165;
Res.RodMass := 0.42144;
Res.PlatformMass := 1.1766;
Res.ViscousFriction := 2.3;
Res.CoulombFriction := 1.3;
Res.FrictionEps := 0.01;
Res.Gravity := Gravity;
F_DeltaMassRobot := Res;
END_FUNCTION

(* F_DeltaMassSimController - the simulation study, parameters used by the
   controller (table 3-1, deliberately mismatched; no friction). *)
FUNCTION F_DeltaMassSimController : ST_DeltaMass
VAR_INPUT
    Gravity : LREAL;  (* local gravitational acceleration, m/s^2 (9.81 in the thesis) *)
END_VAR
VAR
    Res : ST_DeltaMass;
END_VAR
Res.MotorInertia := 1.8E-4;
Res.GearRatio := 16.0;
Res.ArmMass := 0.7;
Res.ElbowMass := 0.5;
Res.RodMass := 0.4;
Res.PlatformMass := 1.0;
Res.ViscousFriction := 0.0;
Res.CoulombFriction := 0.0;
Res.FrictionEps := 0.01;
Res.Gravity := Gravity;
F_DeltaMassSimController := Res;
END_FUNCTION

(* F_DeltaMassSimPlant - the simulation study, parameters of the simulated
   robot (table 3-1; no friction). *)
FUNCTION F_DeltaMassSimPlant : ST_DeltaMass
VAR_INPUT
    Gravity : LREAL;  (* local gravitational acceleration, m/s^2 (9.81 in the thesis) *)
END_VAR
VAR
    Res : ST_DeltaMass;
END_VAR
Res.MotorInertia := 2.0733E-4;
Res.GearRatio := 16.0;
Res.ArmMass := 0.80294;
Res.ElbowMass := 0.532165;
Res.RodMass := 0.42144;
Res.PlatformMass := 1.8310481;
Res.ViscousFriction := 0.0;
Res.CoulombFriction := 0.0;
Res.FrictionEps := 0.01;
Res.Gravity := Gravity;
F_DeltaMassSimPlant := Res;
END_FUNCTION
