TYPE ST_Pair :
STRUCT
    BindI : INT;  (* one element per declaration *)
    BindK : INT;
END_STRUCT;
END_TYPE
PROGRAM PRG_Main
VAR
    a, b : INT;  (* variables may share a declaration *)
END_VAR
a := b;
END_PROGRAM
