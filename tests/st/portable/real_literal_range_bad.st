(* EXPECT warning 10:21 real literal 1.0E-200 outside *) (* EXPECT warning 11:25 real literal 1.0E39 outside *)
FUNCTION_BLOCK FB_Guard
  VAR_INPUT
    X : LREAL;  (* the value, m *)
  END_VAR
  VAR_OUTPUT
    Small : BOOL;  (* ABS(X) is below the threshold *)
    Big : BOOL;  (* ABS(X) is above the limit *)
  END_VAR
  Small := ABS(X) < 1.0E-200;
  Big := ABS(X) > LREAL#1.0E39;
END_FUNCTION_BLOCK
