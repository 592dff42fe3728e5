(* Test project of online access to the date/time and wide-string types (tests/loader/test_loader.py,
   TestVarTypes): a 1 ms shift clock that a user sets, watches, forces and keeps over a warm restart. *)

(* 1 ms task: advances the shift clock and stamps it. *)
PROGRAM PRG_Shift
  VAR_EXTERNAL
    G_Shift : TOD;
    G_Day : DATE;
    G_Batch : WSTRING;
    G_Stamp : DT;
    G_Cycles : UDINT;
  END_VAR
  G_Shift := G_Shift + T#1ms;
  G_Stamp := CONCAT_DATE_TOD(G_Day, G_Shift);
  G_Cycles := G_Cycles + 1;
END_PROGRAM

CONFIGURATION C_Shift
  VAR_GLOBAL RETAIN
    G_Shift : TOD;                   (* time of day of the shift clock, +1 ms per cycle *)
    G_Day : DATE;                    (* the shift's date *)
    G_Batch : WSTRING;               (* batch label, set by the operator *)
  END_VAR
  VAR_GLOBAL
    G_Stamp : DT;                    (* G_Day and G_Shift combined, every cycle *)
    G_Cycles : UDINT;                (* cycles of this start *)
  END_VAR
  RESOURCE R_Cpu ON PLC
    TASK T_Shift(INTERVAL := T#1ms, PRIORITY := 1);
    PROGRAM Shift WITH T_Shift : PRG_Shift;
  END_RESOURCE
END_CONFIGURATION
