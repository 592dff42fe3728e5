(* EXPECT warning 9:9 CONTINUE *)
PROGRAM PRG_Main
VAR
    i : INT;
    n : INT;
END_VAR
FOR i := 1 TO 10 DO
    IF i = 5 THEN
        CONTINUE;
    END_IF;
    n := n + i;
END_FOR;
END_PROGRAM
