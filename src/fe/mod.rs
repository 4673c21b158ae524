//! Finite-element rotor: Timoshenko shaft elements, rigid disks, assembly of M, K, G with a DOF map.
