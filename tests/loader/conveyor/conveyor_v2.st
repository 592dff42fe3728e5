(* Version 2 of the conveyor (faster belt, 400 mm/s), for the download tests. Test project of deltaplc-runtime's loadable applications (tests/loader): a conveyor belt with
   a start/stop station, a light barrier at the belt's end and a stack light -- an ST project that
   is not the Delta robot, compiled by `stc --app` and run by the unchanged runtime binary.

   I/O map (CODESYS addressing):
     %IX0.0  G_StartButton  in   start push button (TRUE = pressed)
     %IX0.1  G_StopButton   in   stop push button (TRUE = pressed)
     %IX0.2  G_BoxAtEnd     in   light barrier at the belt's end (TRUE = box present)
     %QX0.0  G_Motor        out  belt motor contactor
     %QX0.1  G_LampFull     out  stack light: box waiting at the end (blinks, 10 ms task)
     %QW1    G_Speed        out  belt speed setpoint, mm/s
   RETAIN: G_TotalBoxes (boxes since commissioning), G_BeltTime (belt running time), Belt.ShiftBoxes. *)

TYPE
  E_BeltState : (BeltIdle, BeltRunning, BeltFull);
END_TYPE

VAR_GLOBAL
  G_StartButton AT %IX0.0 : BOOL;  (* start push button *)
  G_StopButton AT %IX0.1 : BOOL;   (* stop push button *)
  G_BoxAtEnd AT %IX0.2 : BOOL;     (* light barrier at the belt's end *)
  G_Motor AT %QX0.0 : BOOL;        (* belt motor contactor *)
  G_LampFull AT %QX0.1 : BOOL;     (* stack light: a box waits at the end *)
  G_Speed AT %QW1 : INT;           (* belt speed setpoint, mm/s *)
  G_Version : INT := 2;            (* version of this program (conveyor.st: 1) *)
  G_Standstill : BOOL;             (* TRUE while the motor is off: downloads allowed *)
END_VAR

VAR_GLOBAL RETAIN
  G_TotalBoxes : UDINT;            (* boxes counted since commissioning *)
  G_BeltTime : TIME;               (* belt running time *)
END_VAR

(* 1 ms task: the belt's state machine and the box counter. *)
PROGRAM PRG_Belt
  VAR_EXTERNAL
    G_StartButton : BOOL;
    G_StopButton : BOOL;
    G_BoxAtEnd : BOOL;
    G_Motor : BOOL;
    G_Speed : INT;
    G_TotalBoxes : UDINT;
    G_BeltTime : TIME;
    G_Standstill : BOOL;
  END_VAR
  VAR
    State : E_BeltState;           (* belt state *)
    BoxEdge : R_TRIG;              (* a box arrives at the end *)
    FullDelay : TON;               (* a box at the end for 50 ms stops the belt *)
  END_VAR
  VAR RETAIN
    ShiftBoxes : UINT;             (* boxes of the current shift *)
  END_VAR
  BoxEdge(CLK := G_BoxAtEnd);
  IF BoxEdge.Q THEN
    G_TotalBoxes := G_TotalBoxes + 1;
    ShiftBoxes := ShiftBoxes + 1;
  END_IF;
  FullDelay(IN := G_BoxAtEnd AND (State = BeltRunning), PT := T#50ms);
  IF G_StopButton THEN
    State := BeltIdle;
  ELSIF State = BeltIdle AND G_StartButton THEN
    State := BeltRunning;
  ELSIF State = BeltRunning AND FullDelay.Q THEN
    State := BeltFull;
  ELSIF State = BeltFull AND NOT G_BoxAtEnd THEN
    State := BeltRunning;
  END_IF;
  G_Motor := State = BeltRunning;
  IF G_Motor THEN
    G_Speed := 400;
    G_BeltTime := G_BeltTime + T#1ms;
  ELSE
    G_Speed := 0;
  END_IF;
  G_Standstill := NOT G_Motor;
END_PROGRAM

(* 10 ms task: the stack light blinks at 2.5 Hz while a box waits at the end. *)
PROGRAM PRG_Lamp
  VAR_EXTERNAL
    G_BoxAtEnd : BOOL;
    G_LampFull : BOOL;
  END_VAR
  VAR
    Ticks : INT;                   (* 10 ms ticks of the blink period *)
  END_VAR
  Ticks := (Ticks + 1) MOD 40;
  G_LampFull := G_BoxAtEnd AND (Ticks < 20);
END_PROGRAM

CONFIGURATION C_Conveyor
  RESOURCE R_Cpu ON PLC
    TASK T_Belt(INTERVAL := T#1ms, PRIORITY := 1);
    TASK T_Lamp(INTERVAL := T#10ms, PRIORITY := 5);
    PROGRAM Belt WITH T_Belt : PRG_Belt;
    PROGRAM Lamp WITH T_Lamp : PRG_Lamp;
  END_RESOURCE
END_CONFIGURATION
