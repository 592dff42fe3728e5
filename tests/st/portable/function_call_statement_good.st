FUNCTION F_Touch : BOOL
VAR_INPUT
    x : INT;
END_VAR
F_Touch := x > 0;
END_FUNCTION
PROGRAM PRG_Main
VAR
    n : INT;
    bOk : BOOL;
END_VAR
bOk := F_Touch(n);
END_PROGRAM
