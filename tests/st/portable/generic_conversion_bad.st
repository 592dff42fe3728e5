(* EXPECT warning 7:6 generic conversion 'TO_INT *)
PROGRAM PRG_Main
VAR
    n : INT;
    f : LREAL;
END_VAR
n := TO_INT(f);
END_PROGRAM
