TYPE
  ST_Sample : STRUCT
    Value : LREAL;  (* the value, m *)
  END_STRUCT;
END_TYPE
TYPE
  ST_Pair : STRUCT
    A : ST_Sample;  (* the first sample *)
  END_STRUCT;
END_TYPE
FUNCTION_BLOCK FB_Log
  VAR_OUTPUT
    Last : ST_Pair;  (* the last pair *)
  END_VAR
  Last.A.Value := 1.0;
END_FUNCTION_BLOCK
