(* EXPECT warning 11:14 NOT of an AND of comparisons *) (* EXPECT warning 12:13 NOT of an OR of comparisons *)
FUNCTION_BLOCK FB_Window
  VAR_INPUT
    X : LREAL;  (* position, m *)
  END_VAR
  VAR_OUTPUT
    Outside : BOOL;  (* X not in (0, 1) *)
    Inside : BOOL;  (* X in [0, 1] *)
  END_VAR
  (* NOT of a chain with a BOOL variable in it, or of one comparison, is fine *)
  Outside := NOT ((X > 0.0) AND (X < 1.0));
  Inside := NOT ((X < 0.0) OR (X > 1.0) OR (X <> X));
  Inside := NOT (Outside AND (X > 0.0)) AND NOT (X > 1.0);
END_FUNCTION_BLOCK
