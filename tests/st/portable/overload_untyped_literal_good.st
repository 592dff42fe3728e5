PROGRAM PRG_Main
VAR
    f : LREAL;
END_VAR
f := SQRT(LREAL#2.0);
f := MAX(f, 1.0);  (* the typed argument chooses LREAL *)
f := INT_TO_LREAL(3);  (* not overloaded *)
END_PROGRAM
