(* EXPECT warning 4:12 function block instances 'EdgeA' and 'EdgeB' share one declaration *)
FUNCTION_BLOCK FB_Edges
  VAR
    EdgeA, EdgeB : R_TRIG;
  END_VAR
  VAR_INPUT
    A : BOOL;  (* first signal *)
    B : BOOL;  (* second signal *)
  END_VAR
  EdgeA(CLK := A);
  EdgeB(CLK := B);
END_FUNCTION_BLOCK
