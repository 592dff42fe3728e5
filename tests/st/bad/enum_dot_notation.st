(* EXPECT error 8:8 'TrafficState.GREEN' is not IEC 61131-3; write 'TrafficState#GREEN' (or 'GREEN') *)
TYPE TrafficState : (RED, GREEN); END_TYPE
PROGRAM P
  VAR
    s : TrafficState;
    b : BOOL;
  END_VAR
  s := TrafficState.GREEN;
  b := s = GREEN;
END_PROGRAM
