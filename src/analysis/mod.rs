//! Analyses: critical speeds with strain energy, critical speed map, damped eigenvalues, Campbell diagram.
