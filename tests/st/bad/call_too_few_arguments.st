(* EXPECT error 14:8 missing argument for input 'b' in call to 'F_Add': a positional call gives every input (2 expected, 1 given) *)
FUNCTION F_Add : INT
  VAR_INPUT
    a : INT;
    b : INT;
  END_VAR
  F_Add := a + b;
END_FUNCTION

FUNCTION_BLOCK FB_Test
  VAR_OUTPUT
    y : INT;
  END_VAR
  y := F_Add(1);
  y := F_Add(a := 1);  (* a formal call may leave inputs at their initial values *)
END_FUNCTION_BLOCK
