"""Archive layout, modelDescription.xml, exported symbols and the binary's glibc floor
(checklist sections 1 and 2)."""

import ctypes
import re
import shutil
import stat
import subprocess
import xml.etree.ElementTree as ET
import zipfile

import pytest
from fmpy.validation import validate_fmu

FUNCTIONS = """GetTypesPlatform GetVersion SetDebugLogging Instantiate FreeInstance SetupExperiment
EnterInitializationMode ExitInitializationMode Terminate Reset GetReal GetInteger GetBoolean GetString
SetReal SetInteger SetBoolean SetString GetFMUstate SetFMUstate FreeFMUstate SerializedFMUstateSize
SerializeFMUstate DeSerializeFMUstate GetDirectionalDerivative SetRealInputDerivatives
GetRealOutputDerivatives DoStep CancelStep GetStatus GetRealStatus GetIntegerStatus GetBooleanStatus
GetStringStatus""".split()


def test_validate_fmu_finds_no_problem(fmu_path):
    assert validate_fmu(str(fmu_path)) == []


def test_archive_entries(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        infos = z.infolist()
        names = {i.filename for i in infos}
    assert "modelDescription.xml" in names
    assert "binaries/linux64/TurboRotor.so" in names
    assert "resources/reference-turbo.toml" in names
    assert "documentation/index.html" in names
    assert not any(n.startswith("sources/") for n in names), "a Rust FMU ships no sources/"
    for i in infos:
        assert "\\" not in i.filename
        assert i.compress_type in (zipfile.ZIP_STORED, zipfile.ZIP_DEFLATED)
        assert i.flag_bits & 0x1 == 0, "no encryption"
        assert not stat.S_ISLNK(i.external_attr >> 16), f"{i.filename} is a symlink"


def test_model_description_attributes(fmu_path, model_description):
    md = model_description
    assert md.fmiVersion == "2.0"
    assert re.fullmatch(r"[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}", md.guid)
    for attr in ("modelName", "description", "author", "version", "copyright", "license", "generationTool"):
        assert getattr(md, attr), attr
    assert re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", md.generationDateAndTime)
    assert md.variableNamingConvention == "structured"
    cs = md.coSimulation
    assert re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", cs.modelIdentifier)
    assert cs.needsExecutionTool is False
    assert cs.canHandleVariableCommunicationStepSize is True
    assert cs.canGetAndSetFMUstate is True
    assert cs.canSerializeFMUstate is True
    assert cs.canBeInstantiatedOnlyOncePerProcess is False
    assert cs.canNotUseMemoryManagementFunctions is True
    assert cs.providesDirectionalDerivative is False
    assert md.modelExchange is None
    de = md.defaultExperiment
    assert (de.startTime, de.stopTime, de.tolerance, de.stepSize) == ("0.0", "0.01", "0.003", "0.0001") or (
        float(de.startTime), float(de.stopTime), float(de.tolerance), float(de.stepSize)) == (0.0, 0.01, 3e-3, 1e-4)


def test_units_types_and_structure(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    units = {u.get("name"): u for u in root.find("UnitDefinitions")}
    display = {(u, d.get("name")): float(d.get("factor", "1")) for u, e in units.items() for d in e.findall("DisplayUnit")}
    assert display[("rad/s", "rpm")] == pytest.approx(9.549296585513721, rel=1e-15)
    assert display[("m", "mil")] == pytest.approx(39370.07874015748, rel=1e-15)
    assert display[("m", "um")] == 1e6
    assert display[("N", "lbf")] == pytest.approx(1 / 4.4482216152605, rel=1e-15)
    assert float(units["K"].find("DisplayUnit").get("offset")) == -273.15
    variables = root.find("ModelVariables").findall("ScalarVariable")
    for v in variables:
        real = v.find("Real")
        if real is not None:
            assert real.get("unit") in units, v.get("name")
            assert real.get("declaredType"), v.get("name")
    outputs = [i + 1 for i, v in enumerate(variables) if v.get("causality") == "output"]
    unknowns = root.find("ModelStructure").find("Outputs").findall("Unknown")
    assert [int(u.get("index")) for u in unknowns] == outputs
    assert all(u.get("dependencies") == "" for u in unknowns), "outputs have no direct feedthrough"
    # FMI 2.0 section 3.2.2: the initial unknowns are the calculated outputs and the calculated
    # parameters, in index order.
    calculated = [i + 1 for i, v in enumerate(variables)
                  if v.get("causality") in ("output", "calculatedParameter")]
    assert len(calculated) > len(outputs)
    initial = root.find("ModelStructure").find("InitialUnknowns").findall("Unknown")
    assert [int(u.get("index")) for u in initial] == calculated
    categories = [c.get("name") for c in root.find("LogCategories")]
    assert "logStatusError" in categories and "logEvents" in categories
    # Value references unique per base type.
    seen = set()
    for v in variables:
        key = (next(iter(v)).tag, v.get("valueReference"))
        assert key not in seen, key
        seen.add(key)


def test_all_34_functions_exported(unzipdir):
    lib = ctypes.CDLL(f"{unzipdir}/binaries/linux64/TurboRotor.so")
    for f in FUNCTIONS:
        assert hasattr(lib, "fmi2" + f), f
    assert len(FUNCTIONS) == 34
    lib.fmi2GetVersion.restype = ctypes.c_char_p
    lib.fmi2GetTypesPlatform.restype = ctypes.c_char_p
    assert lib.fmi2GetVersion() == b"2.0"
    assert lib.fmi2GetTypesPlatform() == b"default"


def _dynamic_symbols(path, *flags):
    if shutil.which("nm") is None:
        pytest.skip("nm (binutils) not installed")
    out = subprocess.run(["nm", "-D", *flags, path], capture_output=True, text=True, check=True).stdout
    return [line.split()[-1] for line in out.splitlines() if line.strip()]


def test_only_fmi_symbols_exported(unzipdir):
    # One library serves both FMUs: the 34 FMI 2.0 and the 75 FMI 3.0 functions, nothing else.
    defined = _dynamic_symbols(f"{unzipdir}/binaries/linux64/TurboRotor.so", "--defined-only")
    functions = [s for s in defined if not s.startswith(("fmi2", "fmi3"))]
    assert functions == [], f"non-FMI symbols exported: {functions[:10]}"
    assert len([s for s in defined if s.startswith("fmi2")]) == 34
    assert len([s for s in defined if s.startswith("fmi3")]) == 75


def test_glibc_floor_and_no_foreign_libraries(unzipdir):
    so = f"{unzipdir}/binaries/linux64/TurboRotor.so"
    undefined = _dynamic_symbols(so, "--undefined-only")
    versions = sorted({tuple(int(x) for x in m.group(1).split(".")) for s in undefined
                       if (m := re.search(r"@GLIBC_([\d.]+)", s))})
    floor = versions[-1] if versions else (0,)
    print("glibc floor:", ".".join(map(str, floor)))
    # package-fmu links with zig against glibc 2.17; test_portability.py reads the version sections.
    assert floor <= (2, 17), f"requires glibc {floor}"
    if shutil.which("readelf"):
        dyn = subprocess.run(["readelf", "-d", so], capture_output=True, text=True, check=True).stdout
        assert "RPATH" not in dyn and "RUNPATH" not in dyn, "no build-machine RPATH"
        needed = re.findall(r"Shared library: \[(.+?)\]", dyn)
        system = {"libc.so.6", "libm.so.6", "libgcc_s.so.1", "libpthread.so.0", "libdl.so.2", "ld-linux-x86-64.so.2"}
        assert set(needed) <= system, needed
