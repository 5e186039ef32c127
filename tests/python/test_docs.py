"""docs/INTERFACE.md (the contract, written by hand) against the FMU's modelDescription.xml
(generated from the variable table): every name the contract lists exists with the causality
of its table, and every default it states is the start value (numbers, strings, enumeration
items). A renamed variable or a changed default fails here until the contract says so."""
import pathlib
import re

import fmpy
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SECTIONS = {"Parameters": "parameter", "Inputs": "input", "Outputs": "output",
            "Calculated parameters": "calculatedParameter"}


def contract_rows():
    text = (ROOT / "docs" / "INTERFACE.md").read_text()
    body = text[text.index("## FMU variables"):text.index("## Capabilities")]
    causality, rows = None, []
    for line in body.splitlines():
        for title, c in SECTIONS.items():
            if line.startswith(title + " (causality"):
                causality = c
        if line.startswith("| `") and causality:
            cells = [c.strip() for c in line.strip("|").split(" | ")]
            names = re.findall(r"`([^`]+)`", cells[0])
            rows.append((causality, names, cells))
    return rows


def expand(name):
    """`a[1..n]` and `blade[1..n].b` (any one range in the name, the rest expanded in turn)."""
    m = re.fullmatch(r"(.+?)\[1\.\.(\d+|N)\](.*)", name)
    if not m:
        return [name]
    n = 1 if m.group(2) == "N" else int(m.group(2))
    return [x for i in range(1, n + 1) for x in expand(f"{m.group(1)}[{i}]{m.group(3)}")]


@pytest.fixture(scope="module")
def variables(fmu_path):
    md = fmpy.read_model_description(fmu_path)
    types = {t.name: [i.name for i in t.items] for t in md.typeDefinitions}
    return {v.name: v for v in md.modelVariables}, types


def test_the_contract_parses():
    rows = contract_rows()
    assert {c for c, _, _ in rows} == set(SECTIONS.values())
    assert sum(len(n) for _, n, _ in rows) > 50


def test_every_contract_name_exists_with_its_causality(variables):
    vs, _ = variables
    for causality, names, _ in contract_rows():
        for name in names:
            for n in expand(name):
                assert n in vs, f"docs/INTERFACE.md lists {n}, the FMU has no such variable"
                assert vs[n].causality == causality, (n, vs[n].causality, causality)


def test_every_stated_default_is_the_start_value(variables):
    vs, types = variables
    checked = 0
    for causality, names, cells in contract_rows():
        if causality not in ("parameter", "input") or len(cells) < 3:
            continue
        stated = [d.strip() for d in cells[2].split(",")] if causality == "parameter" else [cells[1]]
        if len(stated) != len(names):
            continue
        for name, d in zip(names, stated):
            v = vs[name]
            d = d.strip("`")
            try:
                number = float(d)
            except ValueError:
                number = None
            if number is not None:
                assert float(v.start) == pytest.approx(number, rel=1e-12), (name, d, v.start)
            elif v.type == "Enumeration":
                assert types[v.declaredType.name][int(v.start) - 1] == d, (name, d, v.start)
            elif v.type in ("String", "Boolean"):
                assert str(v.start).lower() == d.lower(), (name, d, v.start)
            else:
                continue
            checked += 1
    assert checked >= 25, checked
