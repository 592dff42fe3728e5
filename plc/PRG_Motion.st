(* ===========================================================================
   PRG_Motion - the motion program (MotionTask, 1 ms, highest priority;
   thesis ch. 4: one program, no SFC).  Each cycle:
     1. copy the latched I/O image (CiA 402 TxPDOs, e-stop) into the drive
        structures;
     2. map the host commands (HMI, fig. 4-8: system start, return to origin
        / homing, manual jog, automatic, stop, reset) onto the PLCopen
        blocks; FB_GroupStop is called after the motion blocks so that a
        stop and a move in the same cycle end with the stop;
     3. run the group kernel FB_DeltaGroup (drives, fig. 4-6 state machine,
        controllers, safety stage);
     4. write the RxPDOs (controlword, modes, target torque, touch probe),
        the plan request for the planning task and the host status.
   The configuration of the group (G_Config) is set at the first cycle
   (F_GroupConfigThesis) unless the host or an init step filled it before
   (G_ConfigSet).  Jogging needs a live host heartbeat once the host has
   started sending one (dead-man: G_HostAlive from PRG_Planning).
   =========================================================================== *)
PROGRAM PRG_Motion
VAR_EXTERNAL
    G_Drive1Statusword : WORD;   G_Drive1ModesDisplay : SINT;  G_Drive1Position : DINT;
    G_Drive1Velocity : DINT;     G_Drive1TorqueActual : INT;   G_Drive1ErrorCode : WORD;
    G_Drive1DigitalInputs : DWORD;  G_Drive1ProbeStatus : WORD;  G_Drive1ProbePosition : DINT;
    G_Drive2Statusword : WORD;   G_Drive2ModesDisplay : SINT;  G_Drive2Position : DINT;
    G_Drive2Velocity : DINT;     G_Drive2TorqueActual : INT;   G_Drive2ErrorCode : WORD;
    G_Drive2DigitalInputs : DWORD;  G_Drive2ProbeStatus : WORD;  G_Drive2ProbePosition : DINT;
    G_Drive3Statusword : WORD;   G_Drive3ModesDisplay : SINT;  G_Drive3Position : DINT;
    G_Drive3Velocity : DINT;     G_Drive3TorqueActual : INT;   G_Drive3ErrorCode : WORD;
    G_Drive3DigitalInputs : DWORD;  G_Drive3ProbeStatus : WORD;  G_Drive3ProbePosition : DINT;
    G_EStopOk : BOOL;
    G_Drive1Controlword : WORD;  G_Drive1Modes : SINT;  G_Drive1TargetTorque : INT;  G_Drive1ProbeFunction : WORD;
    G_Drive2Controlword : WORD;  G_Drive2Modes : SINT;  G_Drive2TargetTorque : INT;  G_Drive2ProbeFunction : WORD;
    G_Drive3Controlword : WORD;  G_Drive3Modes : SINT;  G_Drive3TargetTorque : INT;  G_Drive3ProbeFunction : WORD;
    G_Config      : ST_GroupConfig;
    G_ConfigSet   : BOOL;
    G_HostCmd     : ST_HostCommand;
    G_HostStatus  : ST_HostStatus;
    G_HostAlive   : BOOL;
    G_PlanRequest : ST_PlanRequest;
    G_PlanResult  : ST_PlanResult;
    G_Retain      : ST_RetainData;
END_VAR
VAR
    Group  : ST_AxesGroup;      (* the axes group *)
    Kernel : FB_DeltaGroup;     (* group kernel *)
    Power  : FB_GroupPower;     (* system start *)
    Home   : FB_GroupHome;      (* homing / return to origin *)
    MoveCmd : FB_MovePickPlace;  (* automatic *)
    JogCmd  : FB_Jog;            (* manual *)
    Stop   : FB_GroupStop;      (* controlled stop *)
    Reset  : FB_GroupReset;     (* fault reset *)
    In1, In2, In3 : ST_Cia402In;  (* TxPDOs *)
    Init   : BOOL;              (* configuration applied, - *)
    Cycles : UDINT;             (* cycles run, - *)
    LastCmdError : E_MotionError;  (* last error of a host command, - *)
    MoveBusyPrev : BOOL;        (* Move.Busy of the previous cycle, - *)
    LastCyclesDone : DINT;      (* Group.CyclesDone of the previous cycle, - *)
END_VAR

IF NOT Init THEN
    IF NOT G_ConfigSet THEN
        G_Config := F_GroupConfigThesis(0.001);
        G_ConfigSet := TRUE;
    END_IF;
    Group.Config := G_Config;
    (* Warm restart: the taught points and parameters are back (the host may overwrite them). *)
    IF G_Retain.Taught THEN
        G_HostCmd.P1 := G_Retain.P1;
        G_HostCmd.P2 := G_Retain.P2;
        G_HostCmd.Height := G_Retain.Height;
        G_HostCmd.MotionTime := G_Retain.MotionTime;
        G_HostCmd.Dwell := G_Retain.Dwell;
        G_HostCmd.Cycles := G_Retain.Cycles;
    END_IF;
    Init := TRUE;
END_IF;
Cycles := Cycles + 1;

(* 1. inputs *)
In1.Statusword := G_Drive1Statusword;  In1.ModesDisplay := G_Drive1ModesDisplay;
In1.PositionActual := G_Drive1Position;  In1.VelocityActual := G_Drive1Velocity;
In1.TorqueActual := G_Drive1TorqueActual;  In1.ErrorCode := G_Drive1ErrorCode;
In1.DigitalInputs := G_Drive1DigitalInputs;  In1.TouchProbeStatus := G_Drive1ProbeStatus;
In1.TouchProbePos := G_Drive1ProbePosition;
In2.Statusword := G_Drive2Statusword;  In2.ModesDisplay := G_Drive2ModesDisplay;
In2.PositionActual := G_Drive2Position;  In2.VelocityActual := G_Drive2Velocity;
In2.TorqueActual := G_Drive2TorqueActual;  In2.ErrorCode := G_Drive2ErrorCode;
In2.DigitalInputs := G_Drive2DigitalInputs;  In2.TouchProbeStatus := G_Drive2ProbeStatus;
In2.TouchProbePos := G_Drive2ProbePosition;
In3.Statusword := G_Drive3Statusword;  In3.ModesDisplay := G_Drive3ModesDisplay;
In3.PositionActual := G_Drive3Position;  In3.VelocityActual := G_Drive3Velocity;
In3.TorqueActual := G_Drive3TorqueActual;  In3.ErrorCode := G_Drive3ErrorCode;
In3.DigitalInputs := G_Drive3DigitalInputs;  In3.TouchProbeStatus := G_Drive3ProbeStatus;
In3.TouchProbePos := G_Drive3ProbePosition;

(* 2. host commands -> PLCopen blocks *)
Power(AxesGroup := Group, Enable := G_HostCmd.Power);
Home(AxesGroup := Group, Execute := G_HostCmd.Home, ForceSearch := G_HostCmd.ForceSearch);
MoveCmd(AxesGroup := Group, Execute := G_HostCmd.Auto, P1 := G_HostCmd.P1, P2 := G_HostCmd.P2,
     Height := G_HostCmd.Height, MotionTime := G_HostCmd.MotionTime, Dwell := G_HostCmd.Dwell,
     Cycles := G_HostCmd.Cycles);
JogCmd(AxesGroup := Group, Execute := G_HostCmd.Jog AND (G_HostAlive OR (G_HostCmd.Heartbeat = 0)),
       Mode := G_HostCmd.JogMode, Axis := G_HostCmd.JogAxis, Velocity := G_HostCmd.JogVelocity);
Stop(AxesGroup := Group, Execute := G_HostCmd.Stop, StopTime := G_HostCmd.StopTime);
Reset(AxesGroup := Group, Execute := G_HostCmd.Reset);
IF Home.Error THEN
    LastCmdError := Home.ErrorID;
ELSIF MoveCmd.Error THEN
    LastCmdError := MoveCmd.ErrorID;
ELSIF JogCmd.Error THEN
    LastCmdError := JogCmd.ErrorID;
ELSIF Stop.Error THEN
    LastCmdError := Stop.ErrorID;
ELSIF Reset.Error THEN
    LastCmdError := Reset.ErrorID;
END_IF;

(* 3. group kernel *)
Kernel(Group := Group, EStopOk := G_EStopOk, In1 := In1, In2 := In2, In3 := In3, PlanResult := G_PlanResult);

(* 4. outputs *)
G_Drive1Controlword := Kernel.Out1.Controlword;  G_Drive1Modes := Kernel.Out1.ModesOfOperation;
G_Drive1TargetTorque := Kernel.Out1.TargetTorque;  G_Drive1ProbeFunction := Kernel.Out1.TouchProbeFunction;
G_Drive2Controlword := Kernel.Out2.Controlword;  G_Drive2Modes := Kernel.Out2.ModesOfOperation;
G_Drive2TargetTorque := Kernel.Out2.TargetTorque;  G_Drive2ProbeFunction := Kernel.Out2.TouchProbeFunction;
G_Drive3Controlword := Kernel.Out3.Controlword;  G_Drive3Modes := Kernel.Out3.ModesOfOperation;
G_Drive3TargetTorque := Kernel.Out3.TargetTorque;  G_Drive3ProbeFunction := Kernel.Out3.TouchProbeFunction;
G_PlanRequest := Kernel.PlanRequest;

G_HostStatus.State := Group.State;
G_HostStatus.Phase := Group.Phase;
G_HostStatus.PowerOn := Group.PowerOn;
G_HostStatus.Homed := Group.Homed;
G_HostStatus.Ready := Group.Ready;
G_HostStatus.ErrorID := Group.ErrorID;
G_HostStatus.CmdErrorID := LastCmdError;
G_HostStatus.EStop := Group.EStop;
G_HostStatus.Pos := Group.Pos;
G_HostStatus.CmdPos := Group.CmdPos;
G_HostStatus.Q := Group.Q;
G_HostStatus.Torque := Group.Torque;
G_HostStatus.DriveState1 := F_Cia402State(In1.Statusword);
G_HostStatus.DriveState2 := F_Cia402State(In2.Statusword);
G_HostStatus.DriveState3 := F_Cia402State(In3.Statusword);
G_HostStatus.CyclesDone := Group.CyclesDone;
G_HostStatus.PlanAf := Group.PlanAf;
G_HostStatus.PlanT := Group.PlanT;
G_HostStatus.MotionCycles := Cycles;
G_HostStatus.HostAlive := G_HostAlive;

(* 5. retained data: the parameters of an accepted automatic command, picks, operating time *)
IF MoveCmd.Busy AND NOT MoveBusyPrev THEN
    G_Retain.P1 := G_HostCmd.P1;
    G_Retain.P2 := G_HostCmd.P2;
    G_Retain.Height := G_HostCmd.Height;
    G_Retain.MotionTime := G_HostCmd.MotionTime;
    G_Retain.Dwell := G_HostCmd.Dwell;
    G_Retain.Cycles := G_HostCmd.Cycles;
    G_Retain.Taught := TRUE;
END_IF;
MoveBusyPrev := MoveCmd.Busy;
IF Group.CyclesDone > LastCyclesDone THEN
    G_Retain.TotalPicks := G_Retain.TotalPicks + DINT_TO_UDINT(Group.CyclesDone - LastCyclesDone);
END_IF;
LastCyclesDone := Group.CyclesDone;
IF Group.PowerOn THEN
    G_Retain.OperatingTime := G_Retain.OperatingTime + T#1ms;  (* the MotionTask interval *)
END_IF;
END_PROGRAM
