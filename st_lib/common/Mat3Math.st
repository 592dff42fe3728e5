(* ===========================================================================
   Mat3Math.st - small helpers on ST_Mat3 (M[row, column]) and T_Joint3.
   Units follow the arguments.
   =========================================================================== *)

(* F_Mat3MulVec - M * V *)
FUNCTION F_Mat3MulVec : ST_Vec3
VAR_INPUT
    A : ST_Mat3;  (* matrix *)
    V : ST_Vec3;  (* vector *)
END_VAR
VAR
    Res : ST_Vec3;
END_VAR
Res.X := A.M[1, 1] * V.X + A.M[1, 2] * V.Y + A.M[1, 3] * V.Z;
Res.Y := A.M[2, 1] * V.X + A.M[2, 2] * V.Y + A.M[2, 3] * V.Z;
Res.Z := A.M[3, 1] * V.X + A.M[3, 2] * V.Y + A.M[3, 3] * V.Z;
F_Mat3MulVec := Res;
END_FUNCTION

(* F_Mat3TMulVec - transpose(M) * V *)
FUNCTION F_Mat3TMulVec : ST_Vec3
VAR_INPUT
    A : ST_Mat3;  (* matrix (used transposed) *)
    V : ST_Vec3;  (* vector *)
END_VAR
VAR
    Res : ST_Vec3;
END_VAR
Res.X := A.M[1, 1] * V.X + A.M[2, 1] * V.Y + A.M[3, 1] * V.Z;
Res.Y := A.M[1, 2] * V.X + A.M[2, 2] * V.Y + A.M[3, 2] * V.Z;
Res.Z := A.M[1, 3] * V.X + A.M[2, 3] * V.Y + A.M[3, 3] * V.Z;
F_Mat3TMulVec := Res;
END_FUNCTION

(* F_Mat3MulJoint - M * Q for a joint triple, returned as ST_Vec3
   (X, Y, Z = rows 1, 2, 3), e.g. Xdot = J * qdot *)
FUNCTION F_Mat3MulJoint : ST_Vec3
VAR_INPUT
    A : ST_Mat3;   (* matrix *)
    Q : T_Joint3;  (* joint triple *)
END_VAR
VAR
    Res : ST_Vec3;
END_VAR
Res.X := A.M[1, 1] * Q[1] + A.M[1, 2] * Q[2] + A.M[1, 3] * Q[3];
Res.Y := A.M[2, 1] * Q[1] + A.M[2, 2] * Q[2] + A.M[2, 3] * Q[3];
Res.Z := A.M[3, 1] * Q[1] + A.M[3, 2] * Q[2] + A.M[3, 3] * Q[3];
F_Mat3MulJoint := Res;
END_FUNCTION

(* F_Mat3Mul - A * B *)
FUNCTION F_Mat3Mul : ST_Mat3
VAR_INPUT
    A : ST_Mat3;  (* left factor *)
    B : ST_Mat3;  (* right factor *)
END_VAR
VAR
    Res : ST_Mat3;
    I : INT;  (* row *)
    K : INT;  (* column *)
END_VAR
FOR I := 1 TO 3 DO
    FOR K := 1 TO 3 DO
        Res.M[I, K] := A.M[I, 1] * B.M[1, K] + A.M[I, 2] * B.M[2, K] + A.M[I, 3] * B.M[3, K];
    END_FOR;
END_FOR;
F_Mat3Mul := Res;
END_FUNCTION

(* F_Mat3Transpose - transpose(A) *)
FUNCTION F_Mat3Transpose : ST_Mat3
VAR_INPUT
    A : ST_Mat3;  (* matrix *)
END_VAR
VAR
    Res : ST_Mat3;
    I : INT;  (* row *)
    K : INT;  (* column *)
END_VAR
FOR I := 1 TO 3 DO
    FOR K := 1 TO 3 DO
        Res.M[I, K] := A.M[K, I];
    END_FOR;
END_FOR;
F_Mat3Transpose := Res;
END_FUNCTION

(* F_Mat3Det - determinant of A *)
FUNCTION F_Mat3Det : LREAL
VAR_INPUT
    A : ST_Mat3;  (* matrix *)
END_VAR
F_Mat3Det := A.M[1, 1] * (A.M[2, 2] * A.M[3, 3] - A.M[2, 3] * A.M[3, 2])
           - A.M[1, 2] * (A.M[2, 1] * A.M[3, 3] - A.M[2, 3] * A.M[3, 1])
           + A.M[1, 3] * (A.M[2, 1] * A.M[3, 2] - A.M[2, 2] * A.M[3, 1]);
END_FUNCTION

(* F_Mat3Inverse - inverse of A by the adjugate.  Error = KinSingular (and a
   zero Inv) when NOT (ABS(det) > MinAbsDet), which also catches NaN. *)
FUNCTION F_Mat3Inverse : ST_Mat3InvResult
VAR_INPUT
    A         : ST_Mat3;  (* matrix *)
    MinAbsDet : LREAL;    (* smallest accepted ABS(det), unit of det(A) *)
END_VAR
VAR
    Res : ST_Mat3InvResult;
    C11, C12, C13 : LREAL;  (* cofactors of row 1 *)
    InvDet : LREAL;         (* 1/det *)
END_VAR
C11 := A.M[2, 2] * A.M[3, 3] - A.M[2, 3] * A.M[3, 2];
C12 := A.M[2, 3] * A.M[3, 1] - A.M[2, 1] * A.M[3, 3];
C13 := A.M[2, 1] * A.M[3, 2] - A.M[2, 2] * A.M[3, 1];
Res.Det := A.M[1, 1] * C11 + A.M[1, 2] * C12 + A.M[1, 3] * C13;
IF NOT (ABS(Res.Det) > MinAbsDet) THEN
    Res.Error := KinSingular;
    F_Mat3Inverse := Res;
    RETURN;
END_IF;
InvDet := 1.0 / Res.Det;
Res.Inv.M[1, 1] := C11 * InvDet;
Res.Inv.M[2, 1] := C12 * InvDet;
Res.Inv.M[3, 1] := C13 * InvDet;
Res.Inv.M[1, 2] := (A.M[1, 3] * A.M[3, 2] - A.M[1, 2] * A.M[3, 3]) * InvDet;
Res.Inv.M[2, 2] := (A.M[1, 1] * A.M[3, 3] - A.M[1, 3] * A.M[3, 1]) * InvDet;
Res.Inv.M[3, 2] := (A.M[1, 2] * A.M[3, 1] - A.M[1, 1] * A.M[3, 2]) * InvDet;
Res.Inv.M[1, 3] := (A.M[1, 2] * A.M[2, 3] - A.M[1, 3] * A.M[2, 2]) * InvDet;
Res.Inv.M[2, 3] := (A.M[1, 3] * A.M[2, 1] - A.M[1, 1] * A.M[2, 3]) * InvDet;
Res.Inv.M[3, 3] := (A.M[1, 1] * A.M[2, 2] - A.M[1, 2] * A.M[2, 1]) * InvDet;
Res.Error := KinOk;
F_Mat3Inverse := Res;
END_FUNCTION

(* F_Mat3Solve - solves A * X = V by Cramer's rule.  Error = KinSingular (and a
   zero solution) when NOT (ABS(det) > MinAbsDet). *)
FUNCTION F_Mat3Solve : ST_Vec3Result
VAR_INPUT
    A         : ST_Mat3;  (* matrix *)
    V         : ST_Vec3;  (* right-hand side *)
    MinAbsDet : LREAL;    (* smallest accepted ABS(det), unit of det(A) *)
END_VAR
VAR
    Res : ST_Vec3Result;
    Det : LREAL;     (* det(A) *)
    InvDet : LREAL;  (* 1/det *)
    C11, C12, C13 : LREAL;  (* cofactors of row 1 *)
END_VAR
C11 := A.M[2, 2] * A.M[3, 3] - A.M[2, 3] * A.M[3, 2];
C12 := A.M[2, 3] * A.M[3, 1] - A.M[2, 1] * A.M[3, 3];
C13 := A.M[2, 1] * A.M[3, 2] - A.M[2, 2] * A.M[3, 1];
Det := A.M[1, 1] * C11 + A.M[1, 2] * C12 + A.M[1, 3] * C13;
IF NOT (ABS(Det) > MinAbsDet) THEN
    Res.Error := KinSingular;
    F_Mat3Solve := Res;
    RETURN;
END_IF;
InvDet := 1.0 / Det;
(* X = adj(A) * V / det *)
Res.V.X := (C11 * V.X
          + (A.M[1, 3] * A.M[3, 2] - A.M[1, 2] * A.M[3, 3]) * V.Y
          + (A.M[1, 2] * A.M[2, 3] - A.M[1, 3] * A.M[2, 2]) * V.Z) * InvDet;
Res.V.Y := (C12 * V.X
          + (A.M[1, 1] * A.M[3, 3] - A.M[1, 3] * A.M[3, 1]) * V.Y
          + (A.M[1, 3] * A.M[2, 1] - A.M[1, 1] * A.M[2, 3]) * V.Z) * InvDet;
Res.V.Z := (C13 * V.X
          + (A.M[1, 2] * A.M[3, 1] - A.M[1, 1] * A.M[3, 2]) * V.Y
          + (A.M[1, 1] * A.M[2, 2] - A.M[1, 2] * A.M[2, 1]) * V.Z) * InvDet;
Res.Error := KinOk;
F_Mat3Solve := Res;
END_FUNCTION

(* F_Mat3Identity - 3x3 identity *)
FUNCTION F_Mat3Identity : ST_Mat3
VAR_INPUT
    Diagonal : LREAL;  (* value on the diagonal (1.0 for the identity) *)
END_VAR
VAR
    Res : ST_Mat3;
END_VAR
Res.M[1, 1] := Diagonal;
Res.M[2, 2] := Diagonal;
Res.M[3, 3] := Diagonal;
F_Mat3Identity := Res;
END_FUNCTION
