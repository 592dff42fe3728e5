FUNCTION F_Gain : LREAL
VAR_INPUT
    Scale2 : LREAL;  (* factor, 1 *)
END_VAR
F_Gain := 2.5 * Scale2;
END_FUNCTION
PROGRAM PRG_Main
VAR
    f : LREAL;
END_VAR
f := F_Gain(LREAL#1.0);
END_PROGRAM
