TYPE E_Mode : (ModeIdle, ModeJog); END_TYPE
PROGRAM PRG_Main
VAR
    n : INT;
    m : INT;
    e : E_Mode;
END_VAR
CASE n OF
    3: m := 1;  (* ModeJog *)
END_CASE;
CASE e OF
    ModeJog: m := 2;
END_CASE;
END_PROGRAM
