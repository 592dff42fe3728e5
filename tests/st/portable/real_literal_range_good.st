FUNCTION_BLOCK FB_Guard
  VAR_INPUT
    X : LREAL;  (* the value, m *)
  END_VAR
  VAR_OUTPUT
    Small : BOOL;  (* ABS(X) is below the threshold *)
    Big : BOOL;  (* ABS(X) is above the limit *)
  END_VAR
  Small := ABS(X) < 1.0E-30;
  Big := ABS(X) > LREAL#1.0E38;
END_FUNCTION_BLOCK
