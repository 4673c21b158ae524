//! The rotor-bearing system: FE rotor + bearings + unbalance + Alford + gravity as a nonlinear state-space model.
