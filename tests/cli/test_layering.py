#!/usr/bin/env python3
"""The layering rule (README, Architecture): the core (src/ outside src/app, include/) includes nothing
of models/ and names no field; the models include no solver, run or output header. The compiler enforces
the first half (holdfast_core's include path has no models/); this test keeps all of it visible."""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1])
core = [p for p in list((root / "src").rglob("*.[ch]pp")) + list((root / "include").rglob("*.hpp"))
        if "app" not in p.relative_to(root).parts[:2]]
models = list((root / "models").rglob("*.[ch]pp"))
assert core and models, "no sources found"
field = re.compile(r'"(velocity|pressure|water|soil|displacement|solid_velocity)"')
driver = re.compile(r'#include\s*"holdfast/(SimpleSolver|SolverDefaults|Simulation|Output|Xdmf)\.hpp"')
bad = []
for p in core:
    for i, line in enumerate(p.read_text().splitlines(), 1):
        if re.search(r'#include\s*"models/', line):
            bad.append(f"{p.relative_to(root)}:{i}: the core includes a model: {line.strip()}")
        if field.search(line.split("//")[0]):
            bad.append(f"{p.relative_to(root)}:{i}: the core names a field: {line.strip()}")
for p in models:
    for i, line in enumerate(p.read_text().splitlines(), 1):
        if driver.search(line):
            bad.append(f"{p.relative_to(root)}:{i}: a model includes a driver or output header: {line.strip()}")
print("\n".join(bad) if bad else f"layering: {len(core)} core and {len(models)} model files clean")
print(f"{0 if bad else 1} passed, {1 if bad else 0} failed")
sys.exit(1 if bad else 0)
