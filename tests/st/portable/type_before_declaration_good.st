TYPE
  ST_Sample : STRUCT
    Value : LREAL;  (* the value, m *)
  END_STRUCT;
END_TYPE
FUNCTION_BLOCK FB_Log
  VAR_OUTPUT
    Last : ST_Sample;  (* the last sample *)
  END_VAR
  Last.Value := Last.Value + 1.0;
END_FUNCTION_BLOCK
