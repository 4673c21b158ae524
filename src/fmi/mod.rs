//! FMI 2.0 Co-Simulation adapter: C exports, variable table, state machine. No physics here.
