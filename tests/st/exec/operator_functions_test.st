(* AND, OR, XOR, NOT and MOD in function form (extensible AND/OR/XOR), on BOOL and bit strings. *)
TEST 'AND OR XOR NOT as functions on BOOL'
  VAR
    t : BOOL := TRUE;
    f : BOOL := FALSE;
  END_VAR
  ASSERT_TRUE(AND(t, t));
  ASSERT_FALSE(AND(t, f, t));
  ASSERT_TRUE(OR(f, f, t));
  ASSERT_FALSE(OR(f, f));
  ASSERT_TRUE(XOR(t, f));
  ASSERT_FALSE(XOR(t, t));
  ASSERT_TRUE(XOR(t, t, t));
  ASSERT_TRUE(NOT(f));
  ASSERT_TRUE(AND(IN1 := t, IN2 := NOT(f)));
END_TEST

TEST 'on bit strings, and MOD'
  VAR
    w : WORD := WORD#16#F0F0;
    n : INT := 17;
  END_VAR
  ASSERT_EQ(AND(w, WORD#16#FF00), WORD#16#F000);
  ASSERT_EQ(OR(w, WORD#16#000F), WORD#16#F0FF);
  ASSERT_EQ(XOR(w, WORD#16#FFFF), WORD#16#0F0F);
  ASSERT_EQ(NOT(w), WORD#16#0F0F);
  ASSERT_EQ(MOD(n, 5), 2);
END_TEST
