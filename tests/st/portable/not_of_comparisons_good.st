FUNCTION_BLOCK FB_Window
  VAR_INPUT
    X : LREAL;  (* position, m *)
  END_VAR
  VAR_OUTPUT
    Outside : BOOL;  (* X not in (0, 1) *)
    Inside : BOOL;  (* X in [0, 1] *)
  END_VAR
  VAR
    InRange : BOOL;
  END_VAR
  InRange := (X > 0.0) AND (X < 1.0);
  Outside := NOT InRange;
  Inside := NOT (Outside AND (X > 0.0)) AND NOT (X > 1.0);
END_FUNCTION_BLOCK
