//! FMI 2.0 and FMI 3.0 Co-Simulation adapters: C exports, variable table, state machine. No physics here: the
//! oil-temperature law, the input lines and the running outputs are the transient layer's.
//!
//! - `variables`: the declarative variable table (drives get/set, the XML and the docs);
//! - `model_description`: modelDescription.xml and the GUID;
//! - `documentation`: documentation/index.html and docs/fmu.md;
//! - `instance`: instance state, state machine (life cycle, steps, FMU states);
//! - `access`: fmi2Get* / fmi2Set* through the variable table;
//! - `parameters`: parameter values and their mapping onto the `RotorModel`;
//! - `fmu_state`: saved and serialized FMU states;
//! - `exports`: the 34 `fmi2*` C functions;
//! - `bindings`: C types generated from include/fmi2_turborotor.h;
//! - `fmi3`: the FMI 3.0 exports and model description over the same instance and table;
//! - `c_api`: the C boundary both standards' exports share (handles, guard, arrays, states).

pub mod access;
pub mod bindings;
pub mod c_api;
pub mod documentation;
pub mod error;
pub mod exports;
pub mod fmi3;
pub mod fmu_state;
pub mod instance;
pub mod logging;
pub mod model_description;
pub mod parameters;
pub mod resource_uri;
pub mod variables;
