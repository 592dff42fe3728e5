(* EXPECT error 5:5 expected identifier, found 'STEP': a keyword of IEC 61131-3 cannot be a name *)
(* STEP (SFC) and R_EDGE (edge qualifier) are keywords though many programs (OSCAT) use them as names. *)
FUNCTION_BLOCK FB_Sequencer
  VAR
    STEP : BYTE := 1;
  END_VAR
END_FUNCTION_BLOCK
