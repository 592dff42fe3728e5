(* EXPECT warning 2:1 pragma {attribute 'qualified_only'} *)
{attribute 'qualified_only'}
PROGRAM PRG_Main
VAR
    n : INT;
END_VAR
n := n + 1;
END_PROGRAM
