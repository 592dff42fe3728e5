(* A UTF-8 byte-order mark before the first line is accepted; columns count after it. *)
(* EXPECT error 6:8 undeclared identifier 'y' *)
PROGRAM P
  VAR x : INT;
  END_VAR
  x := y;
END_PROGRAM
