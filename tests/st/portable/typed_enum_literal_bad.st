(* EXPECT warning 10:6 typed enumeration literal 'E_Mode#Idle *) (* EXPECT warning 11:13 typed enumeration literal 'E_Mode#Run *)
TYPE E_Mode : (Idle, Run); END_TYPE
TYPE E_Other : (Stop, Run2, Idle2); END_TYPE
TYPE E_Clash : (Idle3, Run); END_TYPE
PROGRAM PRG_Main
VAR
    e : E_Mode;
    bRun : BOOL;
END_VAR
e := E_Mode#Idle;
bRun := e = E_Mode#Run;
END_PROGRAM
