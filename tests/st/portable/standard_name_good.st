FUNCTION_BLOCK FB_Axis
VAR_INPUT
    fLimit : LREAL;
END_VAR
VAR
    fbMove : TON;
    fScale : LREAL;
    MoveDone : BOOL;
END_VAR
fScale := fLimit;
fbMove(IN := fScale > 0.0, PT := T#1s);
MoveDone := fbMove.Q;
END_FUNCTION_BLOCK
FUNCTION_BLOCK FB_Ramp
END_FUNCTION_BLOCK
TYPE E_Dir : (DirUp, DirMax); END_TYPE
