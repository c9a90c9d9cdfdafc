"""makeBox.py CASE [ROWS PER DX DY SHIFT WIDTH]

Writes CASE/constant/discs.csv: ROWS rows of PER discs (diameters 0.9 - 1.1 of d = 5 mm, a
fixed pattern), DX d apart in a row, rows DY d apart, odd rows shifted by SHIFT d; and widens
the settlingDiscs box to WIDTH x 0.6 m with kn = kt = 1e6 N/m in CASE/constant/ddaProperties.
Defaults (the case test): 40 50 1.15 1.15 0.3 0.3. The 20,000-disc box of docs/performance.md
("Threads"): 100 200 1.1 0.95 0.55 1.13."""
import re
import sys

case = sys.argv[1]
rows, per = (int(a) for a in (sys.argv[2:4] or ["40", "50"]))
dx, dy, shift, width = (float(a) for a in (sys.argv[4:8] or ["1.15", "1.15", "0.3", "0.3"]))
d = 0.005
with open(case + "/constant/discs.csv", "w") as f:
    f.write("x,y,d\n")
    for r in range(rows):
        for i in range(per):
            k = r*per + i
            dk = d*(0.9 + 0.2*((k*7919) % 101)/100.0)
            f.write("%.6f,%.6f,%.6f\n" % (0.0035 + i*dx*d + shift*d*(r % 2),
                                          0.003 + r*dy*d, dk))

path = case + "/constant/ddaProperties"
text = open(path).read()
walls = """walls
(
    floor { start (0 0);    end (%g 0); }
    left  { start (0 0);    end (0 0.6); }
    right { start (%g 0);  end (%g 0.6); }
);""" % (width, width, width)
text, n = re.subn(r"^walls\s*\(.*?^\);", walls, text, flags=re.S | re.M)
text, m = re.subn(r"\bkn\s+[0-9.e+-]+;", "kn 1e6;", text)
text, k = re.subn(r"\bkt\s+[0-9.e+-]+;", "kt 1e6;", text)
if (n, m, k) != (1, 1, 1):
    sys.exit("makeBox.py: walls, kn or kt not found once in " + path)
open(path, "w").write(text)
