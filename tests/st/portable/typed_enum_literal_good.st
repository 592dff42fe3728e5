TYPE E_Mode : (Idle, Run); END_TYPE
PROGRAM PRG_Main
VAR
    e : E_Mode;
    bRun : BOOL;
    n : INT;
END_VAR
e := Idle;
bRun := e = Run;
n := INT#5;
END_PROGRAM
