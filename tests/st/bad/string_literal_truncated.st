(* EXPECT warning 7:22 string literal of 16 characters is truncated to 'STRING[5]' (5 characters) *)
(* EXPECT warning 9:8 string literal of 7 characters is truncated to 'STRING[5]' *)
(* EXPECT error 10:8 implicit conversion from 'INT' to 'STRING[5]' is not allowed *)
PROGRAM P
  VAR
    n : INT;
    s : STRING[5] := 'abcdefghijklmnop';
  END_VAR
  s := 'abcdefg';
  s := n;
  s := 'abcde';
END_PROGRAM
