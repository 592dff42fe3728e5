(* EXPECT error 6:1 unterminated comment *)
PROGRAM P
VAR
  x : INT;
END_VAR
(* this comment never ends, so neither does the program
x := 1;
