(* EXPECT warning 4:5 'aTimers' is an array of function block instances *)
PROGRAM PRG_Main
VAR
    aTimers : ARRAY[1..3] OF TON;
END_VAR
aTimers[1](IN := TRUE, PT := T#1s);
END_PROGRAM
