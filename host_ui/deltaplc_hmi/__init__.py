"""deltaplc web HMI: the gateway between LCM (the soft PLC's host interface, lcmtypes/) and browsers."""
