"""Quantities with units, read with the same rules as TurboRotor's model files.

This mirrors the crate's ``units`` module (``src/units/``): a number followed by a unit
expression (``"1.0 mil"``, ``"100000rpm"``, ``"4.82 mPa*s"``, ``"3 lbf-s/in"``), factors joined by
``*``, ``.``, ``·`` or ``-`` (between names) and ``/`` (left-associative), integer exponents after
``^`` (at most 12 in magnitude), parentheses, ``1`` as a factor, a leading ``/``. Unit names come
from one explicit table without automatic SI prefixes. Dimensions are tracked over mass, length,
time, temperature and plane angle; a rotational speed accepts ``rad/s``, ``rpm``, ``Hz``, ``1/s``
(one cycle is 2 pi rad); offset temperatures (``degC``, ``degF``) only as the whole unit of a
temperature. A shared fixture (``tests/data/quantities.tsv``) is checked against both parsers.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

INCH = 0.0254
FOOT = 0.3048
MIL = 25.4e-6
POUND_MASS = 0.45359237
STANDARD_GRAVITY = 9.80665
POUND_FORCE = POUND_MASS * STANDARD_GRAVITY
OUNCE_MASS = POUND_MASS / 16.0
PSI = POUND_FORCE / (INCH * INCH)
REYN = PSI
RPM = math.pi / 30.0

MAX_EXPONENT = 12
MAX_DEPTH = 8


@dataclass(frozen=True)
class Dim:
    """Exponents of mass, length, time, temperature and plane angle."""

    mass: int = 0
    length: int = 0
    time: int = 0
    temperature: int = 0
    angle: int = 0

    def mul(self, other: "Dim") -> "Dim":
        return Dim(
            self.mass + other.mass,
            self.length + other.length,
            self.time + other.time,
            self.temperature + other.temperature,
            self.angle + other.angle,
        )

    def pow(self, n: int) -> "Dim":
        return Dim(self.mass * n, self.length * n, self.time * n, self.temperature * n, self.angle * n)

    def inv(self) -> "Dim":
        return self.pow(-1)


NONE = Dim()


class Quantity(enum.Enum):
    """Kinds of quantity; the value is (description, SI unit, dimension)."""

    LENGTH = ("a length", "m", Dim(length=1))
    AREA = ("an area", "m^2", Dim(length=2))
    MASS = ("a mass", "kg", Dim(mass=1))
    TIME = ("a time", "s", Dim(time=1))
    DENSITY = ("a density (mass/length^3)", "kg/m^3", Dim(mass=1, length=-3))
    PRESSURE = ("a pressure or modulus (force/length^2)", "Pa", Dim(mass=1, length=-1, time=-2))
    FORCE = ("a force", "N", Dim(mass=1, length=1, time=-2))
    TORQUE = ("a torque (force*length)", "N*m", Dim(mass=1, length=2, time=-2))
    ENERGY = ("an energy", "J", Dim(mass=1, length=2, time=-2))
    POWER = ("a power", "W", Dim(mass=1, length=2, time=-3))
    VELOCITY = ("a velocity", "m/s", Dim(length=1, time=-1))
    ACCELERATION = ("an acceleration", "m/s^2", Dim(length=1, time=-2))
    STIFFNESS = ("a stiffness (force/length)", "N/m", Dim(mass=1, time=-2))
    DAMPING = ("a damping coefficient (force*time/length)", "N*s/m", Dim(mass=1, time=-1))
    VISCOSITY = ("a dynamic viscosity (pressure*time)", "Pa*s", Dim(mass=1, length=-1, time=-1))
    KINEMATIC_VISCOSITY = ("a kinematic viscosity (length^2/time)", "m^2/s", Dim(length=2, time=-1))
    THERMAL_EXPANSION = ("a thermal expansion coefficient (1/temperature)", "1/K", Dim(temperature=-1))
    INERTIA = ("a moment of inertia (mass*length^2)", "kg*m^2", Dim(mass=1, length=2))
    UNBALANCE = ("an unbalance (mass*length)", "kg*m", Dim(mass=1, length=1))
    ANGULAR_SPEED = ("a rotational speed", "rad/s", Dim(time=-1))
    ANGULAR_ACCELERATION = ("an angular acceleration", "rad/s^2", Dim(time=-2))
    ANGLE = ("an angle", "rad", Dim(angle=1))
    TEMPERATURE = ("a temperature", "K", Dim(temperature=1))
    FREQUENCY = ("a frequency", "Hz", Dim(time=-1))
    DIMENSIONLESS = ("a dimensionless number", "", NONE)

    @property
    def description(self) -> str:
        return self.value[0]

    @property
    def si_unit(self) -> str:
        return self.value[1]

    @property
    def dimension(self) -> Dim:
        return self.value[2]

    def accepts(self, dim: Dim) -> bool:
        """Whether a unit of dimension ``dim`` can express this quantity."""
        want = self.dimension
        if self in (Quantity.ANGULAR_SPEED, Quantity.FREQUENCY, Quantity.ANGULAR_ACCELERATION):
            # rad/s, rpm, Hz (angle 1) and a bare 1/s (angle 0) all work.
            return 0 <= dim.angle <= 1 and dim == Dim(want.mass, want.length, want.time, want.temperature, dim.angle)
        return dim == want

    def __str__(self) -> str:
        return self.description


EXAMPLES: dict[Quantity, str] = {
    Quantity.LENGTH: "0.25 in",
    Quantity.AREA: "2 in^2",
    Quantity.MASS: "0.326 lb",
    Quantity.TIME: "0.1 s",
    Quantity.DENSITY: "0.283 lb/in^3",
    Quantity.PRESSURE: "30e6 psi",
    Quantity.FORCE: "10 lbf",
    Quantity.TORQUE: "2 N*m",
    Quantity.ENERGY: "1 J",
    Quantity.POWER: "100 W",
    Quantity.VELOCITY: "10 m/s",
    Quantity.ACCELERATION: "9.81 m/s^2",
    Quantity.STIFFNESS: "25000 lbf/in",
    Quantity.DAMPING: "3 lbf*s/in",
    Quantity.VISCOSITY: "4.82 mPa*s",
    Quantity.KINEMATIC_VISCOSITY: "60 cSt",
    Quantity.THERMAL_EXPANSION: "6.5e-4 1/K",
    Quantity.INERTIA: "0.092 lb*in^2",
    Quantity.UNBALANCE: "0.005 oz*in",
    Quantity.ANGULAR_SPEED: "100000 rpm",
    Quantity.ANGULAR_ACCELERATION: "5000 rpm/s",
    Quantity.ANGLE: "90 deg",
    Quantity.TEMPERATURE: "90 degC",
    Quantity.FREQUENCY: "1000 Hz",
    Quantity.DIMENSIONLESS: "0.2",
}


def example(quantity: Quantity) -> str:
    """A short valid text for a quantity, for error messages."""
    return EXAMPLES[quantity]


@dataclass(frozen=True)
class UnitDef:
    names: tuple[str, ...]
    factor: float
    dim: Dim
    offset: float | None = None


_LEN = Dim(length=1)
_MASS = Dim(mass=1)
_TIME = Dim(time=1)
_FORCE = Dim(mass=1, length=1, time=-2)
_PRESSURE = Dim(mass=1, length=-1, time=-2)
_ENERGY = Dim(mass=1, length=2, time=-2)
_POWER = Dim(mass=1, length=2, time=-3)
_VISCOSITY = Dim(mass=1, length=-1, time=-1)
_KINEMATIC = Dim(length=2, time=-1)
_ANGLE = Dim(angle=1)
_TURN_RATE = Dim(time=-1, angle=1)
_TEMP = Dim(temperature=1)

UNITS: tuple[UnitDef, ...] = (
    UnitDef(("m",), 1.0, _LEN),
    UnitDef(("km",), 1e3, _LEN),
    UnitDef(("cm",), 1e-2, _LEN),
    UnitDef(("mm",), 1e-3, _LEN),
    UnitDef(("um", "µm", "μm", "micron"), 1e-6, _LEN),
    UnitDef(("nm",), 1e-9, _LEN),
    UnitDef(("in", "inch"), INCH, _LEN),
    UnitDef(("ft",), FOOT, _LEN),
    UnitDef(("mil", "thou"), MIL, _LEN),
    UnitDef(("kg",), 1.0, _MASS),
    UnitDef(("g",), 1e-3, _MASS),
    UnitDef(("mg",), 1e-6, _MASS),
    UnitDef(("lb", "lbm"), POUND_MASS, _MASS),
    UnitDef(("oz",), OUNCE_MASS, _MASS),
    UnitDef(("slug",), POUND_FORCE / FOOT, _MASS),
    UnitDef(("s", "sec"), 1.0, _TIME),
    UnitDef(("ms",), 1e-3, _TIME),
    UnitDef(("us", "µs", "μs"), 1e-6, _TIME),
    UnitDef(("min",), 60.0, _TIME),
    UnitDef(("h", "hr"), 3600.0, _TIME),
    UnitDef(("N",), 1.0, _FORCE),
    UnitDef(("mN",), 1e-3, _FORCE),
    UnitDef(("kN",), 1e3, _FORCE),
    UnitDef(("MN",), 1e6, _FORCE),
    UnitDef(("lbf",), POUND_FORCE, _FORCE),
    UnitDef(("ozf",), POUND_FORCE / 16.0, _FORCE),
    UnitDef(("kgf",), STANDARD_GRAVITY, _FORCE),
    UnitDef(("Pa",), 1.0, _PRESSURE),
    UnitDef(("kPa",), 1e3, _PRESSURE),
    UnitDef(("MPa",), 1e6, _PRESSURE),
    UnitDef(("GPa",), 1e9, _PRESSURE),
    UnitDef(("mPa",), 1e-3, _PRESSURE),
    UnitDef(("bar",), 1e5, _PRESSURE),
    UnitDef(("psi",), PSI, _PRESSURE),
    UnitDef(("ksi",), 1e3 * PSI, _PRESSURE),
    UnitDef(("Msi",), 1e6 * PSI, _PRESSURE),
    UnitDef(("J",), 1.0, _ENERGY),
    UnitDef(("kJ",), 1e3, _ENERGY),
    UnitDef(("W",), 1.0, _POWER),
    UnitDef(("kW",), 1e3, _POWER),
    UnitDef(("hp",), 550.0 * POUND_FORCE * FOOT, _POWER),
    UnitDef(("P", "poise"), 0.1, _VISCOSITY),
    UnitDef(("cP", "cp", "centipoise"), 1e-3, _VISCOSITY),
    UnitDef(("reyn",), REYN, _VISCOSITY),
    UnitDef(("ureyn", "µreyn", "μreyn", "microreyn", "micro-reyn"), 1e-6 * REYN, _VISCOSITY),
    UnitDef(("cSt", "centistokes"), 1e-6, _KINEMATIC),
    UnitDef(("St", "stokes"), 1e-4, _KINEMATIC),
    UnitDef(("rad",), 1.0, _ANGLE),
    UnitDef(("deg", "°"), math.pi / 180.0, _ANGLE),
    UnitDef(("rev", "cycle", "cyc", "turn"), 2.0 * math.pi, _ANGLE),
    UnitDef(("rpm", "RPM", "cpm", "CPM"), RPM, _TURN_RATE),
    UnitDef(("rps",), 2.0 * math.pi, _TURN_RATE),
    UnitDef(("Hz",), 2.0 * math.pi, _TURN_RATE),
    UnitDef(("kHz",), 2.0 * math.pi * 1e3, _TURN_RATE),
    UnitDef(("K",), 1.0, _TEMP),
    UnitDef(("degR", "°R"), 5.0 / 9.0, _TEMP),
    UnitDef(("degC", "°C"), 1.0, _TEMP, 273.15),
    UnitDef(("degF", "°F"), 5.0 / 9.0, _TEMP, 459.67),
)

_BY_NAME: dict[str, UnitDef] = {name: d for d in UNITS for name in d.names}


def unit_names() -> list[str]:
    """All accepted unit names, in table order."""
    return [name for d in UNITS for name in d.names]


class UnitError(ValueError):
    """A quantity text that cannot be read; ``kind`` names the class of error (as in Rust)."""

    def __init__(self, kind: str, message: str) -> None:
        super().__init__(message)
        self.kind = kind


@dataclass(frozen=True)
class Unit:
    factor: float
    dim: Dim
    offset: float | None = None


_ONE = Unit(1.0, NONE)


def describe_dim(dim: Dim) -> str:
    """The named quantity of a dimension, or its SI base-unit formula, for messages."""
    for q in Quantity:
        if q.dimension == dim:
            if q in (Quantity.ANGULAR_SPEED, Quantity.FREQUENCY):
                return "a rotational speed or frequency"
            if q in (Quantity.TORQUE, Quantity.ENERGY):
                return "a torque or energy"
            return q.description
    if dim.time == -1 and dim.angle == 1 and Dim(dim.mass, dim.length, 0, dim.temperature, 0) == NONE:
        return "a rotational speed or frequency"
    parts = []
    for name, e in (("kg", dim.mass), ("m", dim.length), ("s", dim.time), ("K", dim.temperature), ("rad", dim.angle)):
        if e == 1:
            parts.append(name)
        elif e != 0:
            parts.append(f"{name}^{e}")
    return "dimension " + "*".join(parts)


def split_number_unit(text: str) -> tuple[float, str]:
    """The leading number of a quantity text and the trimmed unit text after it."""
    s = text.strip()
    i = 0
    n = len(s)
    if i < n and s[i] in "+-":
        i += 1
    digits_start = i
    while i < n and s[i].isascii() and s[i].isdigit():
        i += 1
    n_digits = i - digits_start
    if i < n and s[i] == ".":
        j = i + 1
        while j < n and s[j].isascii() and s[j].isdigit():
            j += 1
        # A '.' not followed by a digit after an integer is still a decimal point ("2. in").
        if n_digits > 0 or j > i + 1:
            n_digits += j - (i + 1)
            i = j
    if n_digits == 0:
        raise UnitError("MissingNumber", f"'{s}' does not start with a number (write e.g. \"0.25 in\")")
    # Exponent only when digits follow, so "2 e" is not mistaken for one.
    if i < n and s[i] in "eE":
        j = i + 1
        if j < n and s[j] in "+-":
            j += 1
        exp_start = j
        while j < n and s[j].isascii() and s[j].isdigit():
            j += 1
        if j > exp_start:
            i = j
    number = float(s[:i])
    if not math.isfinite(number):
        raise UnitError("NotFinite", f"'{s}' is not a finite number")
    return number, s[i:].strip()


def _is_name_char(c: str) -> bool:
    return c.isalpha() or c in "_°µ"


class _UnitParser:
    """Recursive descent over the characters of a unit expression."""

    def __init__(self, text: str, unit_text: str) -> None:
        self.text = text.strip()
        self.chars = unit_text
        self.pos = 0

    def syntax(self, message: str) -> UnitError:
        return UnitError("Syntax", f"'{self.text}': {message}")

    def offset_error(self) -> UnitError:
        return UnitError(
            "OffsetUnitInCompound",
            f"'{self.text}': '{_offset_unit_name(self.text)}' has an offset and may only be used alone "
            "as the unit of a temperature (use K or degR inside compound units)",
        )

    def skip_ws(self) -> None:
        while self.pos < len(self.chars) and self.chars[self.pos].isspace():
            self.pos += 1

    def peek(self) -> str | None:
        return self.chars[self.pos] if self.pos < len(self.chars) else None

    def expr(self, depth: int) -> Unit:
        if depth > MAX_DEPTH:
            raise self.syntax("unit expression nested too deeply")
        return self.chain(self.term(depth), depth)

    def chain(self, acc: Unit, depth: int) -> Unit:
        while True:
            self.skip_ws()
            c = self.peek()
            if c is None:
                break
            if c == "/":
                divide = True
            elif c in "*.·":
                divide = False
            elif c == "-" and self.pos + 1 < len(self.chars) and (
                _is_name_char(self.chars[self.pos + 1]) or self.chars[self.pos + 1] == "("
            ):
                # hyphen products ("lbf-s/in") only between names, so "s-1" is not s*1
                divide = False
            elif c == ")" and depth > 0:
                break
            else:
                raise self.syntax(f"unexpected '{c}' in unit; join units with '*' or '/'")
            self.pos += 1
            rhs = self.term(depth)
            acc = self.combine(acc, rhs, divide)
        return acc

    def combine(self, a: Unit, b: Unit, divide: bool) -> Unit:
        if a.offset is not None or b.offset is not None:
            raise self.offset_error()
        if divide:
            return Unit(a.factor / b.factor, a.dim.mul(b.dim.inv()))
        return Unit(a.factor * b.factor, a.dim.mul(b.dim))

    def term(self, depth: int) -> Unit:
        self.skip_ws()
        c = self.peek()
        if c == "(":
            self.pos += 1
            base = self.expr(depth + 1)
            self.skip_ws()
            if self.peek() != ")":
                raise self.syntax("missing ')' in unit")
            self.pos += 1
        elif c == "1":
            self.pos += 1
            base = _ONE
        elif c is not None and _is_name_char(c):
            base = self.name()
        elif c is not None:
            raise self.syntax(f"expected a unit name, found '{c}'")
        else:
            raise self.syntax("unit expression ends after an operator")
        self.skip_ws()
        if self.peek() == "^":
            self.pos += 1
            n = self.exponent()
            if base.offset is not None:
                raise self.offset_error()
            return Unit(base.factor**n, base.dim.pow(n))
        return base

    def exponent(self) -> int:
        self.skip_ws()
        paren = self.peek() == "("
        if paren:
            self.pos += 1
        start = self.pos
        if self.peek() in ("-", "+"):
            self.pos += 1
        while (c := self.peek()) is not None and c.isascii() and c.isdigit():
            self.pos += 1
        try:
            n = int(self.chars[start : self.pos])
        except ValueError:
            raise self.syntax("exponent after '^' must be an integer such as ^2 or ^-1") from None
        if paren:
            if self.peek() != ")":
                raise self.syntax("missing ')' after exponent")
            self.pos += 1
        if abs(n) > MAX_EXPONENT:
            raise self.syntax(f"exponent {n} is out of range (at most {MAX_EXPONENT})")
        return n

    def name(self) -> Unit:
        start = self.pos
        while (c := self.peek()) is not None and _is_name_char(c):
            self.pos += 1
        name = self.chars[start : self.pos]
        # "micro-reyn": a hyphenated name in the table wins over hyphen-as-product ("lbf-s").
        if self.peek() == "-":
            j = self.pos + 1
            while j < len(self.chars) and _is_name_char(self.chars[j]):
                j += 1
            joined = self.chars[start:j]
            if j > self.pos + 1 and joined in _BY_NAME:
                name = joined
                self.pos = j
        d = _BY_NAME.get(name)
        if d is None:
            raise _unknown_unit(self.text, name)
        return Unit(d.factor, d.dim, d.offset)


def _unknown_unit(text: str, name: str) -> UnitError:
    message = f"'{text}': unknown unit '{name}'"
    near = _similar_units(name)
    if near:
        message += f" (did you mean {' or '.join(near)}?)"
    message += "; accepted units: " + ", ".join(unit_names())
    return UnitError("UnknownUnit", message)


def _similar_units(name: str) -> list[str]:
    lower = name.lower()
    stems = {lower, lower.removesuffix("es"), lower.removesuffix("s")}
    out: list[str] = []
    for n in unit_names():
        quoted = f"'{n}'"
        if n != name and n.lower() in stems and quoted not in out:
            out.append(quoted)
    return out


def _offset_unit_name(text: str) -> str:
    for d in UNITS:
        if d.offset is None:
            continue
        for n in d.names:
            if n in text:
                return n
    return text.strip()


def parse_unit(text: str, unit_text: str) -> Unit:
    """Parse a unit expression (``unit_text``) of the quantity text ``text``."""
    p = _UnitParser(text, unit_text)
    p.skip_ws()
    # A leading '/' ("10 /s") divides the number by what follows.
    unit = p.chain(_ONE, 0) if p.peek() == "/" else p.expr(0)
    p.skip_ws()
    if (c := p.peek()) is not None:
        raise p.syntax(f"unexpected '{c}' in unit")
    return unit


def _check_dimension(text: str, unit_text: str, unit: Unit, expected: Quantity) -> None:
    if expected.accepts(unit.dim):
        return
    message = f"'{text.strip()}' is {describe_dim(unit.dim)} (unit '{unit_text}'), expected {expected}"
    if expected.si_unit:
        message += f" such as \"{example(expected)}\""
    raise UnitError("DimensionMismatch", message)


def parse_quantity(text: str, expected: Quantity) -> float:
    """The SI value (see ``Quantity.si_unit``) of a quantity text such as ``"1.0 mil"``."""
    if not isinstance(text, str):
        raise UnitError("Syntax", f"{text!r} is not a text: write the quantity as a string such as \"{example(expected)}\"")
    if not text.strip():
        raise UnitError("Empty", f"empty quantity, expected {expected} such as {example(expected)}")
    number, unit_text = split_number_unit(text)
    if not unit_text:
        if expected is Quantity.DIMENSIONLESS:
            return number
        raise UnitError(
            "MissingUnit",
            f"'{text.strip()}' has no unit: {expected} requires a unit, e.g. \"{example(expected)}\"",
        )
    unit = parse_unit(text, unit_text)
    _check_dimension(text, unit_text, unit, expected)
    si = unit.factor * (number + unit.offset) if unit.offset is not None else unit.factor * number
    if expected is Quantity.FREQUENCY and unit.dim.angle == 1:
        si /= 2.0 * math.pi
    if not math.isfinite(si):
        raise UnitError("NotFinite", f"'{text.strip()}' is not a finite number")
    return si


def from_si(value: float, quantity: Quantity, unit: str) -> float:
    """Convert an SI value of ``quantity`` into ``unit`` (the inverse of ``parse_quantity``)."""
    u = parse_unit(unit, unit.strip())
    _check_dimension(unit, unit.strip(), u, quantity)
    si = value * 2.0 * math.pi if quantity is Quantity.FREQUENCY and u.dim.angle == 1 else value
    return si / u.factor - u.offset if u.offset is not None else si / u.factor


# The units the FMU's model description uses, and the quantity each one stands for.
FMU_UNITS: dict[str, Quantity] = {
    "": Quantity.DIMENSIONLESS,
    "1": Quantity.DIMENSIONLESS,
    "m": Quantity.LENGTH,
    "s": Quantity.TIME,
    "rad/s": Quantity.ANGULAR_SPEED,
    "Hz": Quantity.FREQUENCY,
    "rad": Quantity.ANGLE,
    "W": Quantity.POWER,
    "N": Quantity.FORCE,
    "K": Quantity.TEMPERATURE,
    "N.m": Quantity.TORQUE,
    "rad/s2": Quantity.ANGULAR_ACCELERATION,
    "kg.m2": Quantity.INERTIA,
}


def quantity_of_unit(unit: str) -> Quantity:
    """The quantity of an FMU unit (``"m"`` -> length, ``"Hz"`` -> frequency in cycles/s)."""
    try:
        return FMU_UNITS[unit.strip()]
    except KeyError:
        raise UnitError("UnknownUnit", f"FMU unit '{unit}' is not one of {sorted(FMU_UNITS)}") from None
