FUNCTION_BLOCK FB_Edges
  VAR
    EdgeA : R_TRIG;
    EdgeB : R_TRIG;
    Lo, Hi : BOOL;
  END_VAR
  VAR_INPUT
    A : BOOL;  (* first signal *)
    B : BOOL;  (* second signal *)
  END_VAR
  EdgeA(CLK := A);
  EdgeB(CLK := B);
  Lo := EdgeA.Q;
  Hi := EdgeB.Q;
END_FUNCTION_BLOCK
