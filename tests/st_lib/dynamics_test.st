(* ===========================================================================
   dynamics_test.st - unit tests of st_lib/dynamics.
   Expected torques come from an independent Lagrangian derivation (sympy:
   energy of uniform thin rods + point masses in task coordinates,
   differentiated symbolically, mapped to joint torques), plus the friction
   law Kv*qd + Fc*qd/SQRT(qd^2 + 0.01^2) where the robot set is used.
   =========================================================================== *)

TEST 'inverse dynamics at rest is gravity only'
  VAR Geo : ST_DeltaGeometry; Zero3 : ST_Vec3; Dyn : ST_DeltaDynResult; Q0 : T_Joint3; I : INT; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  Zero3 := F_Vec3(0.0, 0.0, 0.0);
  Dyn := F_DeltaDynTask(Geo, F_DeltaMassRobot(9.81), F_Vec3(0.0, 0.0, 0.7), Zero3, Zero3);
  ASSERT_TRUE(Dyn.Error = KinOk);
  FOR I := 1 TO 3 DO
    ASSERT_NEAR(Dyn.Inertial[I], 0.0, 1.0E-15, 'no inertial part');
    ASSERT_NEAR(Dyn.Bias[I], 0.0, 1.0E-15, 'no bias part');
    ASSERT_NEAR(Dyn.Friction[I], 0.0, 1.0E-15, 'no friction at rest');
    ASSERT_NEAR(Dyn.Gravity[I], -6.133228055708047, 1.0E-10, 'robot, home');
    ASSERT_NEAR(Dyn.Total[I], Dyn.Gravity[I], 1.0E-15, 'total = gravity');
  END_FOR;
  Dyn := F_DeltaDynTask(Geo, F_DeltaMassRobot(9.81), F_Vec3(0.1, -0.05, 0.72), Zero3, Zero3);
  ASSERT_NEAR(Dyn.Total[1], -7.036103033996562, 1.0E-10);
  ASSERT_NEAR(Dyn.Total[2], -5.082378303728605, 1.0E-10);
  ASSERT_NEAR(Dyn.Total[3], -6.022823009684731, 1.0E-10);
  Dyn := F_DeltaDynTask(Geo, F_DeltaMassSimController(9.81), F_Vec3(0.1, -0.05, 0.72), Zero3, Zero3);
  ASSERT_NEAR(Dyn.Total[1], -6.352218113791921, 1.0E-10, 'controller set');
  ASSERT_NEAR(Dyn.Total[2], -4.612778525578492, 1.0E-10);
  ASSERT_NEAR(Dyn.Total[3], -5.451600745533496, 1.0E-10);
  Dyn := F_DeltaDynTask(Geo, F_DeltaMassSimPlant(9.81), F_Vec3(0.0, 0.0, 0.7), Zero3, Zero3);
  ASSERT_NEAR(Dyn.Total[1], -6.9650239718726565, 1.0E-10, 'plant set');
  (* the joint-space form at rest *)
  Q0[1] := 0.17741940890290753; Q0[2] := Q0[1]; Q0[3] := Q0[1];
  Dyn := F_DeltaDynJoint(Geo, F_DeltaMassSimPlant(9.81), Q0, Q0, Q0);
  Q0[1] := 0.0; Q0[2] := 0.0; Q0[3] := 0.0;
  Dyn := F_DeltaDynJoint(Geo, F_DeltaMassSimPlant(9.81), Dyn.Theta, Q0, Q0);
  ASSERT_TRUE(Dyn.Error = KinOk);
  ASSERT_NEAR(Dyn.Pos.Z, 0.7, 1.0E-12);
  ASSERT_NEAR(Dyn.Total[2], -6.965023971872659, 1.0E-10, 'plant set, joint form');
  ASSERT_NEAR(Dyn.Inertial[2], 0.0, 0.0);
  ASSERT_NEAR(Dyn.Bias[2], 0.0, 0.0);
END_TEST

TEST 'task-space dynamics match the independent Lagrangian'
  VAR Geo : ST_DeltaGeometry; Dyn : ST_DeltaDynResult; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  Dyn := F_DeltaDynTask(Geo, F_DeltaMassRobot(9.81), F_Vec3(0.1, -0.05, 0.72),
                        F_Vec3(0.8, -0.3, 0.4), F_Vec3(12.0, -5.0, 20.0));
  ASSERT_TRUE(Dyn.Error = KinOk);
  ASSERT_NEAR(Dyn.Total[1], -1.0087082249065, 1.0E-9, 'robot with friction');
  ASSERT_NEAR(Dyn.Total[2], 23.21383189594315, 1.0E-9);
  ASSERT_NEAR(Dyn.Total[3], 15.226745130476653, 1.0E-9);
  ASSERT_NEAR(Dyn.Total[1] - Dyn.Friction[1], 0.48641979062531815, 1.0E-9, 'robot without friction');
  ASSERT_NEAR(Dyn.Total[2] - Dyn.Friction[2], 16.3630053519568, 1.0E-9);
  ASSERT_NEAR(Dyn.Total[3] - Dyn.Friction[3], 10.192876007594146, 1.0E-9);
  ASSERT_NEAR(Dyn.Qd[1], -0.08841885003383157, 1.0E-12, 'qd = J^-1 Xd');
  ASSERT_NEAR(Dyn.Qd[2], 2.4134076971863103, 1.0E-12);
  ASSERT_NEAR(Dyn.Qd[3], 1.6234320804937434, 1.0E-12);
  Dyn := F_DeltaDynTask(Geo, F_DeltaMassSimPlant(9.81), F_Vec3(-0.15, 0.0, 0.75),
                        F_Vec3(-1.2, 0.0, -0.2), F_Vec3(-30.0, 0.0, 8.0));
  ASSERT_NEAR(Dyn.Total[1], 39.47018898301041, 1.0E-9, 'plant');
  ASSERT_NEAR(Dyn.Total[2], -12.847198435452622, 1.0E-9);
  ASSERT_NEAR(Dyn.Total[3], -12.847198435452636, 1.0E-9);
  Dyn := F_DeltaDynTask(Geo, F_DeltaMassSimController(9.81), F_Vec3(0.2, 0.2, 0.75),
                        F_Vec3(0.5, 0.5, 0.0), F_Vec3(-20.0, -20.0, -15.0));
  ASSERT_NEAR(Dyn.Total[1], -9.380217455160391, 1.0E-9, 'controller');
  ASSERT_NEAR(Dyn.Total[2], -15.271513609206629, 1.0E-9);
  ASSERT_NEAR(Dyn.Total[3], -33.46836595622594, 1.0E-9);
END_TEST

TEST 'joint-space dynamics match the independent Lagrangian'
  VAR Geo : ST_DeltaGeometry; Dyn : ST_DeltaDynResult; Q : T_Joint3; Qd : T_Joint3; Qdd : T_Joint3; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  Q[1] := 0.3;    Q[2] := 0.1;    Q[3] := -0.05;
  Qd[1] := 2.0;   Qd[2] := -3.0;  Qd[3] := 1.5;
  Qdd[1] := 40.0; Qdd[2] := -25.0; Qdd[3] := 60.0;
  Dyn := F_DeltaDynJoint(Geo, F_DeltaMassSimController(9.81), Q, Qd, Qdd);
  ASSERT_TRUE(Dyn.Error = KinOk);
  ASSERT_NEAR(Dyn.Total[1], 6.806583020577558, 1.0E-9, 'controller');
  ASSERT_NEAR(Dyn.Total[2], -18.5075256099691, 1.0E-9);
  ASSERT_NEAR(Dyn.Total[3], 10.984319840440346, 1.0E-9);
  ASSERT_NEAR(Dyn.Pos.X, -0.08920506621258519, 1.0E-12, 'derived X');
  ASSERT_NEAR(Dyn.Pos.Y, -0.040723037119594054, 1.0E-12);
  ASSERT_NEAR(Dyn.Pos.Z, 0.6702349961934208, 1.0E-12);
  ASSERT_NEAR(Dyn.Vel.X, -0.9287168987608008, 1.0E-11, 'derived Xd');
  ASSERT_NEAR(Dyn.Vel.Y, 1.2280310963998748, 1.0E-11);
  ASSERT_NEAR(Dyn.Vel.Z, 0.02362392962946072, 1.0E-11);
  ASSERT_NEAR(Dyn.Acc.X, -9.147302094148051, 1.0E-10, 'derived Xdd');
  ASSERT_NEAR(Dyn.Acc.Y, 22.145155248372593, 1.0E-10);
  ASSERT_NEAR(Dyn.Acc.Z, 6.400213546203815, 1.0E-10);
  Q[1] := 0.5;     Q[2] := 0.4;    Q[3] := 0.2;
  Qd[1] := -1.0;   Qd[2] := 0.5;   Qd[3] := 2.5;
  Qdd[1] := -80.0; Qdd[2] := 30.0; Qdd[3] := 10.0;
  Dyn := F_DeltaDynJoint(Geo, F_DeltaMassRobot(9.81), Q, Qd, Qdd);
  ASSERT_NEAR(Dyn.Total[1], -49.4290276870087, 1.0E-9, 'robot with friction');
  ASSERT_NEAR(Dyn.Total[2], 16.18602561111609, 1.0E-9);
  ASSERT_NEAR(Dyn.Total[3], 8.725340490334005, 1.0E-9);
END_TEST

TEST 'joint-space and task-space forms agree'
  VAR Geo : ST_DeltaGeometry; Mass : ST_DeltaMass; DynJ : ST_DeltaDynResult; DynT : ST_DeltaDynResult;
      Q : T_Joint3; Qd : T_Joint3; Qdd : T_Joint3; I : INT; L : INT; Mq : ST_Mat3; JInvAcc : T_Joint3;
      Ik : ST_IkResult; Kin : ST_DeltaJacobian; Sum : LREAL; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  FOR L := 1 TO 3 DO
    IF L = 1 THEN
      Mass := F_DeltaMassRobot(9.81);
      Q[1] := 0.3;   Q[2] := 0.1;   Q[3] := -0.05;
      Qd[1] := 2.0;  Qd[2] := -3.0; Qd[3] := 1.5;
      Qdd[1] := 40.0; Qdd[2] := -25.0; Qdd[3] := 60.0;
    ELSIF L = 2 THEN
      Mass := F_DeltaMassSimPlant(9.81);
      Q[1] := 0.6;   Q[2] := 0.2;   Q[3] := 0.45;
      Qd[1] := -6.0; Qd[2] := 4.0;  Qd[3] := -2.0;
      Qdd[1] := -300.0; Qdd[2] := 150.0; Qdd[3] := 500.0;
    ELSE
      Mass := F_DeltaMassSimController(9.81);
      Q[1] := -0.1;  Q[2] := 0.7;   Q[3] := 0.3;
      Qd[1] := 10.0; Qd[2] := -8.0; Qd[3] := 0.0;
      Qdd[1] := 0.0; Qdd[2] := 0.0; Qdd[3] := 0.0;
    END_IF;
    DynJ := F_DeltaDynJoint(Geo, Mass, Q, Qd, Qdd);
    ASSERT_TRUE(DynJ.Error = KinOk);
    DynT := F_DeltaDynTask(Geo, Mass, DynJ.Pos, DynJ.Vel, DynJ.Acc);
    ASSERT_TRUE(DynT.Error = KinOk);
    FOR I := 1 TO 3 DO
      ASSERT_NEAR(DynT.Theta[I], Q[I], 1.0E-12, 'theta');
      ASSERT_NEAR(DynT.Qd[I], Qd[I], 1.0E-10, 'qd');
      ASSERT_NEAR(DynT.Qdd[I], Qdd[I], 1.0E-8, 'qdd');
      ASSERT_NEAR(DynT.Total[I], DynJ.Total[I], 1.0E-9, 'total torque');
      ASSERT_NEAR(DynT.Gravity[I], DynJ.Gravity[I], 1.0E-12, 'gravity');
      ASSERT_NEAR(DynT.Friction[I], DynJ.Friction[I], 1.0E-9, 'friction');
      ASSERT_NEAR(DynT.Inertial[I] + DynT.Bias[I], DynJ.Inertial[I] + DynJ.Bias[I], 1.0E-9, 'inertial + bias');
    END_FOR;
  END_FOR;
  (* Mx = M(q)*J^-1: check Mx*Xdd = M(q)*(J^-1*Xdd) on the last case *)
  Mq := DynJ.Mass;
  Ik := F_DeltaIkVec(Geo, DynJ.Pos);
  Kin := F_DeltaJacobian(Geo, Ik.Theta, DynJ.Pos);
  DynT := F_DeltaDynTaskKin(Geo, Mass, Kin, DynJ.Vel, F_Vec3(3.0, -2.0, 5.0));
  FOR I := 1 TO 3 DO
    JInvAcc[I] := (Kin.Jx.M[I, 1] * 3.0 - Kin.Jx.M[I, 2] * 2.0 + Kin.Jx.M[I, 3] * 5.0) / Kin.Jq[I];
  END_FOR;
  FOR I := 1 TO 3 DO
    Sum := Mq.M[I, 1] * JInvAcc[1] + Mq.M[I, 2] * JInvAcc[2] + Mq.M[I, 3] * JInvAcc[3];
    ASSERT_NEAR(DynT.Inertial[I], Sum, 1.0E-10, 'Mx = M J^-1');
  END_FOR;
END_TEST

TEST 'joint-space mass matrix is symmetric positive definite and matches the parts'
  VAR Geo : ST_DeltaGeometry; Mass : ST_DeltaMass; Dyn : ST_DeltaDynResult; Q : T_Joint3;
      Qd : T_Joint3; Qdd : T_Joint3; Iat : LREAL; D2 : LREAL; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  Mass := F_DeltaMassRobot(9.81);
  Q[1] := 0.2;  Q[2] := 0.5;  Q[3] := 0.1;
  Qd[1] := 0.0; Qd[2] := 0.0; Qd[3] := 0.0;
  Qdd[1] := 1.0; Qdd[2] := 0.0; Qdd[3] := 0.0;
  Dyn := F_DeltaDynJoint(Geo, Mass, Q, Qd, Qdd);
  ASSERT_NEAR(Dyn.Mass.M[1, 2], Dyn.Mass.M[2, 1], 1.0E-15);
  ASSERT_NEAR(Dyn.Mass.M[1, 3], Dyn.Mass.M[3, 1], 1.0E-15);
  ASSERT_NEAR(Dyn.Mass.M[2, 3], Dyn.Mass.M[3, 2], 1.0E-15);
  ASSERT_NEAR(Dyn.Inertial[1], Dyn.Mass.M[1, 1], 1.0E-15, 'unit qdd picks column 1');
  ASSERT_NEAR(Dyn.Inertial[3], Dyn.Mass.M[3, 1], 1.0E-15);
  (* reflected motor inertia Im*N^2 = 0.05307648 kg*m^2 dominates the diagonal *)
  Iat := 2.0733E-4 * 256.0 + 0.347 * 0.347 * (0.80294 / 3.0 + 0.532165 + 0.42144 / 3.0);
  ASSERT_GT(Dyn.Mass.M[1, 1], Iat, 'platform adds to the diagonal');
  ASSERT_GT(Dyn.Mass.M[1, 1], 0.0);
  D2 := Dyn.Mass.M[1, 1] * Dyn.Mass.M[2, 2] - Dyn.Mass.M[1, 2] * Dyn.Mass.M[2, 1];
  ASSERT_GT(D2, 0.0, 'leading minor 2');
  ASSERT_GT(F_Mat3Det(Dyn.Mass), 0.0, 'leading minor 3');
END_TEST

TEST 'simplified model differs from the full one by a small amount'
  VAR Geo : ST_DeltaGeometry; Mass : ST_DeltaMass; DynF : ST_DeltaDynResult; DynS : ST_DeltaDynResult;
      DynST : ST_DeltaDynResult; Q : T_Joint3; Qd : T_Joint3; Qdd : T_Joint3; I : INT;
      MaxDiff : LREAL; MaxTau : LREAL; Zero3 : ST_Vec3; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  Mass := F_DeltaMassRobot(9.81);
  Q[1] := 0.3;   Q[2] := 0.1;   Q[3] := -0.05;
  Qd[1] := 4.0;  Qd[2] := -6.0; Qd[3] := 3.0;
  Qdd[1] := 200.0; Qdd[2] := -150.0; Qdd[3] := 250.0;
  DynF := F_DeltaDynJoint(Geo, Mass, Q, Qd, Qdd);
  DynS := F_DeltaDynSimpJoint(Geo, Mass, Q, Qd, Qdd);
  ASSERT_TRUE(DynS.Error = KinOk);
  MaxDiff := 0.0;
  MaxTau := 0.0;
  FOR I := 1 TO 3 DO
    MaxDiff := MAX(MaxDiff, ABS(DynS.Total[I] - DynF.Total[I]));
    MaxTau := MAX(MaxTau, ABS(DynF.Total[I]));
    ASSERT_NEAR(DynS.Friction[I], DynF.Friction[I], 0.0, 'same friction');
  END_FOR;
  ASSERT_GT(MaxDiff, 1.0E-3 * MaxTau, 'the models differ');
  ASSERT_LT(MaxDiff, 0.1 * MaxTau, 'by less than 10 % of peak torque');
  (* simplified: joint and task forms agree too *)
  DynST := F_DeltaDynSimpTask(Geo, Mass, DynS.Pos, DynS.Vel, DynS.Acc);
  ASSERT_TRUE(DynST.Error = KinOk);
  FOR I := 1 TO 3 DO
    ASSERT_NEAR(DynST.Total[I], DynS.Total[I], 1.0E-9, 'simplified joint vs task');
  END_FOR;
  (* gravity of the simplified model at home: a*(ma/2+me+2mb/3)*g*cos(t) + (mp+mb)*g*J[3,i] *)
  Zero3 := F_Vec3(0.0, 0.0, 0.0);
  DynST := F_DeltaDynSimpTask(Geo, Mass, F_Vec3(0.0, 0.0, 0.7), Zero3, Zero3);
  DynF := F_DeltaDynTask(Geo, Mass, F_Vec3(0.0, 0.0, 0.7), Zero3, Zero3);
  ASSERT_LT(ABS(DynST.Total[1] - DynF.Total[1]), 0.05 * ABS(DynF.Total[1]), 'gravity close');
  ASSERT_GT(ABS(DynST.Total[1] - DynF.Total[1]), 1.0E-6, 'gravity not identical');
END_TEST

TEST 'joint friction law'
  VAR Mass : ST_DeltaMass; END_VAR
  Mass := F_DeltaMassRobot(9.81);
  ASSERT_NEAR(F_DeltaJointFriction(Mass, 0.0), 0.0, 0.0);
  ASSERT_NEAR(F_DeltaJointFriction(Mass, 2.0), 2.3 * 2.0 + 1.3 * 2.0 / SQRT(LREAL#4.0001), 1.0E-14);
  ASSERT_NEAR(F_DeltaJointFriction(Mass, -2.0), -(2.3 * 2.0 + 1.3 * 2.0 / SQRT(LREAL#4.0001)), 1.0E-14);
  ASSERT_NEAR(F_DeltaJointFriction(Mass, 0.01), 0.023 + 1.3 * 0.70710678118654752, 1.0E-14);
  Mass := F_DeltaMassSimPlant(9.81);
  ASSERT_NEAR(F_DeltaJointFriction(Mass, 5.0), 0.0, 0.0, 'no friction in the sim sets');
END_TEST

TEST 'dynamics report errors instead of NaN'
  VAR Geo : ST_DeltaGeometry; Mass : ST_DeltaMass; Dyn : ST_DeltaDynResult; Q : T_Joint3; Qd : T_Joint3;
      Zero : LREAL; NanV : LREAL; Zero3 : ST_Vec3; Zm : LREAL; Ik : ST_IkResult; Kin : ST_DeltaJacobian; END_VAR
  Geo := F_DeltaGeometryThesis(1.0);
  Mass := F_DeltaMassRobot(9.81);
  Zero := 0.0;
  NanV := Zero / Zero;
  Zero3 := F_Vec3(0.0, 0.0, 0.0);
  Dyn := F_DeltaDynTask(Geo, Mass, F_Vec3(0.0, 0.0, 1.5), Zero3, Zero3);
  ASSERT_TRUE(Dyn.Error = KinUnreachable, 'unreachable pose');
  Dyn := F_DeltaDynTask(Geo, Mass, F_Vec3(NanV, 0.0, 0.7), Zero3, Zero3);
  ASSERT_TRUE(Dyn.Error = KinNotFinite, 'NaN pose');
  Dyn := F_DeltaDynTask(Geo, Mass, F_Vec3(0.0, 0.0, 0.7), F_Vec3(0.0, NanV, 0.0), Zero3);
  ASSERT_TRUE(Dyn.Error = KinNotFinite, 'NaN velocity');
  Dyn := F_DeltaDynTask(Geo, Mass, F_Vec3(0.0, 0.0, 0.7), Zero3, F_Vec3(0.0, 0.0, 1.0 / Zero));
  ASSERT_TRUE(Dyn.Error = KinNotFinite, 'inf acceleration');
  ASSERT_NEAR(Dyn.Total[1], 0.0, 0.0, 'zero torque on error');
  Q[1] := 0.1; Q[2] := 0.1; Q[3] := 0.1;
  Qd[1] := 0.0; Qd[2] := NanV; Qd[3] := 0.0;
  Dyn := F_DeltaDynJoint(Geo, Mass, Q, Qd, Q);
  ASSERT_TRUE(Dyn.Error = KinNotFinite, 'NaN joint velocity');
  Dyn := F_DeltaDynSimpJoint(Geo, Mass, Q, Qd, Q);
  ASSERT_TRUE(Dyn.Error = KinNotFinite, 'NaN joint velocity, simplified');
  Q[2] := NanV;
  Dyn := F_DeltaDynJoint(Geo, Mass, Q, Q, Q);
  ASSERT_TRUE(Dyn.Error = KinNotFinite, 'NaN joint angle');
  (* task space exactly at the serial singularity: arms and rods aligned *)
  Zm := SQRT(LREAL#1.153 * LREAL#1.153 - LREAL#0.15 * LREAL#0.15);
  Ik := F_DeltaIk(Geo, 0.0, 0.0, Zm);
  Kin := F_DeltaJacobian(Geo, Ik.Theta, F_Vec3(0.0, 0.0, Zm));
  IF Ik.Error = KinOk AND Kin.SerialMeasure <= 1.0E-12 THEN
    Dyn := F_DeltaDynTaskKin(Geo, Mass, Kin, Zero3, Zero3);
    ASSERT_TRUE(Dyn.Error = KinSingular, 'serial singularity');
  END_IF;
  Kin.Error := KinSingular;
  Dyn := F_DeltaDynJointKin(Geo, Mass, Kin, Q, Q);
  ASSERT_TRUE(Dyn.Error = KinSingular, 'Jacobian error passed through');
END_TEST
