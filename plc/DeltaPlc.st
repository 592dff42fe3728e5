(* ===========================================================================
   DeltaPlc.st - the CONFIGURATION of the deltaplc controller: one RESOURCE,
   the 1 ms MotionTask (highest priority, PRG_Motion) and the 10 ms
   PlanningTask (PRG_Planning), and the global variable lists: the I/O
   image of the three CiA 402 drives (AT-located, CODESYS addressing: the
   number after %IW / %ID counts words / double words, %IX is byte.bit;
   map in plc/README.md), the e-stop input, and the variables the host and
   the two tasks exchange.  An all-zero output image is the safe state
   (controlword 0 = disable voltage, target torque 0).
   =========================================================================== *)
CONFIGURATION C_DeltaPlc
    VAR_GLOBAL
        (* ---- drive 1 TxPDO (input bytes 0..31) ---- *)
        G_Drive1Statusword    AT %IW0  : WORD;   (* 0x6041 statusword *)
        G_Drive1ModesDisplay  AT %IB2  : SINT;   (* 0x6061 modes of operation display *)
        G_Drive1Position      AT %ID1  : DINT;   (* 0x6064 position actual value, counts *)
        G_Drive1Velocity      AT %ID2  : DINT;   (* 0x606C velocity actual value, counts/s *)
        G_Drive1TorqueActual  AT %IW6  : INT;    (* 0x6077 torque actual value, per mille *)
        G_Drive1ErrorCode     AT %IW7  : WORD;   (* 0x603F error code *)
        G_Drive1DigitalInputs AT %ID4  : DWORD;  (* 0x60FD digital inputs *)
        G_Drive1ProbeStatus   AT %IW10 : WORD;   (* 0x60B9 touch probe status *)
        G_Drive1ProbePosition AT %ID6  : DINT;   (* 0x60BA touch probe 1 position, counts *)
        (* ---- drive 2 TxPDO (input bytes 32..63) ---- *)
        G_Drive2Statusword    AT %IW16 : WORD;
        G_Drive2ModesDisplay  AT %IB34 : SINT;
        G_Drive2Position      AT %ID9  : DINT;
        G_Drive2Velocity      AT %ID10 : DINT;
        G_Drive2TorqueActual  AT %IW22 : INT;
        G_Drive2ErrorCode     AT %IW23 : WORD;
        G_Drive2DigitalInputs AT %ID12 : DWORD;
        G_Drive2ProbeStatus   AT %IW26 : WORD;
        G_Drive2ProbePosition AT %ID14 : DINT;
        (* ---- drive 3 TxPDO (input bytes 64..95) ---- *)
        G_Drive3Statusword    AT %IW32 : WORD;
        G_Drive3ModesDisplay  AT %IB66 : SINT;
        G_Drive3Position      AT %ID17 : DINT;
        G_Drive3Velocity      AT %ID18 : DINT;
        G_Drive3TorqueActual  AT %IW38 : INT;
        G_Drive3ErrorCode     AT %IW39 : WORD;
        G_Drive3DigitalInputs AT %ID20 : DWORD;
        G_Drive3ProbeStatus   AT %IW42 : WORD;
        G_Drive3ProbePosition AT %ID22 : DINT;
        (* ---- safety input (byte 96) ---- *)
        G_EStopOk             AT %IX96.0 : BOOL; (* e-stop circuit closed (TRUE = not pressed) *)
        (* ---- drive 1 RxPDO (output bytes 0..15) ---- *)
        G_Drive1Controlword   AT %QW0  : WORD;   (* 0x6040 controlword *)
        G_Drive1Modes         AT %QB2  : SINT;   (* 0x6060 modes of operation (10 = CST) *)
        G_Drive1TargetTorque  AT %QW2  : INT;    (* 0x6071 target torque, per mille *)
        G_Drive1ProbeFunction AT %QW3  : WORD;   (* 0x60B8 touch probe function *)
        (* ---- drive 2 RxPDO (output bytes 16..31) ---- *)
        G_Drive2Controlword   AT %QW8  : WORD;
        G_Drive2Modes         AT %QB18 : SINT;
        G_Drive2TargetTorque  AT %QW10 : INT;
        G_Drive2ProbeFunction AT %QW11 : WORD;
        (* ---- drive 3 RxPDO (output bytes 32..47) ---- *)
        G_Drive3Controlword   AT %QW16 : WORD;
        G_Drive3Modes         AT %QB34 : SINT;
        G_Drive3TargetTorque  AT %QW18 : INT;
        G_Drive3ProbeFunction AT %QW19 : WORD;
        (* ---- host exchange (online variable access) ---- *)
        G_HostCmd     : ST_HostCommand;  (* written by the host *)
        G_HostStatus  : ST_HostStatus;   (* written by PRG_Motion *)
        G_HostAlive   : BOOL;            (* written by PRG_Planning *)
        (* ---- configuration and task exchange ---- *)
        G_Config      : ST_GroupConfig;  (* set by PRG_Motion at its first cycle unless G_ConfigSet *)
        G_ConfigSet   : BOOL;            (* G_Config filled, - *)
        G_PlanRequest : ST_PlanRequest;  (* PRG_Motion -> PRG_Planning *)
        G_PlanResult  : ST_PlanResult;   (* PRG_Planning -> PRG_Motion *)
    END_VAR
    VAR_GLOBAL RETAIN
        G_Retain      : ST_RetainData;   (* taught points, host parameters, picks, operating time *)
    END_VAR

    RESOURCE R_Controller ON PLC
        TASK MotionTask(INTERVAL := T#1ms, PRIORITY := 0);      (* control and trajectory, thesis ch. 4 *)
        TASK PlanningTask(INTERVAL := T#10ms, PRIORITY := 10);  (* planning and communication *)
        PROGRAM Motion WITH MotionTask : PRG_Motion;
        PROGRAM Planning WITH PlanningTask : PRG_Planning;
    END_RESOURCE
END_CONFIGURATION
