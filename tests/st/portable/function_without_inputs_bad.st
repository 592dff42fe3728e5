(* EXPECT warning 2:10 function 'F_Gain' has no inputs *)
FUNCTION F_Gain : LREAL
F_Gain := 2.5;
END_FUNCTION
PROGRAM PRG_Main
VAR
    f : LREAL;
END_VAR
f := F_Gain();
END_PROGRAM
