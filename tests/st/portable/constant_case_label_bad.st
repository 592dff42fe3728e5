(* EXPECT warning 11:5 named constant 'ModeJog' as a CASE label *)
PROGRAM PRG_Main
VAR CONSTANT
    ModeJog : INT := 3;
END_VAR
VAR
    n : INT;
    m : INT;
END_VAR
CASE n OF
    ModeJog: m := 1;
END_CASE;
END_PROGRAM
