"""The Python unit parser against the table the Rust parser is checked against
(tests/study_units_fixture.rs in the crate), and its messages."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest

from turborotor_studies.units import Quantity, UnitError, from_si, parse_quantity, unit_names

FIXTURE = Path(__file__).parent / "data" / "quantities.tsv"
RUST_UNITS = Path(__file__).resolve().parents[3] / "src" / "units" / "table.rs"


def _quantity(rust_name: str) -> Quantity:
    return Quantity[re.sub(r"(?<!^)(?=[A-Z])", "_", rust_name).upper()]


def _rows() -> list[tuple[str, str, str]]:
    lines = [l for l in FIXTURE.read_text(encoding="utf-8").split("\n") if l and not l.startswith("#")]
    return [tuple(l.split("\t")) for l in lines[1:]]  # type: ignore[misc]


@pytest.mark.parametrize("text,quantity,expected", _rows())
def test_python_parser_matches_the_shared_table(text: str, quantity: str, expected: str) -> None:
    q = _quantity(quantity)
    if expected.startswith("error:"):
        with pytest.raises(UnitError) as e:
            parse_quantity(text, q)
        assert e.value.kind == expected.removeprefix("error:"), str(e.value)
    else:
        assert parse_quantity(text, q) == pytest.approx(float(expected), rel=1e-12, abs=0.0)


def test_the_table_covers_every_unit_name_of_the_rust_table() -> None:
    """Every name of the Rust unit table is in the Python one and the other way round."""
    source = RUST_UNITS.read_text(encoding="utf-8")
    table = source[source.index("const UNITS: &[UnitDef] = &["): source.index("fn lookup(")]
    rust_names = re.findall(r'"([^"]+)"', table)
    assert rust_names == unit_names()


def test_every_unit_round_trips() -> None:
    for name in unit_names():
        q = next(q for q in Quantity if _accepts(q, name))
        si = parse_quantity(f"2.5 {name}", q)
        assert from_si(si, q, name) == pytest.approx(2.5, rel=1e-12)


def _accepts(q: Quantity, name: str) -> bool:
    try:
        parse_quantity(f"1 {name}", q)
        return True
    except UnitError:
        return False


def test_messages_name_the_text_and_the_expected_form() -> None:
    with pytest.raises(UnitError, match=r"'1.0 lbf' is a force \(unit 'lbf'\), expected a length such as \"0.25 in\""):
        parse_quantity("1.0 lbf", Quantity.LENGTH)
    with pytest.raises(UnitError, match=r"did you mean 'mil'\?"):
        parse_quantity("1 mils", Quantity.LENGTH)
    with pytest.raises(UnitError, match=r"has no unit: a rotational speed requires a unit"):
        parse_quantity("100000", Quantity.ANGULAR_SPEED)
    assert parse_quantity("60 degC", Quantity.TEMPERATURE) == pytest.approx(333.15)
    assert math.isclose(parse_quantity("100000 rpm", Quantity.ANGULAR_SPEED), 100000 * math.pi / 30)
