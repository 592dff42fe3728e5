(* EXPECT warning 14:6 implicit conversion from 'INT' to 'DINT *) (* EXPECT warning 15:13 implicit conversion from 'INT' to 'LREAL *) (* EXPECT warning 16:13 argument of type 'INT' converted implicitly to 'LREAL' in *) (* EXPECT warning 17:10 operand of type 'INT' converted implicitly to 'LREAL' for *)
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
d := n;
f := F_Half(n);
f := MAX(f, n);
f := f * n;
END_PROGRAM
