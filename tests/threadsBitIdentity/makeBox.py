"""Writes <case>/constant/discs.csv (2000 discs, 40 rows of 50, diameters 0.9 - 1.1 of 5 mm,
1.15 d apart, odd rows shifted) and widens the settlingDiscs box to 0.3 m x 0.4 m with
kn = kt = 1e6 N/m in its ddaProperties."""
import re
import sys

case = sys.argv[1]
rows, per, d = 40, 50, 0.005
with open(case + "/constant/discs.csv", "w") as f:
    f.write("x,y,d\n")
    for r in range(rows):
        for i in range(per):
            k = r*per + i
            dk = d*(0.9 + 0.2*((k*7919) % 101)/100.0)
            f.write("%.6f,%.6f,%.6f\n" % (0.004 + i*1.15*d + 0.3*d*(r % 2), 0.004 + r*1.15*d, dk))

path = case + "/constant/ddaProperties"
text = open(path).read()
walls = """walls
(
    floor { start (0 0);    end (0.3 0); }
    left  { start (0 0);    end (0 0.4); }
    right { start (0.3 0);  end (0.3 0.4); }
);"""
text, n = re.subn(r"^walls\s*\(.*?^\);", walls, text, flags=re.S | re.M)
text, m = re.subn(r"\bkn\s+[0-9.e+-]+;", "kn 1e6;", text)
text, k = re.subn(r"\bkt\s+[0-9.e+-]+;", "kt 1e6;", text)
if (n, m, k) != (1, 1, 1):
    sys.exit("makeBox.py: walls, kn or kt not found once in " + path)
open(path, "w").write(text)
