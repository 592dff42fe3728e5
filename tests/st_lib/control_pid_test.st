(* ===========================================================================
   control_pid_test.st - unit tests of FB_Pid, FB_JointCascade and
   FB_DeltaCascade3 (st_lib/control).
   Expected values are written from the equations of the thesis (eq. 2-7,
   2-9) and of the filter / anti-windup laws documented in FB_Pid, computed
   here independently of the block's own state.
   =========================================================================== *)

TEST 'positional and incremental forms agree on the same input sequence'
  VAR Pos : FB_Pid; Inc : FB_Pid; K : INT; T : LREAL; Sp : LREAL; Y : LREAL; Ff : LREAL;
      MaxDiff : LREAL; MaxOut : LREAL; MinOut : LREAL; END_VAR
  MaxOut := -1.0E9;
  MinOut := 1.0E9;
  FOR K := 0 TO 1500 DO
    T := INT_TO_LREAL(K) * 0.001;
    IF K < 300 THEN Sp := 0.0; ELSIF K < 900 THEN Sp := 1.0; ELSE Sp := -0.5; END_IF;
    Y := 0.4 * SIN(7.0 * T) + 0.05 * COS(53.0 * T);
    Ff := 0.3 * SIN(3.0 * T);
    Pos(Enable := TRUE, Setpoint := Sp, Actual := Y, Feedforward := Ff, Kp := 2.0, Ki := 15.0, Kd := 0.05,
        DerivFilterTime := 0.004, TrackingTime := 0.0, CycleTime := 0.001, OutMin := -100.0, OutMax := 100.0,
        Form := PidPositional, TrackValue := 1.25);
    Inc(Enable := TRUE, Setpoint := Sp, Actual := Y, Feedforward := Ff, Kp := 2.0, Ki := 15.0, Kd := 0.05,
        DerivFilterTime := 0.004, TrackingTime := 0.0, CycleTime := 0.001, OutMin := -100.0, OutMax := 100.0,
        Form := PidIncremental, TrackValue := 1.25);
    ASSERT_TRUE(Pos.Valid AND Inc.Valid);
    ASSERT_FALSE(Pos.Saturated OR Inc.Saturated, 'the limits are not reached');
    MaxDiff := MAX(MaxDiff, ABS(Pos.Output - Inc.Output));
    MaxOut := MAX(MaxOut, Pos.Output);
    MinOut := MIN(MinOut, Pos.Output);
    ASSERT_NEAR(Pos.DTerm, Inc.DTerm, 1.0E-9, 'same filtered derivative');
  END_FOR;
  ASSERT_LT(MaxDiff, 1.0E-9, 'forms agree');
  ASSERT_GT(MaxOut - MinOut, 1.0, 'the sequence exercises the controller');
END_TEST

TEST 'positional form is eq. 2-7 and incremental form is eq. 2-9 (Tf = 0, constant setpoint)'
  VAR Pos : FB_Pid; Inc : FB_Pid; K : INT; Y : LREAL; E : LREAL; E0 : LREAL; E1 : LREAL; E2 : LREAL;
      SumE : LREAL; Expected : LREAL; PrevInc : LREAL; Kp : LREAL; Ki : LREAL; Kd : LREAL; Ts : LREAL; END_VAR
  Kp := 3.0; Ki := 40.0; Kd := 0.02; Ts := 0.002;
  FOR K := 0 TO 200 DO
    Y := 0.3 * SIN(INT_TO_LREAL(K) * 0.05) + 0.001 * INT_TO_LREAL(K);
    E := 0.5 - Y;
    Pos(Enable := TRUE, Setpoint := 0.5, Actual := Y, Kp := Kp, Ki := Ki, Kd := Kd, CycleTime := Ts,
        OutMin := -1.0E3, OutMax := 1.0E3, Form := PidPositional);
    Inc(Enable := TRUE, Setpoint := 0.5, Actual := Y, Kp := Kp, Ki := Ki, Kd := Kd, CycleTime := Ts,
        OutMin := -1.0E3, OutMax := 1.0E3, Form := PidIncremental);
    IF K = 0 THEN
      E0 := E;
      ASSERT_NEAR(Pos.Output, 0.0, 1.0E-15, 'bumpless start at TrackValue = 0');
    ELSE
      SumE := SumE + E;
      (* eq. 2-7 with Ki_d = Ki*T, Kd_d = Kd/T, the bumpless start absorbing Kp*e_0 *)
      Expected := Kp * (E - E0) + Ki * Ts * SumE + Kd / Ts * (E - E1);
      ASSERT_NEAR(Pos.Output, Expected, 1.0E-10, 'eq. 2-7');
    END_IF;
    IF K >= 2 THEN
      (* eq. 2-9 *)
      Expected := Kp * (E - E1) + Ki * Ts * E + Kd / Ts * (E - 2.0 * E1 + E2);
      ASSERT_NEAR(Inc.Output - PrevInc, Expected, 1.0E-10, 'eq. 2-9');
    END_IF;
    PrevInc := Inc.Output;
    E2 := E1;
    E1 := E;
  END_FOR;
END_TEST

TEST 'output limit in both forms'
  VAR Pos : FB_Pid; Inc : FB_Pid; K : INT; END_VAR
  (* bumpless start at 0, then the integral (Ki*T*e = 0.5 per cycle) drives into the limit *)
  FOR K := 1 TO 40 DO
    Pos(Enable := TRUE, Setpoint := 10.0, Actual := 0.0, Kp := 5.0, Ki := 50.0, OutMin := -8.0, OutMax := 12.0);
    Inc(Enable := TRUE, Setpoint := 10.0, Actual := 0.0, Kp := 5.0, Ki := 50.0, OutMin := -8.0, OutMax := 12.0,
        Form := PidIncremental);
  END_FOR;
  ASSERT_EQ(Pos.Output, 12.0, 'upper limit');
  ASSERT_TRUE(Pos.Saturated);
  ASSERT_EQ(Inc.Output, 12.0, 'upper limit, incremental');
  ASSERT_TRUE(Inc.Saturated);
  FOR K := 1 TO 40 DO
    Pos(Setpoint := -10.0);
    Inc(Setpoint := -10.0);
  END_FOR;
  ASSERT_EQ(Pos.Output, -8.0, 'lower limit');
  ASSERT_EQ(Inc.Output, -8.0, 'lower limit, incremental');
  ASSERT_TRUE(Pos.Valid AND Inc.Valid AND Pos.Saturated AND Inc.Saturated);
  (* the frozen integrator holds about 12 - Kp*10 = -38: an error of 8 brings the output inside *)
  Pos(Setpoint := 8.0);
  ASSERT_FALSE(Pos.Saturated, 'back inside');
  ASSERT_LT(Pos.Output, 12.0);
  ASSERT_GT(Pos.Output, -8.0);
END_TEST

TEST 'anti-windup: the integrator stops while saturated (conditional integration)'
  VAR PidFb : FB_Pid; Naive : LREAL; K : INT; ISat : LREAL; LeftAfter : INT; END_VAR
  (* 2 s of a large error: a plain integrator would reach Ki*2*1 = 40 *)
  LeftAfter := -1;
  FOR K := 0 TO 2000 DO
    PidFb(Enable := TRUE, Setpoint := 1.0, Actual := 0.0, Kp := 2.0, Ki := 20.0, CycleTime := 0.001,
        OutMin := -5.0, OutMax := 5.0, TrackingTime := 0.0);
    IF K = 1000 THEN ISat := PidFb.ITerm; END_IF;  (* saturated from K = 250 on *)
  END_FOR;
  Naive := 20.0 * 2.0 * 1.0;
  ASSERT_TRUE(PidFb.Saturated);
  ASSERT_EQ(PidFb.ITerm, ISat, 'integrator frozen while the error drives into the limit');
  ASSERT_LT(PidFb.ITerm, 5.0, 'far below the naive integral');
  ASSERT_GT(Naive, 30.0);
  (* small reversal: the output leaves the limit at once *)
  FOR K := 1 TO 20 DO
    PidFb(Setpoint := -0.05);
    IF (LeftAfter < 0) AND (PidFb.Output < 5.0) THEN LeftAfter := K; END_IF;
  END_FOR;
  ASSERT_EQ(LeftAfter, 1, 'no windup delay');
  ASSERT_FALSE(PidFb.Saturated);
END_TEST

TEST 'anti-windup: back-calculation settles at the documented equilibrium'
  VAR PidFb : FB_Pid; K : INT; Kp : LREAL; Ki : LREAL; Tt : LREAL; E : LREAL; Unlim : LREAL; LeftAfter : INT; END_VAR
  Kp := 2.0; Ki := 20.0; Tt := 0.05; E := 1.0;
  LeftAfter := -1;
  FOR K := 0 TO 3000 DO
    PidFb(Enable := TRUE, Setpoint := E, Actual := 0.0, Kp := Kp, Ki := Ki, CycleTime := 0.001,
        OutMin := -5.0, OutMax := 5.0, TrackingTime := Tt);
  END_FOR;
  ASSERT_TRUE(PidFb.Saturated);
  (* steady state of I_k = I_(k-1) + Ki*T*e + (T/Tt)*(limit - (P + I_(k-1) + Ki*T*e)):
     P + I_(k-1) + Ki*T*e = limit + Ki*Tt*e, i.e. P + I = limit + Ki*e*(Tt - T) *)
  Unlim := PidFb.PTerm + PidFb.ITerm + PidFb.DTerm;
  ASSERT_NEAR(Unlim, 5.0 + Ki * E * (Tt - 0.001), 1.0E-9, 'back-calculation equilibrium');
  FOR K := 1 TO 5 DO
    PidFb(Setpoint := -0.6);
    IF (LeftAfter < 0) AND (PidFb.Output < 5.0) THEN LeftAfter := K; END_IF;
  END_FOR;
  ASSERT_EQ(LeftAfter, 1, 'leaves the limit at once');
END_TEST

TEST 'incremental form does not wind up'
  VAR PidFb : FB_Pid; K : INT; LeftAfter : INT; END_VAR
  LeftAfter := -1;
  FOR K := 0 TO 2000 DO
    PidFb(Enable := TRUE, Setpoint := 1.0, Actual := 0.0, Kp := 2.0, Ki := 20.0, CycleTime := 0.001,
        OutMin := -5.0, OutMax := 5.0, Form := PidIncremental);
  END_FOR;
  ASSERT_EQ(PidFb.Output, 5.0);
  FOR K := 1 TO 5 DO
    PidFb(Setpoint := -0.05);
    IF (LeftAfter < 0) AND (PidFb.Output < 5.0) THEN LeftAfter := K; END_IF;
  END_FOR;
  ASSERT_EQ(LeftAfter, 1);
END_TEST

TEST 'derivative on the measurement: no kick on a setpoint step'
  VAR Pos : FB_Pid; Inc : FB_Pid; K : INT; Before : LREAL; BeforeInc : LREAL; END_VAR
  FOR K := 1 TO 10 DO
    Pos(Enable := TRUE, Setpoint := 0.0, Actual := 0.2, Kp := 1.5, Kd := 2.0, CycleTime := 0.001);
    Inc(Enable := TRUE, Setpoint := 0.0, Actual := 0.2, Kp := 1.5, Kd := 2.0, CycleTime := 0.001,
        Form := PidIncremental);
  END_FOR;
  Before := Pos.Output;
  BeforeInc := Inc.Output;
  Pos(Setpoint := 1.0);
  Inc(Setpoint := 1.0);
  (* on the error, Kd/T*1.0 = 2000 would appear; on the measurement only Kp*1.0 *)
  ASSERT_NEAR(Pos.Output - Before, 1.5, 1.0E-12, 'setpoint step: proportional part only');
  ASSERT_NEAR(Inc.Output - BeforeInc, 1.5, 1.0E-12, 'incremental: proportional part only');
  ASSERT_NEAR(Pos.DTerm, 0.0, 0.0);
  (* a measurement step does act on the D part: -Kd/T*dy *)
  Pos(Actual := 0.21);
  ASSERT_NEAR(Pos.DTerm, -2.0 / 0.001 * 0.01, 1.0E-9, 'derivative of the measurement');
END_TEST

TEST 'first-order derivative filter'
  VAR PidFb : FB_Pid; Raw : FB_Pid; K : INT; Y : LREAL; Tf : LREAL; Ts : LREAL; Kd : LREAL; V : LREAL;
      Alpha : LREAL; Expected : LREAL; END_VAR
  Tf := 0.01; Ts := 0.001; Kd := 0.5; V := 2.0;
  Alpha := Tf / (Tf + Ts);
  FOR K := 0 TO 100 DO
    Y := V * Ts * INT_TO_LREAL(K);   (* ramp: dy/dt = V from the first cycle on *)
    PidFb(Enable := TRUE, Setpoint := 0.0, Actual := Y, Kd := Kd, DerivFilterTime := Tf, CycleTime := Ts);
    Raw(Enable := TRUE, Setpoint := 0.0, Actual := Y, Kd := Kd, DerivFilterTime := 0.0, CycleTime := Ts);
    IF K >= 1 THEN
      ASSERT_NEAR(Raw.DTerm, -Kd * V, 1.0E-9, 'unfiltered: Kd times the slope at once');
      (* D_k = Alpha*D_(k-1) - Kd/(Tf+T)*V*T  =>  D_k = -Kd*V*(1 - Alpha^k) *)
      Expected := -Kd * V * (1.0 - EXPT(Alpha, INT_TO_LREAL(K)));
      ASSERT_NEAR(PidFb.DTerm, Expected, 1.0E-9, 'filtered response');
    END_IF;
    IF K = 1 THEN
      ASSERT_NEAR(PidFb.DTerm / Raw.DTerm, Ts / (Tf + Ts), 1.0E-9, 'first sample attenuated by T/(Tf+T)');
    END_IF;
  END_FOR;
  ASSERT_NEAR(PidFb.DTerm, -Kd * V, 1.0E-3 * Kd * V, 'converges to the derivative');
END_TEST

TEST 'bumpless enable'
  VAR Pos : FB_Pid; Inc : FB_Pid; K : INT; First : LREAL; Second : LREAL; END_VAR
  Pos(Enable := TRUE, Setpoint := 1.0, Actual := 0.2, Kp := 10.0, Ki := 5.0, Kd := 0.3, CycleTime := 0.001,
      OutMin := -50.0, OutMax := 50.0, TrackValue := 7.5);
  Inc(Enable := TRUE, Setpoint := 1.0, Actual := 0.2, Kp := 10.0, Ki := 5.0, Kd := 0.3, CycleTime := 0.001,
      OutMin := -50.0, OutMax := 50.0, TrackValue := 7.5, Form := PidIncremental);
  ASSERT_EQ(Pos.Output, 7.5, 'first output = tracked value, not Kp*e = 8');
  ASSERT_EQ(Inc.Output, 7.5);
  ASSERT_TRUE(Pos.Valid AND Pos.Busy);
  Pos();
  Inc();
  ASSERT_NEAR(Pos.Output, 7.5 + 5.0 * 0.001 * 0.8, 1.0E-12, 'only the integral increment follows');
  ASSERT_NEAR(Inc.Output, Pos.Output, 1.0E-12);
  (* disable: zero output, then re-enable bumplessly at a new value *)
  Pos(Enable := FALSE);
  ASSERT_EQ(Pos.Output, 0.0);
  ASSERT_FALSE(Pos.Valid OR Pos.Busy);
  Pos(Enable := TRUE, TrackValue := -3.0, Actual := 0.9);
  ASSERT_EQ(Pos.Output, -3.0);
  First := Pos.Output;
  Pos();
  Second := Pos.Output;
  ASSERT_LT(ABS(Second - First), 1.0E-3, 'continuous after the enable');
  (* a tracked value beyond the limits is limited *)
  Pos(Enable := FALSE);
  Pos(Enable := TRUE, TrackValue := 80.0);
  ASSERT_EQ(Pos.Output, 50.0);
  FOR K := 1 TO 3 DO Pos(); END_FOR;
  ASSERT_TRUE(Pos.Valid);
END_TEST

TEST 'non-finite input gives the safe output, latched until Enable falls'
  VAR PidFb : FB_Pid; Zero : LREAL; Nan : LREAL; Inf : LREAL; END_VAR
  Nan := Zero / Zero;
  Inf := 1.0 / Zero;
  PidFb(Enable := TRUE, Setpoint := 1.0, Actual := 0.0, Kp := 2.0, Ki := 1.0, OutMin := -5.0, OutMax := 5.0,
      SafeValue := 0.5);
  PidFb();
  ASSERT_TRUE(PidFb.Valid);
  PidFb(Actual := Nan);
  ASSERT_TRUE(PidFb.Error);
  ASSERT_TRUE(PidFb.ErrorID = CtrlNotFiniteInput);
  ASSERT_FALSE(PidFb.Valid OR PidFb.Busy);
  ASSERT_EQ(PidFb.Output, 0.5, 'safe value');
  ASSERT_TRUE(PidFb.Output = PidFb.Output, 'not NaN');
  PidFb(Actual := 0.0);
  ASSERT_TRUE(PidFb.Error, 'latched');
  ASSERT_EQ(PidFb.Output, 0.5);
  PidFb(Enable := FALSE);
  ASSERT_FALSE(PidFb.Error);
  PidFb(Enable := TRUE, TrackValue := 1.0);
  ASSERT_TRUE(PidFb.Valid);
  ASSERT_EQ(PidFb.Output, 1.0, 'bumpless restart');
  (* infinite setpoint, NaN safe value: output 0 *)
  PidFb(Setpoint := Inf, SafeValue := Nan);
  ASSERT_TRUE(PidFb.Error);
  ASSERT_EQ(PidFb.Output, 0.0);
  (* a safe value beyond the limits is limited *)
  PidFb(Enable := FALSE);
  PidFb(Enable := TRUE, Setpoint := 0.0, Feedforward := Nan, SafeValue := 9.0);
  ASSERT_TRUE(PidFb.ErrorID = CtrlNotFiniteInput);
  ASSERT_EQ(PidFb.Output, 5.0);
  (* invalid parameters *)
  PidFb(Enable := FALSE);
  PidFb(Enable := TRUE, Feedforward := 0.0, CycleTime := 0.0, SafeValue := 0.0);
  ASSERT_TRUE(PidFb.ErrorID = CtrlInvalidParameter);
  PidFb(Enable := FALSE);
  PidFb(Enable := TRUE, CycleTime := 0.001, Kd := Nan);
  ASSERT_TRUE(PidFb.ErrorID = CtrlInvalidParameter);
  PidFb(Enable := FALSE);
  PidFb(Enable := TRUE, Kd := 0.0, OutMin := 6.0);
  ASSERT_TRUE(PidFb.ErrorID = CtrlInvalidParameter, 'OutMin > OutMax');
  ASSERT_EQ(PidFb.Output, 0.0);
END_TEST

TEST 'huge gains: a non-finite result never reaches the output'
  VAR PidFb : FB_Pid; END_VAR
  PidFb(Enable := TRUE, Setpoint := 1.0E6, Actual := -1.0E6, Kp := 1.0E12, Ki := 1.0E12, CycleTime := 1.0E3,
      OutMin := -1.0E12, OutMax := 1.0E12, SafeValue := 2.0);
  PidFb();
  PidFb();
  ASSERT_TRUE(PidFb.Output = PidFb.Output);
  ASSERT_LE(ABS(PidFb.Output), 1.0E12);
END_TEST

TEST 'joint cascade: position P around velocity PID'
  VAR Ax : FB_JointCascade; G : ST_JointCascadeGains; Zero : LREAL; Nan : LREAL; T1 : LREAL; END_VAR
  Nan := Zero / Zero;
  G.PosKp := 50.0; G.VelKp := 10.0; G.VelKi := 0.0; G.VelKd := 0.0; G.VelMax := 3.0; G.TorqueMax := 20.0;
  Ax(Enable := TRUE, PosDes := 0.02, VelFf := 0.5, Pos := 0.0, Vel := 0.0, Gains := G, TrackTorque := 4.0);
  ASSERT_EQ(Ax.Torque, 4.0, 'bumpless start');
  ASSERT_NEAR(Ax.VelCmd, 50.0 * 0.02 + 0.5, 1.0E-12, 'PosKp*e + VelFf');
  ASSERT_NEAR(Ax.PosErr, 0.02, 1.0E-15);
  Ax(Vel := 0.1);
  T1 := Ax.Torque;
  (* positional PID with Ki = 0: I holds the start offset 4 - Kp*1.5, so u = Kp*(VelCmd - Vel) + that *)
  ASSERT_NEAR(T1, 10.0 * (1.5 - 0.1) + (4.0 - 10.0 * 1.5), 1.0E-12);
  Ax(PosDes := 1.0);
  ASSERT_EQ(Ax.VelCmd, 3.0, 'velocity command limited');
  ASSERT_TRUE(Ax.Saturated);
  Ax(PosDes := 10.0, Vel := -10.0);
  ASSERT_EQ(Ax.Torque, 20.0, 'torque limited');
  Ax(Pos := Nan, SafeTorque := -2.5);
  ASSERT_TRUE(Ax.Error);
  ASSERT_TRUE(Ax.ErrorID = CtrlNotFiniteInput);
  ASSERT_EQ(Ax.Torque, -2.5);
  Ax(Enable := FALSE);
  ASSERT_EQ(Ax.Torque, 0.0);
  ASSERT_FALSE(Ax.Error);
  G.VelMax := 0.0;
  Ax(Enable := TRUE, Pos := 0.0, Gains := G, SafeTorque := 1.0);
  ASSERT_TRUE(Ax.ErrorID = CtrlInvalidParameter);
  ASSERT_EQ(Ax.Torque, 1.0);
END_TEST

TEST 'joint cascade closes the loop on a unit inertia'
  VAR Ax : FB_JointCascade; G : ST_JointCascadeGains; K : INT; Q : LREAL; W : LREAL; Tau : LREAL; Ts : LREAL; END_VAR
  (* rigid inertia J = 0.5 kg*m^2 with a constant load of 3 N*m, explicit Euler at 1 ms *)
  Ts := 0.001;
  G.PosKp := 30.0; G.VelKp := 20.0; G.VelKi := 400.0; G.VelKd := 0.0; G.CycleTime := Ts;
  FOR K := 0 TO 2000 DO
    Ax(Enable := TRUE, PosDes := 0.1, Pos := Q, Vel := W, Gains := G);
    Tau := Ax.Torque;
    W := W + Ts * (Tau - 3.0) / 0.5;
    Q := Q + Ts * W;
  END_FOR;
  ASSERT_NEAR(Q, 0.1, 1.0E-6, 'integral action removes the load error');
  ASSERT_NEAR(Tau, 3.0, 1.0E-3, 'holds the load');
END_TEST

TEST 'three-axis wrapper: named instances, an error on one axis'
  VAR C3 : FB_DeltaCascade3; G : ST_JointCascadeGains; Qd : T_Joint3; Q : T_Joint3; Z3 : T_Joint3;
      Track : T_Joint3; Safe : T_Joint3; Zero : LREAL; END_VAR
  Qd[1] := 0.1; Qd[2] := 0.2; Qd[3] := 0.3;
  Track[1] := 1.0; Track[2] := 2.0; Track[3] := 3.0;
  Safe[1] := -1.0; Safe[2] := -2.0; Safe[3] := -3.0;
  C3(Enable := TRUE, PosDes := Qd, VelFf := Z3, TorqueFf := Z3, Q := Q, Qd := Z3, Gains := G,
     TrackTorque := Track, SafeTorque := Safe);
  ASSERT_TRUE(C3.Valid AND C3.Busy);
  ASSERT_EQ(C3.Torque[1], 1.0);
  ASSERT_EQ(C3.Torque[2], 2.0);
  ASSERT_EQ(C3.Torque[3], 3.0);
  ASSERT_NEAR(C3.PosErr[3], 0.3, 1.0E-15);
  C3();
  ASSERT_GT(C3.Torque[3] - C3.Torque[1], 0.0, 'axis 3 has the largest error');
  Q[2] := Zero / Zero;
  C3(Q := Q);
  ASSERT_TRUE(C3.Error);
  ASSERT_TRUE(C3.ErrorID = CtrlNotFiniteInput);
  ASSERT_FALSE(C3.Valid);
  ASSERT_EQ(C3.Torque[2], -2.0, 'axis 2 safe torque');
  ASSERT_TRUE(C3.Axis1.Valid AND C3.Axis3.Valid, 'the other axes keep holding');
  C3(Enable := FALSE);
  ASSERT_FALSE(C3.Error);
  ASSERT_EQ(C3.Torque[1], 0.0);
END_TEST
