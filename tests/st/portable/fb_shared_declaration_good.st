FUNCTION_BLOCK FB_Drive
  VAR_INPUT
    Cmd : INT;  (* commanded position, increments *)
  END_VAR
  VAR_OUTPUT
    Pos : LREAL;  (* position, increments *)
  END_VAR
  Pos := INT_TO_LREAL(Cmd);
END_FUNCTION_BLOCK
FUNCTION_BLOCK FB_Axes
  VAR_OUTPUT
    Sum : LREAL;  (* sum of the positions, increments *)
  END_VAR
  VAR
    Drive1 : FB_Drive;
    Drive2 : FB_Drive;
    Drive3 : FB_Drive;
  END_VAR
  Drive1(Cmd := 1);
  Drive2(Cmd := 2);
  Drive3(Cmd := 3);
  Sum := Drive1.Pos + Drive2.Pos + Drive3.Pos;
END_FUNCTION_BLOCK
PROGRAM PRG_Main
  VAR
    Axes : FB_Axes;
  END_VAR
  Axes();
END_PROGRAM
CONFIGURATION C_Main
  RESOURCE R_Main ON PLC
    TASK T_Main(INTERVAL := T#10ms, PRIORITY := 1);
    PROGRAM Main WITH T_Main : PRG_Main;
  END_RESOURCE
END_CONFIGURATION
