(* Conformance: WSTRING (2nd ed. 2.3.1, 2.3.3; Table 29): "…" literals with the $ escapes ($" $$ and
   $XXXX, one UTF-16 code unit), WSTRING[n], comparisons, LEN/LEFT/RIGHT/MID/CONCAT/INSERT/DELETE/
   REPLACE/FIND as for STRING, STRING_TO_WSTRING / WSTRING_TO_STRING and the conversions to and from
   numbers. stc: a code unit above 255 becomes '?' in a STRING. *)

FUNCTION_BLOCK FB_Label
  VAR_INPUT
    Name : WSTRING[20];  (* the label's name *)
  END_VAR
  VAR_OUTPUT
    Text : WSTRING;  (* 'Name: ' and the name *)
    Chars : INT;  (* LEN(Text) *)
  END_VAR
  Text := CONCAT("Name: ", Name);
  Chars := LEN(Text);
END_FUNCTION_BLOCK

TEST 'literals, escapes and LEN count UTF-16 code units'
  VAR w : WSTRING; s : WSTRING[3]; END_VAR
  w := "caf$00E9 $"$$1$"";
  ASSERT_EQ(LEN(w), 9);
  ASSERT_EQ(LEN("$20AC"), 1);
  ASSERT_EQ(LEN(""), 0);
  s := "abc";
  ASSERT_EQ(s, "abc");
  ASSERT_TRUE("abc" < "abd");
  ASSERT_TRUE("$00E9" > "z");
END_TEST

TEST 'the string functions take and give WSTRING'
  VAR w : WSTRING; f : FB_Label; END_VAR
  w := "h$00E9llo world";
  ASSERT_EQ(LEFT(w, 2), "h$00E9");
  ASSERT_EQ(RIGHT(w, 5), "world");
  ASSERT_EQ(MID(w, 3, 2), "$00E9ll");
  ASSERT_EQ(FIND(w, "world"), 7);
  ASSERT_EQ(INSERT("ac", "b", 1), "abc");
  ASSERT_EQ(DELETE(w, 6, 6), "h$00E9llo");
  ASSERT_EQ(REPLACE(w, "W", 1, 7), "h$00E9llo World");
  ASSERT_EQ(CONCAT("a", "b", "c"), "abc");
  f(Name := "$20AC");
  ASSERT_EQ(f.Text, "Name: $20AC");
  ASSERT_EQ(f.Chars, 7);
END_TEST

TEST 'STRING_TO_WSTRING, WSTRING_TO_STRING and numbers'
  VAR s : STRING; w : WSTRING; END_VAR
  w := STRING_TO_WSTRING('caf$E9');
  ASSERT_EQ(w, "caf$00E9");
  s := WSTRING_TO_STRING("caf$00E9 $20AC");
  ASSERT_EQ(s, 'caf$E9 ?');
  ASSERT_EQ(WSTRING_TO_INT("-42"), -42);
  ASSERT_EQ(WSTRING_TO_LREAL("2.5"), 2.5);
  ASSERT_TRUE(WSTRING_TO_BOOL("TRUE"));
  ASSERT_EQ(INT_TO_WSTRING(-7), "-7");
  ASSERT_EQ(TIME_TO_WSTRING(T#1s500ms), "T#1s500ms");
  ASSERT_EQ(DATE_TO_WSTRING(D#2024-01-31), "D#2024-01-31");
END_TEST
