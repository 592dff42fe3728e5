FUNCTION F_Scaled : LREAL
  VAR_INPUT
    X : LREAL;  (* the value, m *)
  END_VAR
  VAR
    Tmp : LREAL;
  END_VAR
  VAR CONSTANT
    Gain : LREAL := 2.0;
  END_VAR
  Tmp := X * Gain;
  F_Scaled := Tmp;
END_FUNCTION
