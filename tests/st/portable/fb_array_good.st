PROGRAM PRG_Main
VAR
    fbTimer1 : TON;
    fbTimer2 : TON;
    aDone : ARRAY[1..2] OF BOOL;
END_VAR
fbTimer1(IN := TRUE, PT := T#1s);
fbTimer2(IN := TRUE, PT := T#2s);
aDone[1] := fbTimer1.Q;
aDone[2] := fbTimer2.Q;
END_PROGRAM
