(* EXPECT error 4:5 expected identifier, found 'R_EDGE': a keyword of IEC 61131-3 cannot be a name *)
FUNCTION_BLOCK FB_Edges
  VAR
    R_EDGE : BOOL;
  END_VAR
END_FUNCTION_BLOCK
