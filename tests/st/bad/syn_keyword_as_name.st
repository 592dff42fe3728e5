(* EXPECT error 4:5 expected identifier, found 'IF': a keyword of IEC 61131-3 cannot be a name *)
PROGRAM P_Main
  VAR
    IF : INT;
  END_VAR
END_PROGRAM
