(* The standard's counters for each integer type: CTU_DINT, CTD_LINT, CTUD_UDINT, … count in their type. *)
TEST 'CTU_DINT counts past the INT range'
  VAR
    c : CTU_DINT;
    i : DINT;
  END_VAR
  c(CU := FALSE, R := TRUE, PV := 40000);
  c.CV := 39999;
  FOR i := 1 TO 2 DO
    c(CU := TRUE, R := FALSE, PV := 40000);
    c(CU := FALSE, R := FALSE, PV := 40000);
  END_FOR;
  ASSERT_EQ(c.CV, DINT#40001);
  ASSERT_TRUE(c.Q);
END_TEST

TEST 'CTD_LINT loads a LINT and counts down'
  VAR
    c : CTD_LINT;
  END_VAR
  c(CD := FALSE, LD := TRUE, PV := LINT#5000000000);
  ASSERT_EQ(c.CV, LINT#5000000000);
  c(CD := TRUE, LD := FALSE, PV := LINT#5000000000);
  ASSERT_EQ(c.CV, LINT#4999999999);
  ASSERT_FALSE(c.Q);
END_TEST

TEST 'CTUD_UDINT and CTU_INT'
  VAR
    c : CTUD_UDINT;
    u : CTU_INT;
    n : INT;
  END_VAR
  c(CU := TRUE, CD := FALSE, R := FALSE, LD := FALSE, PV := UDINT#1);
  ASSERT_EQ(c.CV, UDINT#1);
  ASSERT_TRUE(c.QU);
  c(CU := FALSE, CD := TRUE, R := FALSE, LD := FALSE, PV := UDINT#1);
  ASSERT_EQ(c.CV, UDINT#0);
  ASSERT_TRUE(c.QD);
  u(CU := TRUE, R := FALSE, PV := 1);
  n := u.CV;
  ASSERT_EQ(n, 1);
END_TEST
