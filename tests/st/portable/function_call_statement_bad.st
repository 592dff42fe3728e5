(* EXPECT warning 12:1 the result of 'F_Touch' is dropped: a function called as a *)
FUNCTION F_Touch : BOOL
VAR_INPUT
    x : INT;
END_VAR
F_Touch := x > 0;
END_FUNCTION
PROGRAM PRG_Main
VAR
    n : INT;
END_VAR
F_Touch(n);
END_PROGRAM
