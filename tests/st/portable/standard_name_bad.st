(* EXPECT warning 4:5 'Limit' is spelled like the standard or library *) (* EXPECT warning 7:5 'Move' is spelled like the standard or library *) (* EXPECT warning 8:5 'scale' is spelled like the standard or library *) (* EXPECT warning 13:16 'Ramp' is spelled like the standard or library *) (* EXPECT warning 15:19 'Max' is spelled like the standard or library *)
FUNCTION_BLOCK FB_Axis
VAR_INPUT
    Limit : LREAL;
END_VAR
VAR
    Move : TON;
    scale : LREAL;
END_VAR
scale := Limit;
Move(IN := scale > 0.0, PT := T#1s);
END_FUNCTION_BLOCK
FUNCTION_BLOCK Ramp
END_FUNCTION_BLOCK
TYPE E_Dir : (Up, Max); END_TYPE
