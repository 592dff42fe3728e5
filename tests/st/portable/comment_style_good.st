PROGRAM PRG_Main
VAR
    n : INT;  (* a comment *)
END_VAR
(* another comment: 'a // b' and '/* c */' are text inside it *)
n := n + 1;
END_PROGRAM
