(* EXPECT error 7:8 expected expression, found ';' *)
PROGRAM P
  VAR
    used_after_the_error : INT;
    x : INT;
  END_VAR
  x := ;
  x := used_after_the_error;
END_PROGRAM
