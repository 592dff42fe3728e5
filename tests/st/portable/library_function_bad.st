(* EXPECT warning 9:12 'TIME_TO_US' is a function of STruC++'s library *)
FUNCTION_BLOCK FB_Elapsed
  VAR_INPUT
    Elapsed : TIME;  (* time since the start *)
  END_VAR
  VAR_OUTPUT
    Micro : LINT;  (* Elapsed, us *)
  END_VAR
  Micro := TIME_TO_US(Elapsed);
END_FUNCTION_BLOCK
