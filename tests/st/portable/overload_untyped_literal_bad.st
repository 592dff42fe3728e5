(* EXPECT warning 6:11 only untyped literals choose the type of the overloaded *) (* EXPECT warning 7:10 only untyped literals choose the type of the overloaded *)
PROGRAM PRG_Main
VAR
    f : LREAL;
END_VAR
f := SQRT(2.0);
f := MAX(1.0, -3.0);
END_PROGRAM
