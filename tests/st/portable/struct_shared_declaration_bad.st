(* EXPECT warning 4:12 structure elements 'BindI' and 'BindK' share one *)
TYPE ST_Pair :
STRUCT
    BindI, BindK : INT;  (* two elements, one declaration *)
END_STRUCT;
END_TYPE
