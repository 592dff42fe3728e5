PROGRAM PRG_Main
VAR
    fbTimer : TON;
END_VAR
fbTimer(IN := TRUE, PT := T#1s);
END_PROGRAM
