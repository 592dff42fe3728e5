(* attribute 'qualified_only' would be a CODESYS pragma; a comment is portable *)
PROGRAM PRG_Main
VAR
    n : INT;
END_VAR
n := n + 1;
END_PROGRAM
