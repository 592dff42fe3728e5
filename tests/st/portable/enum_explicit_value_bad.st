(* EXPECT warning 2:26 enumeration value 'CodeOk' with an explicit value *) (* EXPECT warning 2:42 enumeration value 'CodeFault' with an explicit value *)
TYPE E_Code : (CodeOk := 0, CodeFault := 7); END_TYPE
