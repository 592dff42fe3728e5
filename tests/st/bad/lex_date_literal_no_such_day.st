(* EXPECT error 5:17 invalid date literal 'D#2024-02-30': the day must be 1..29 in 2024-02 *)
(* EXPECT error 6:16 invalid time-of-day literal 'TOD#25:00:00': the hour must be 0..23 *)
PROGRAM P
  VAR
    a : DATE := D#2024-02-30;
    b : TOD := TOD#25:00:00;
  END_VAR
END_PROGRAM
