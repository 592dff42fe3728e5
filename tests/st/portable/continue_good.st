PROGRAM PRG_Main
VAR
    i : INT;
    n : INT;
END_VAR
FOR i := 1 TO 10 DO
    IF i <> 5 THEN
        n := n + i;
    END_IF;
END_FOR;
END_PROGRAM
