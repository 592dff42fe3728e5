(* EXPECT error 9:21 invalid operands to '+': 'DATE' and 'TIME' *)
(* EXPECT error 10:21 argument of 'ADD_TOD_TIME' must be a TIME_OF_DAY, found 'DT' *)
(* EXPECT error 11:16 cannot convert 'TIME' to 'DATE' *)
PROGRAM P
  VAR
    d : DATE;
    t : TOD;
  END_VAR
  d := D#2024-01-01 + T#1s;
  t := ADD_TOD_TIME(DT#2024-01-01-00:00:00, T#1s);
  d := TO_DATE(T#1s);
END_PROGRAM
