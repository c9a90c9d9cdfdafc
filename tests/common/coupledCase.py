#!/usr/bin/env python3
"""Turns a copy of tutorials/channel/singleGrain into a short coupled run in
which the loose grain moves: the lid at a constant 4 times the threshold
speed (u* -> 2 u*_cr once the shear has diffused to the bed), from rest to
endTime 0.05 s (the grain starts at 0.025 s and rolls over 4 fixed grains,
before the end of the row), written every 0.025 s; with a decomposeParDict splitting the
bed in two at x = L/2, through the loose grain.
    coupledCase.py CASE [endTime [writeInterval]]"""
import os
import re
import sys

case = sys.argv[1]
endTime = sys.argv[2] if len(sys.argv) > 2 else "0.05"
writeInterval = sys.argv[3] if len(sys.argv) > 3 else "0.025"
path = os.path.join(case, "0.orig", "U")
text = open(path).read()
uCr = float(re.search(r"table\s*\(\s*\(0 \(([0-9.eE+-]+)", text).group(1)) / 0.93**2
text = re.sub(r"lid\s*\{.*?\n    \}", f"lid {{ type fixedValue; value uniform ({4 * uCr:.10g} 0 0); }}",
              text, flags=re.S)
open(path, "w").write(text)
path = os.path.join(case, "system", "controlDict")
text = open(path).read()
for key, value in (("endTime", endTime), ("writeInterval", writeInterval)):
    text = re.sub(rf"^{key}\s+[^;]*;", f"{key} {value};", text, flags=re.M)
open(path, "w").write(text)
with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
    f.write("""FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method          simple;
coeffs          { n (2 1 1); }
""")
