(* EXPECT warning 6:1 nested comment *)
PROGRAM PRG_Main
VAR
    n : INT;
END_VAR
(* outer (* inner *) still outer *)
n := n + 1;
END_PROGRAM
