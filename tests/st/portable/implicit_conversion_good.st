FUNCTION F_Half : LREAL
VAR_INPUT
    x : LREAL;
END_VAR
F_Half := x / 2.0;
END_FUNCTION
PROGRAM PRG_Main
VAR
    n : INT;
    d : DINT;
    f : LREAL;
END_VAR
d := INT_TO_DINT(n);
f := F_Half(INT_TO_LREAL(n));
f := MAX(f, INT_TO_LREAL(n));
f := f * INT_TO_LREAL(n) + 1.0;
END_PROGRAM
