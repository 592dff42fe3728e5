(* Test project of the RETAIN power-cut campaign (tests/loader/powercut.py): a 1 ms counter whose
   two retained copies are equal at every cycle boundary, and a retained count of program starts. A
   snapshot taken in the middle of a cycle, or a torn copy restored, would show as G_CountA <> G_CountB
   or as counts that go backwards. *)

VAR_GLOBAL RETAIN
  G_CountA : UDINT;                (* cycles run, over all starts *)
  G_CountB : UDINT;                (* = G_CountA at every cycle boundary *)
  G_Boots : UDINT;                 (* program starts *)
END_VAR

VAR_GLOBAL
  G_Started : BOOL;                (* this start was counted *)
END_VAR

(* 1 ms task: counts starts and cycles. *)
PROGRAM PRG_Counter
  VAR_EXTERNAL
    G_CountA : UDINT;
    G_CountB : UDINT;
    G_Boots : UDINT;
    G_Started : BOOL;
  END_VAR
  IF NOT G_Started THEN
    G_Boots := G_Boots + 1;
    G_Started := TRUE;
  END_IF;
  G_CountA := G_CountA + 1;
  G_CountB := G_CountA;
END_PROGRAM

CONFIGURATION C_Counter
  RESOURCE R_Cpu ON PLC
    TASK T_Count(INTERVAL := T#1ms, PRIORITY := 1);
    PROGRAM Counter WITH T_Count : PRG_Counter;
  END_RESOURCE
END_CONFIGURATION
