(* EXPECT error 8:18 arguments of different types: 'WSTRING' and 'STRING' *)
(* EXPECT error 9:8 implicit conversion from 'STRING' to 'WSTRING' is not allowed *)
PROGRAM P
  VAR
    w : WSTRING;
    s : STRING;
  END_VAR
  w := CONCAT(w, s);
  w := s;
END_PROGRAM
