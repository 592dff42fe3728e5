FUNCTION_BLOCK FB_Elapsed
  VAR_INPUT
    Elapsed : TIME;  (* time since the start *)
  END_VAR
  VAR_OUTPUT
    Micro : LINT;  (* Elapsed, us *)
  END_VAR
  Micro := TIME_TO_LINT(Elapsed) * LINT#1000;
END_FUNCTION_BLOCK
