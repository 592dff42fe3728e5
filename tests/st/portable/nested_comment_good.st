PROGRAM PRG_Main
VAR
    n : INT;
END_VAR
(* one level *)
(* and another *)
n := n + 1;
END_PROGRAM
