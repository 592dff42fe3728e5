(* EXPECT warning 6:9 positional argument in a call of function block instance *)
PROGRAM PRG_Main
VAR
    fbTimer : TON;
END_VAR
fbTimer(TRUE, T#1s);
END_PROGRAM
