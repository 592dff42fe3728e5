(* EXPECT error 7:11 a doubled quote inside a string is not IEC 61131-3; write $' (e.g. 'it$'s') *)
PROGRAM P
  VAR
    s : STRING;
    n : INT;
  END_VAR
  s := 'it''s';
  n := LEN(s);
END_PROGRAM
