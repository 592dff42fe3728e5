(* EXPECT warning 4:15 '//' comment *) (* EXPECT warning 6:1 '/*' comment *)
PROGRAM PRG_Main
VAR
    n : INT;  // a line comment
END_VAR
/* a C comment */
n := n + 1;
END_PROGRAM
