//! The FMU's documentation, generated from the variable table: `documentation/index.html` inside
//! the FMU and `docs/fmu.md` in the repository.

use super::fmi3::{self, BOOLEAN_OFFSET, STRING_OFFSET};
use super::model_description::{number, DEFAULT_EXPERIMENT, MODEL_IDENTIFIER};
use super::variables::{BaseType, Causality, Start, Variable, VARIABLES};

/// Path of the committed Markdown copy, relative to the repository root.
pub const MARKDOWN_PATH: &str = "docs/fmu.md";

fn causality(v: &Variable) -> &'static str {
    match v.causality {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculated parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Independent => "independent",
    }
}

fn unit(v: &Variable) -> String {
    match (v.base_type, v.quantity) {
        (BaseType::Real, Some(q)) => match q.display_unit() {
            Some(d) => format!("{} (display {d})", q.unit()),
            None => q.unit().to_string(),
        },
        (BaseType::Boolean, _) => "Boolean".into(),
        (BaseType::String, _) => "String".into(),
        _ => String::new(),
    }
}

fn start(v: &Variable) -> String {
    match v.start {
        Start::None => String::new(),
        Start::Real(x) => number(x),
        Start::Boolean(b) => b.to_string(),
        Start::String(s) => format!("\"{s}\""),
    }
}

fn range(v: &Variable) -> String {
    match (v.min, v.max) {
        (Some(lo), Some(hi)) if v.open_interval => format!("({}, {})", number(lo), number(hi)),
        (Some(lo), Some(hi)) => format!("[{}, {}]", number(lo), number(hi)),
        _ => String::new(),
    }
}

const OVERVIEW: &str =
    "TurboRotor simulates the lateral rotor dynamics of an automotive turbocharger \
on two floating-bush (full-floating ring) bearings: a Timoshenko finite-element rotor with \
gyroscopics, nonlinear inner and outer oil films, unbalance and Alford aerodynamic cross-coupling. \
The FMU comes as an FMI 2.0 Co-Simulation FMU (TurboRotor.fmu) and as an FMI 3.0 Co-Simulation \
FMU (TurboRotor-fmi3.fmu), both with the same shared library and variables: the master prescribes the shaft speed, or in free-shaft \
mode the turbine and compressor torques from which the FMU's own speed follows; the FMU integrates \
the rotor-bearing system over each communication step with its own error-controlled integrator \
and reports the motion of five probe stations and the state of both bearings.";

const MODEL_NOTES: &str = "The default rotor is the reference turbocharger in \
resources/reference-turbo.toml. Another model (TOML or JSON, every quantity with its unit) can be \
given with the string parameter model_file (absolute, or relative to the resources directory); \
it must have exactly two floating-bush bearings (bearing 1 in axial order = compressor_bearing, \
bearing 2 = turbine_bearing) and at least five probes (the first five are probe[1..5]). \
The rotor runs as its model file says: every parameter that mirrors a setting of the file keeps \
the file's value at its start value, and changes it only when set. ring_speed_ratio 0 keeps the \
ring speed of the file (its ratio, or its torque balance), a ratio in (0, 1] prescribes one; \
ring_torque_balance true makes the ring spin a torque-balance state (ring_speed_ratio must then \
be 0); seized true seizes the ring (false keeps the file's flag, so a ring the file seizes stays \
seized); a clearance of 0 keeps the file's; phase_shift adds to the file's unbalance phase. The \
calculated parameters *.in_effect.* report the settings the rotor runs with, readable from \
initialization mode on. alford_scale and unbalance_scale multiply the model's Alford \
stiffnesses and unbalances. All parameters are fixed: set them before \
fmi2ExitInitializationMode. The solver uses the smaller of solver.relative_tolerance and the \
tolerance given in fmi2SetupExperiment; with a seized bush it is Rosenbrock 4(3) at that \
tolerance or 1e-4, whichever is smaller (the accuracy of the default method does not hold \
there).";

const RUNNING_NOTES: &str = "Running outputs. After every accepted integrator step (steps are \
at most 0.1 ms or 1/12 revolution long; the communication points are the only forced landings, \
so the FMU integrates with the library's own step sequence) the probe positions and velocities \
are resampled by cubic Hermite interpolation onto a uniform grid (outputs.sample_interval, \
default 20 us) and kept over the trailing window outputs.pp_window (default 20 ms); the outputs \
show the window at the end of each fmi2DoStep. probe[k].pp_x and pp_y are max - min over the window (over the samples so far \
while the first window fills); probe[k].orbit_diameter is the largest extent over 12 directions \
(at most 0.86 % below the true largest distance between two orbit points). whirl.* analyse \
z = x + i y at probe 1 (the compressor end) once a full window is sampled, refreshed at the end \
of the first fmi2DoStep after a quarter window of new samples: Hann window, zero-padded FFT, peak refined on the windowed DTFT; the band is 0.05 to 0.95 of the \
running speed, kept two Hann lobe half-widths (2 / window) clear of 0 Hz and of the synchronous \
line, forward whirl only. Convention: whirl.frequency = whirl.frequency_ratio = 0 when the \
strongest local maximum in the band is below outputs.whirl_threshold x the 1x amplitude or below \
1 nm (whirl.amplitude still shows it). Oil inputs: oil.viscosity_scale multiplies every film \
viscosity. oil.supply_temperature acts only when the model file has an [oil]: a film given by a \
temperature T is taken to run at T + (supply - 90 degC) (its rise over the 90 degC nominal supply \
is kept) and gets the Walther viscosity there; a film given by a viscosity is scaled by \
mu(supply) / mu(90 degC). The viscosities change in place at the next fmi2DoStep (nothing is \
rebuilt). Out-of-range or NaN inputs are refused by fmi2SetReal with fmi2Error and a message \
naming the variable, the value and the range.";

const INPUT_DERIVATIVE_NOTES: &str = "Input derivatives (canInterpolateInputs=\"true\"). \
fmi2SetRealInputDerivatives gives the first time derivative (order 1) of the continuous inputs \
shaft.speed, oil.supply_temperature, oil.viscosity_scale, turbine.torque and compressor.torque. \
What the FMI 2.0.x standard fixes \
(section 4.2.1 of the Co-Simulation chapter, and the canInterpolateInputs attribute in 4.3.1): \
order 1 is the first derivative and order 0 is not allowed; the call has the same restrictions \
as fmi2SetReal; values and derivatives refer to the start of the communication step (the input \
is extrapolated from the communication point over the step); canInterpolateInputs=\"true\" says \
that the call has an effect. The standard leaves open how long a derivative applies, whether \
fmi2SetReal clears it and up to which order a slave must take derivatives (the FMI project's \
issue tracker, modelica/fmi-standard issues 345 and 622, notes that a slave may drop orders it \
does not use and proposes that a value set by a setter stays until the next call for the same \
variable, derivatives included). This FMU follows that: a \
derivative stays in effect until it is set again (also over steps without new fmi2SetReal), until \
fmi2Reset (which sets every derivative to 0) or until an FMU state saved with another derivative \
is restored (saved and serialized states carry the derivatives); fmi2SetReal moves the start of \
the line and keeps its slope. Over a step from t0 the input is u(t0) + du (t - t0), clamped to the \
input's range; its value at the end of the step becomes the input's value (fmi2GetReal returns \
it), so steps without new values continue one straight line. The shaft speed ramps exactly \
inside the step (the integrator sees the linear speed and its constant rate, so the rotor angle \
shaft.angle grows by u0 h + du h^2 / 2); if the line leaves [0, 50000] rad/s the speed is held at \
the bound from the crossing on and fmi2DoStep returns fmi2Warning with a logged message. The oil \
inputs change the film viscosities piecewise: while an oil input ramps, the step is integrated \
in pieces of at most 0.1 ms or 1/12 revolution, each at the viscosity of its midpoint. Orders >= 2 are accepted and ignored \
(fmi2Warning, logged; the extrapolation is linear). Derivatives of variables that are not inputs, \
orders < 1, NaN or infinite values and unknown value references give fmi2Error with a logged \
message naming the variable (or the unknown value reference), and the call changes nothing.";

const FREE_SHAFT_NOTES: &str = "Free-shaft mode (free_shaft = true; default false, the speed \
prescribed by shaft.speed). The shaft speed is a state of the FMU that starts at shaft.start_speed \
and follows the spin torque balance I_p dOmega/dt = turbine.torque - compressor.torque - T_bearings \
- T_rubs, where I_p is shaft.polar_moment (the shaft's rho J L and the disks' polar inertias in \
full, independent of a disk's gyroscopic factor, which scales only the gyroscopic moments of the \
lateral motion), T_bearings the drag of each bearing's inner film on its journal (the rings \
spinning as the model and the ring parameters say: prescribed ratio, torque balance or seized) and \
T_rubs the friction torques of the wheel-tip rubs. Each step is integrated in pieces of at most \
0.1 ms or 1/12 revolution: over a piece the rotor runs on the speed ramp the balance gives, with \
the speed-change terms of the unbalance and gyroscopic forces, and the loss torque enters by the \
trapezoidal rule (the angular momentum follows it exactly; the speed lags it by a carried \
correction of about 1e-3 rad/s, part of the FMU state). The torques are held over a communication \
step or extrapolated with their derivatives (fmi2SetRealInputDerivatives) and must stay within \
+-1000 N m. Outputs: shaft.running_speed (the speed the rotor runs at, in either mode), \
shaft.acceleration, shaft.net_torque (= I_p x acceleration = drive less losses at the end of the \
step), each bearing's friction_torque and shaft.rub_friction_torque. The speed, its correction and \
the torques are part of the FMU state (fmi2GetFMUstate, serialization). A step whose balance \
drives the speed to 0 or below, or above 50000 rad/s, fails: fmi2DoStep returns fmi2Error with \
the speed, the time and the torques logged, and the outputs keep the last piece inside the range.";

fn fmpy_example() -> String {
    let (_, stop, _, _) = DEFAULT_EXPERIMENT;
    format!(
        "from fmpy import simulate_fmu\n\
         import numpy as np\n\n\
         # Default experiment: 0 to {} s at 100,000 rpm.\n\
         result = simulate_fmu('{MODEL_IDENTIFIER}.fmu', output=['probe[2].x', 'probe[2].y',\n\
         \x20                     'turbine_bearing.outer_eccentricity', 'total_friction_power'])\n\n\
         # Parameters, and a shaft-speed ramp in rad/s as input (interpolated by fmpy).\n\
         speed = np.array([(0.0, 8000.0), (0.005, 11000.0)],\n\
         \x20                dtype=[('time', np.float64), ('shaft.speed', np.float64)])\n\
         result = simulate_fmu('{MODEL_IDENTIFIER}.fmu', stop_time=0.005, output_interval=1e-4,\n\
         \x20                     start_values={{'unbalance_scale': 2.0,\n\
         \x20                                   'compressor_bearing.ring_speed_ratio': 0.25}},\n\
         \x20                     input=speed)\n\
         print(result['time'][-1], result['probe[2].x'][-1])\n",
        number(stop)
    )
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// documentation/index.html of the FMU.
pub fn index_html() -> String {
    let mut rows = String::new();
    for v in VARIABLES {
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            html_escape(v.name),
            v.value_reference,
            fmi3::value_reference(v),
            causality(v),
            html_escape(&unit(v)),
            html_escape(&start(v)),
            html_escape(&range(v)),
            html_escape(v.description)
        ));
    }
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>TurboRotor FMU</title>\n\
         <style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #bbb;padding:0.2em 0.5em;text-align:left}}</style></head>\n<body>\n\
         <h1>TurboRotor {version}: FMI 2.0 and FMI 3.0 Co-Simulation FMU</h1>\n<p>{}</p>\n<p>{}</p>\n<p>{}</p>\n<p>{}</p>\n<p>{}</p>\n<p>{}</p>\n<p>{}</p>\n\
         <h2>FMI 2.0 and FMI 3.0</h2>\n<p>{}</p>\n\
         <h2>Variables</h2>\n<table>\n<tr><th>Name</th><th>VR</th><th>VR 3.0</th><th>Causality</th><th>Unit</th>\
         <th>Start</th><th>Range</th><th>Description</th></tr>\n{rows}</table>\n\
         <h2>Using it from Python (fmpy)</h2>\n<pre>{}</pre>\n</body>\n</html>\n",
        html_escape(OVERVIEW),
        html_escape(MODEL_NOTES),
        html_escape(RUNNING_NOTES),
        html_escape(INPUT_DERIVATIVE_NOTES),
        html_escape(FREE_SHAFT_NOTES),
        html_escape(COMMUNICATION_NOTES),
        html_escape(ERROR_NOTES),
        html_escape(&standards_notes()),
        html_escape(&fmpy_example()),
        version = env!("CARGO_PKG_VERSION"),
    )
}

const COMMUNICATION_NOTES: &str = "Communication points. fmi2DoStep(t, h) integrates to \
t + h and adopts that sum as the FMU's time. A currentCommunicationPoint t that differs from the \
FMU's time only by rounding is accepted and snapped: the tolerance is the larger of 4e-12 times \
the larger magnitude of the two times and 4 units in the last place (masters that accumulate \
t += h, compute t0 + k h or round-trip times through decimal text stay far inside it). A point \
further off is refused with fmi2Error and a message naming both times (use fmi2SetFMUstate to go \
back in time). A step shorter than the integrator's resolution, 1e-12 s x max(1, |t| / 1 s) (a \
hundred times the integrators' smallest step), down to the smallest positive double, advances \
the FMU's time exactly without integrating: the state is held, so the outputs at such a point \
are those of at most 1e-12 s x max(1, |t| / 1 s) earlier (for example 5e-8 rad of shaft.angle at \
50,000 rad/s, 1e-13 m of a probe moving at 0.1 m/s), and the interval is integrated together \
with the next step that reaches beyond the resolution, so a run with such steps ends where one \
without them does, to rounding. Inputs set at a held point take effect from the last integrated \
time. With stopTimeDefined, t + h may exceed stopTime by 1e-9 x max(1, |stopTime| / 1 s).";

const ERROR_NOTES: &str = "After an error (FMI 2.0.4, section 2.1.3 and the state table of \
section 4.2.4). A call refused for its arguments or for the state it is called in returns \
fmi2Error with a logged message and changes nothing: the instance stays usable. A failed \
fmi2DoStep (the solver gave up, a step longer than the simulator's 10 s limit) returns \
fmi2Error and puts the instance in the Error state; from there the standard allows \
fmi2FreeInstance, fmi2Reset (back to the instantiated state with every start value, after which \
a new initialization runs exactly as in a fresh instance), fmi2SetFMUstate with a state saved \
before (the run continues from it bit for bit), fmi2GetFMUstate and the other FMU-state \
functions, fmi2SetDebugLogging and fmi2Get* (the values of the last completed step, for \
debugging; a value that is not finite is refused with fmi2Error instead of returned). Every \
other call, fmi2Terminate included (the standard allows it after stepComplete and stepFailed \
only), returns fmi2Error with a message that names the failure; the importers' usual \
fmi2Terminate then fmi2FreeInstance therefore logs one refusal and frees everything. The FMU \
never returns fmi2Fatal: it keeps nothing process-wide, a caught internal error (a panic) only \
puts its own instance in the Error state, and other instances are not affected. It never \
returns fmi2Discard from fmi2DoStep or fmi2Pending, so the states stepFailed and stepCanceled do \
not occur.";

fn standards_notes() -> String {
    format!(
        "FMI 2.0 or FMI 3.0. Both FMUs contain the same shared library and the same variables \
(names, causalities, units and display units, start values, ranges, descriptions), and they give \
bit-identical results on the same communication grid. Pick TurboRotor.fmu (FMI 2.0) for an \
importer that reads FMI 2.0 only, or to have inputs extrapolated inside a step with their \
derivatives (fmi2SetRealInputDerivatives; FMI 3.0 has no input derivatives, its inputs are held \
over a communication step). Pick TurboRotor-fmi3.fmu (FMI 3.0) for an importer that prefers FMI \
3.0 (fmpy, FMIKit-Simulink 3, recent system tools); fmpy's simulate_fmu runs either file with \
the same arguments (the example at the end). The notes on this page name the FMI 2.0 \
functions; in FMI 3.0: fmi3InstantiateCoSimulation takes the resources directory as a path (not \
a URI) and the instantiationToken in place of the GUID (the two FMUs have different tokens); \
fmi3EnterInitializationMode takes the tolerance, start and stop time that FMI 2.0 gives to \
fmi2SetupExperiment; fmi3ExitInitializationMode enters Step Mode (FMI 2.0's stepComplete). The \
FMU has no event mode (hasEventMode=\"false\": instantiation with eventModeUsed = true is refused), \
no intermediate update and no early return (providesIntermediateUpdate, \
canReturnEarlyAfterIntermediateUpdate and mightReturnEarlyFromDoStep \"false\"; earlyReturnAllowed \
= true is refused), so fmi3DoStep always reports eventHandlingNeeded, terminateSimulation and \
earlyReturn false and lastSuccessfulTime the time reached (after a refused or failed step, the \
time of the last completed one). Value references are unique over all variables in FMI 3.0: \
Float64 variables keep their FMI 2.0 value reference, Boolean ones are moved up by {BOOLEAN_OFFSET} \
and String ones by {STRING_OFFSET} (column VR 3.0 of the table). Model Exchange and Scheduled \
Execution are not provided: fmi3InstantiateModelExchange and fmi3InstantiateScheduledExecution \
return NULL with a logged reason, and the functions of event mode, clocks, configuration mode, \
Model Exchange, directional and adjoint derivatives, per-element dependencies and output \
derivatives return fmi3Error with a logged reason, as do fmi3Get/Set calls naming value \
references of types the FMU has none of (Float32, the integer types, Binary, Clock). Errors work \
as in FMI 2.0 (After an error, above), with fmi3Error, fmi3Reset, fmi3SetFMUState and fmi3Get*, and the logged \
messages name the FMI 3.0 functions and states. A serialized FMU state carries its FMU's GUID or \
token: each FMU refuses the other's."
    )
}

/// docs/fmu.md of the repository.
pub fn markdown() -> String {
    let mut md = String::new();
    md.push_str("<!-- Generated from src/fmi/variables.rs by `cargo run --features packager --bin package-fmu -- --write-model-description`. Do not edit. -->\n");
    md.push_str("# The TurboRotor FMU\n\n");
    md.push_str(OVERVIEW);
    md.push_str("\n\n");
    md.push_str(MODEL_NOTES);
    md.push_str("\n\n");
    md.push_str(RUNNING_NOTES);
    md.push_str("\n\n");
    md.push_str(INPUT_DERIVATIVE_NOTES);
    md.push_str("\n\n");
    md.push_str(FREE_SHAFT_NOTES);
    md.push_str("\n\n");
    md.push_str(COMMUNICATION_NOTES);
    md.push_str("\n\n");
    md.push_str(ERROR_NOTES);
    md.push_str("\n\n## FMI 2.0 and FMI 3.0\n\n");
    md.push_str(&standards_notes());
    md.push_str("\n\n## Building\n\n```sh\ncargo run --release --features packager --bin package-fmu   # writes target/fmu/TurboRotor.fmu and TurboRotor-fmi3.fmu\n```\n\n");
    md.push_str(
        "`package-fmu` builds the cdylib itself with `cargo-zigbuild zigbuild --release --lib \
                 --target x86_64-unknown-linux-gnu.2.17` (zig links it against glibc 2.17, so the FMU \
                 loads on Linux systems from RHEL 7 and Ubuntu 18.04 on; `scripts/setup.sh` installs zig \
                 and cargo-zigbuild) and packages it twice, with `modelDescription.xml`, \
                 `resources/reference-turbo.toml` and `documentation/index.html`: as \
                 `binaries/linux64/TurboRotor.so` in the FMI 2.0 FMU and as \
                 `binaries/x86_64-linux/TurboRotor.so` in the FMI 3.0 FMU (the library exports the \
                 functions of both standards). The binary needs \
                 baseline x86_64 only: AVX kernels are chosen at run time.\n\n",
    );
    md.push_str("## Variables\n\n| Name | VR | VR 3.0 | Causality | Unit | Start | Range | Description |\n|---|---|---|---|---|---|---|---|\n");
    for v in VARIABLES {
        md.push_str(&format!(
            "| `{}` | {} | {} | {} | {} | {} | {} | {} |\n",
            v.name,
            v.value_reference,
            fmi3::value_reference(v),
            causality(v),
            unit(v),
            start(v),
            range(v),
            v.description
        ));
    }
    md.push_str("\nFMI 2.0 value references (VR) are unique per base type (Real, Boolean, String); the FMI 3.0 ones (VR 3.0) are unique over all variables.\n\n");
    md.push_str("## Using it from Python (fmpy)\n\n```python\n");
    md.push_str(&fmpy_example());
    md.push_str("```\n");
    md
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn committed_markdown_is_up_to_date() {
        crate::fmi::model_description::assert_committed(MARKDOWN_PATH, &markdown());
    }

    #[test]
    fn every_variable_is_documented() {
        let html = index_html();
        for v in VARIABLES {
            assert!(
                html.contains(&format!("<code>{}</code>", html_escape(v.name))),
                "{}",
                v.name
            );
        }
    }
}
