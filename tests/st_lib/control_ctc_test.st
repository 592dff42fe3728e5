(* ===========================================================================
   control_ctc_test.st - unit tests of FB_ComputedTorque (st_lib/control).
   The reference for the torques is the ST dynamics model itself
   (F_DeltaDynTask / F_DeltaDynTaskKin, checked against an independent
   Lagrangian in dynamics_test.st); the closed loop against the independent
   C++ plant is in tests/control.
   =========================================================================== *)

SETUP
  VAR Geo : ST_DeltaGeometry; Ctl : ST_DeltaMass; X : ST_Vec3; Xd : ST_Vec3; Xdd : ST_Vec3;
      Q : T_Joint3; Qd : T_Joint3; Kin : ST_DeltaJacobian; Ik : ST_IkResult; Sol : ST_Vec3Result;
      Zero : LREAL; Nan : LREAL; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  Ctl := F_DeltaMassSimController(9.81);
  Nan := Zero / Zero;
  (* a state on a pick-and-place move: off-axis pose, moving and accelerating *)
  X := F_Vec3(0.08, -0.03, 0.74);
  Xd := F_Vec3(-1.2, 0.3, -0.25);
  Xdd := F_Vec3(-20.0, 10.0, 12.0);
  Ik := F_DeltaIk(Geo, X.X, X.Y, X.Z);
  Q := Ik.Theta;
  Kin := F_DeltaJacobian(Geo, Q, X);
  Sol := F_Mat3Solve(Kin.J, Xd, 1.0E-12);   (* qdot = J^-1 * Xdot *)
  Qd[1] := Sol.V.X; Qd[2] := Sol.V.Y; Qd[3] := Sol.V.Z;
END_SETUP

TEST 'with zero error the torque is the model inverse dynamics'
  VAR Ctc : FB_ComputedTorque; Model : ST_DeltaDynResult; I : INT; Robot : ST_DeltaMass; END_VAR
  ASSERT_TRUE(Ik.Error = KinOk AND Sol.Error = KinOk);
  Ctc(Enable := TRUE, Geo := Geo, Mass := Ctl, PosDes := X, VelDes := Xd, AccDes := Xdd, Q := Q, Qd := Qd);
  ASSERT_TRUE(Ctc.Valid AND Ctc.Busy);
  ASSERT_FALSE(Ctc.Error OR Ctc.Saturated);
  Model := F_DeltaDynTask(Geo, Ctl, X, Xd, Xdd);
  FOR I := 1 TO 3 DO
    ASSERT_NEAR(Ctc.Torque[I], Model.Total[I], 1.0E-9, 'tau = inverse dynamics at (Xd, Xd_dot, Xd_ddot)');
    ASSERT_NEAR(Ctc.TorqueFf[I], Model.Total[I], 1.0E-9, 'all feedforward');
    ASSERT_NEAR(Ctc.TorqueFb[I], 0.0, 1.0E-8, 'no feedback');
    ASSERT_GT(ABS(Model.Total[I] - Model.Gravity[I]), 1.0, 'the motion matters at this state');
  END_FOR;
  ASSERT_LT(Ctc.PosErrNorm, 1.0E-12);
  ASSERT_NEAR(Ctc.Vel.X, Xd.X, 1.0E-12, 'measured velocity J*qdot');
  ASSERT_NEAR(Ctc.Vel.Z, Xd.Z, 1.0E-12);
  (* the model used is the controller's: the plant set gives other torques *)
  Model := F_DeltaDynTask(Geo, F_DeltaMassSimPlant(9.81), X, Xd, Xdd);
  ASSERT_GT(ABS(Ctc.Torque[1] - Model.Total[1]), 0.1, 'not the plant model');
  (* with friction in the model (robot set) the friction part is included *)
  Robot := F_DeltaMassRobot(9.81);
  Ctc(Mass := Robot);
  Model := F_DeltaDynTask(Geo, Robot, X, Xd, Xdd);
  FOR I := 1 TO 3 DO
    ASSERT_NEAR(Ctc.Torque[I], Model.Total[I], 1.0E-9, 'robot set incl. friction');
  END_FOR;
END_TEST

TEST 'feedback term is Mx*(Kv*edot + Kp*e) (eq. 2-13)'
  VAR Ctc : FB_ComputedTorque; Model : ST_DeltaDynResult; Plain : ST_DeltaDynResult; I : INT; Xm : ST_Vec3;
      Qm : T_Joint3; Qdm : T_Joint3; KinM : ST_DeltaJacobian; Vm : ST_Vec3; Cmd : ST_Vec3; E : ST_Vec3;
      Ed : ST_Vec3; Fb : LREAL; END_VAR
  (* measured state 2 mm / 0.05 m/s away from the desired one *)
  Xm := F_Vec3(X.X + 0.002, X.Y - 0.001, X.Z + 0.0015);
  Ik := F_DeltaIk(Geo, Xm.X, Xm.Y, Xm.Z);
  Qm := Ik.Theta;
  Qdm[1] := Qd[1] + 0.05; Qdm[2] := Qd[2] - 0.03; Qdm[3] := Qd[3];
  Ctc(Enable := TRUE, Geo := Geo, Mass := Ctl, PosDes := X, VelDes := Xd, AccDes := Xdd, Q := Qm, Qd := Qdm);
  ASSERT_TRUE(Ctc.Valid);
  KinM := F_DeltaJacobian(Geo, Qm, Xm);
  Vm := F_Mat3MulJoint(KinM.J, Qdm);
  E := F_Vec3Sub(X, Xm);
  Ed := F_Vec3Sub(Xd, Vm);
  ASSERT_NEAR(Ctc.PosErr.X, E.X, 1.0E-12);
  ASSERT_NEAR(Ctc.PosErr.Z, E.Z, 1.0E-12);
  ASSERT_NEAR(Ctc.PosErrNorm, F_Vec3Norm(E), 1.0E-12);
  ASSERT_NEAR(Ctc.VelErr.Y, Ed.Y, 1.0E-10);
  Cmd := F_Vec3Add(Xdd, F_Vec3Add(F_Vec3Scale(Ed, 80.0), F_Vec3Scale(E, 8000.0)));
  Model := F_DeltaDynTaskKin(Geo, Ctl, KinM, Vm, Cmd);
  Plain := F_DeltaDynTaskKin(Geo, Ctl, KinM, Vm, Xdd);
  FOR I := 1 TO 3 DO
    ASSERT_NEAR(Ctc.Torque[I], Model.Total[I], 1.0E-9, 'tau at the commanded acceleration');
    Fb := Model.Total[I] - Plain.Total[I];
    ASSERT_NEAR(Ctc.TorqueFb[I], Fb, 1.0E-9, 'tau_fb = Mx*(Kv*edot + Kp*e)');
    ASSERT_NEAR(Ctc.TorqueFf[I], Plain.Total[I], 1.0E-9, 'tau_ff');
    ASSERT_GT(ABS(Fb), 0.1, 'the error is felt');
  END_FOR;
  (* gains: Kp = Kv = 0 leaves the feedforward only *)
  Ctc(Kp := 0.0, Kv := 0.0);
  FOR I := 1 TO 3 DO
    ASSERT_NEAR(Ctc.Torque[I], Plain.Total[I], 1.0E-9);
  END_FOR;
END_TEST

TEST 'torque saturation'
  VAR Ctc : FB_ComputedTorque; Model : ST_DeltaDynResult; I : INT; NSat : INT; END_VAR
  Xdd := F_Vec3(-400.0, 150.0, 250.0);
  Ctc(Enable := TRUE, Geo := Geo, Mass := Ctl, PosDes := X, VelDes := Xd, AccDes := Xdd, Q := Q, Qd := Qd);
  Model := F_DeltaDynTask(Geo, Ctl, X, Xd, Xdd);
  ASSERT_TRUE(Ctc.Valid, 'saturation is not an error');
  ASSERT_TRUE(Ctc.Saturated);
  FOR I := 1 TO 3 DO
    ASSERT_LE(ABS(Ctc.Torque[I]), 54.537);
    IF ABS(Model.Total[I]) > 54.537 THEN
      NSat := NSat + 1;
      ASSERT_NEAR(Ctc.Torque[I], 54.537 * Model.Total[I] / ABS(Model.Total[I]), 1.0E-12, 'clipped to the limit');
    ELSE
      ASSERT_NEAR(Ctc.Torque[I], Model.Total[I], 1.0E-9, 'unclipped joint unchanged');
    END_IF;
  END_FOR;
  ASSERT_GE(NSat, 1);
  Ctc(TorqueMax := 5.0, AccDes := F_Vec3(0.0, 0.0, 0.0), VelDes := F_Vec3(0.0, 0.0, 0.0));
  FOR I := 1 TO 3 DO
    ASSERT_LE(ABS(Ctc.Torque[I]), 5.0, 'a lower limit applies too');
  END_FOR;
END_TEST

TEST 'NaN in q: Error and a finite safe torque (gravity hold of the last valid cycle)'
  VAR Ctc : FB_ComputedTorque; Grav : ST_DeltaDynResult; I : INT; Bad : T_Joint3; Zero3 : ST_Vec3; END_VAR
  Ctc(Enable := TRUE, Geo := Geo, Mass := Ctl, PosDes := X, VelDes := Xd, AccDes := Xdd, Q := Q, Qd := Qd);
  ASSERT_TRUE(Ctc.Valid);
  Grav := F_DeltaDynTask(Geo, Ctl, X, Zero3, Zero3);
  Bad := Q;
  Bad[2] := Nan;
  Ctc(Q := Bad);
  ASSERT_TRUE(Ctc.Error);
  ASSERT_TRUE(Ctc.ErrorID = CtrlNotFiniteInput);
  ASSERT_FALSE(Ctc.Valid OR Ctc.Busy);
  FOR I := 1 TO 3 DO
    ASSERT_TRUE(Ctc.Torque[I] = Ctc.Torque[I], 'finite');
    ASSERT_NEAR(Ctc.Torque[I], Grav.Gravity[I], 1.0E-9, 'gravity compensation of the last valid pose');
    ASSERT_GT(ABS(Ctc.Torque[I]), 1.0);
  END_FOR;
  (* latched: a finite state again does not resume control *)
  Ctc(Q := Q);
  ASSERT_TRUE(Ctc.Error);
  ASSERT_NEAR(Ctc.Torque[1], Grav.Gravity[1], 1.0E-9);
  (* zero-torque stop on request *)
  Ctc(ZeroTorqueStop := TRUE);
  ASSERT_EQ(Ctc.Torque[1], 0.0);
  ASSERT_EQ(Ctc.Torque[3], 0.0);
  (* reset by Enable, then control again *)
  Ctc(Enable := FALSE);
  ASSERT_FALSE(Ctc.Error);
  ASSERT_EQ(Ctc.Torque[2], 0.0);
  Ctc(Enable := TRUE, ZeroTorqueStop := FALSE);
  ASSERT_TRUE(Ctc.Valid);
  (* NaN on the very first cycle: nothing to hold, zero torque *)
  Ctc(Enable := FALSE);
  Ctc(Enable := TRUE, Q := Bad);
  ASSERT_TRUE(Ctc.Error);
  FOR I := 1 TO 3 DO
    ASSERT_EQ(Ctc.Torque[I], 0.0);
  END_FOR;
  (* NaN in qdot and in the desired acceleration are caught as well *)
  Ctc(Enable := FALSE);
  Bad := Qd;
  Bad[3] := 1.0 / Zero;
  Ctc(Enable := TRUE, Q := Q, Qd := Bad);
  ASSERT_TRUE(Ctc.ErrorID = CtrlNotFiniteInput);
  Ctc(Enable := FALSE);
  Ctc(Enable := TRUE, Qd := Qd, AccDes := F_Vec3(0.0, Nan, 0.0));
  ASSERT_TRUE(Ctc.ErrorID = CtrlNotFiniteInput);
  ASSERT_TRUE(Ctc.Torque[2] = Ctc.Torque[2]);
END_TEST

TEST 'near-singular pose: refusal'
  VAR Ctc : FB_ComputedTorque; Qs : T_Joint3; Zero3 : ST_Vec3; I : INT; Fk : ST_FkResult; Hold : T_Joint3; END_VAR
  (* arms 97 deg below the horizontal: passive rods almost aligned with the arms *)
  Qs[1] := 1.3; Qs[2] := 1.3; Qs[3] := 1.3;
  Fk := F_DeltaFk(Geo, Qs);
  Ctc(Enable := TRUE, Geo := Geo, Mass := Ctl, PosDes := Fk.Pos, VelDes := Zero3, AccDes := Zero3,
      Q := Qs, Qd := Qd);
  ASSERT_TRUE(Ctc.Valid, 'measures 0.22 / 0.55: accepted');
  ASSERT_GT(Ctc.ParallelMeasure, 0.2);
  Hold := Ctc.Torque;
  Qs[1] := 1.7; Qs[2] := 1.7; Qs[3] := 1.7;
  Ctc(Q := Qs);
  ASSERT_TRUE(Ctc.Error);
  ASSERT_TRUE(Ctc.ErrorID = CtrlNearSingular);
  ASSERT_LT(Ctc.SerialMeasure, 0.01, 'serial measure near 0');
  FOR I := 1 TO 3 DO
    ASSERT_TRUE(Ctc.Torque[I] = Ctc.Torque[I]);
    ASSERT_LE(ABS(Ctc.Torque[I]), 54.537);
  END_FOR;
  (* each threshold on its own *)
  Ctc(Enable := FALSE);
  Ctc(Enable := TRUE, MinParallelMeasure := 0.0, MinSerialMeasure := 0.1);
  ASSERT_TRUE(Ctc.ErrorID = CtrlNearSingular, 'serial threshold');
  Qs[1] := 1.65; Qs[2] := 1.65; Qs[3] := 1.65;   (* parallel measure 0.059, serial 0.073 *)
  Ctc(Enable := FALSE);
  Ctc(Enable := TRUE, Q := Qs, MinParallelMeasure := 0.1, MinSerialMeasure := 0.0);
  ASSERT_TRUE(Ctc.ErrorID = CtrlNearSingular, 'parallel threshold');
  Ctc(Enable := FALSE);
  Ctc(Enable := TRUE, MinParallelMeasure := 0.05, MinSerialMeasure := 0.05);
  ASSERT_TRUE(Ctc.Valid, 'accepted with lower thresholds');
  (* an ordinary working pose is refused when the caller asks for more margin than it has *)
  Ctc(Enable := FALSE);
  Ctc(Enable := TRUE, Q := Q, MinParallelMeasure := 0.9, MinSerialMeasure := 0.0);
  ASSERT_TRUE(Ctc.ErrorID = CtrlNearSingular);
  (* joint angles with no forward-kinematics solution (short rods: the three spheres do not meet) *)
  Qs[1] := -1.0; Qs[2] := 1.0; Qs[3] := 1.0;
  Ctc(Enable := FALSE);
  Ctc(Enable := TRUE, Geo := F_DeltaGeometryMake(0.2, 0.347, 0.2, 0.05, 0.0, 2.0943951023931955, 4.1887902047863905),
      Q := Qs, MinParallelMeasure := 0.1, MinSerialMeasure := 0.1);
  ASSERT_TRUE(Ctc.Error);
  ASSERT_TRUE(Ctc.ErrorID = CtrlKinematicsFailed);
  ASSERT_EQ(Ctc.Torque[1], 0.0, 'nothing valid to hold');
END_TEST

TEST 'invalid parameters are refused'
  VAR Ctc : FB_ComputedTorque; Empty : ST_DeltaMass; END_VAR
  Ctc(Enable := TRUE, Geo := Geo, Mass := Empty, PosDes := X, VelDes := Xd, AccDes := Xdd, Q := Q, Qd := Qd);
  ASSERT_TRUE(Ctc.ErrorID = CtrlInvalidParameter, 'an unset mass set');
  ASSERT_EQ(Ctc.Torque[1], 0.0);
  Ctc(Enable := FALSE);
  Ctc(Enable := TRUE, Mass := Ctl, Kp := -1.0);
  ASSERT_TRUE(Ctc.ErrorID = CtrlInvalidParameter, 'negative gain');
  Ctc(Enable := FALSE);
  Ctc(Enable := TRUE, Kp := 8000.0, Kv := Nan);
  ASSERT_TRUE(Ctc.ErrorID = CtrlInvalidParameter, 'NaN gain');
  Ctc(Enable := FALSE);
  Ctc(Enable := TRUE, Kv := 80.0, TorqueMax := 0.0);
  ASSERT_TRUE(Ctc.ErrorID = CtrlInvalidParameter, 'zero torque limit');
  Ctc(Enable := FALSE);
  Ctc(Enable := TRUE, TorqueMax := 54.537);
  ASSERT_TRUE(Ctc.Valid);
  Ctc(Enable := FALSE);
  ASSERT_FALSE(Ctc.Valid OR Ctc.Error);
  ASSERT_EQ(Ctc.Torque[2], 0.0, 'disabled: zero torque');
END_TEST
