"""What the single-grain tutorials' plotting scripts share: their tables read
by the column names of the '#' header line, the settings line, the default
file names, and the experimental Shields fits (physics.md, "Experimental
Shields curve"), each in its own variable.

    sys.path.insert(0, ...)        # tutorials/common: see shields_path below
    from shields import read_columns, table_paths, paphitis
"""
import math
import os
import sys


def read_columns(path):
    """(columns by the names of the first '#' line, as floats where they are
    numbers; the settings of a second '#' line 'settings: key value ...', or
    {})"""
    with open(path) as f:
        lines = [l.split() for l in f if l.strip()]
    comments = [l for l in lines if l[0] == "#"]
    header = comments[0][1:]
    words = comments[1][2:] if len(comments) > 1 and comments[1][1] == "settings:" else []
    settings = dict(zip(words[0::2], words[1::2]))
    rows = [l for l in lines if l[0] != "#"]
    table = {}
    for i, name in enumerate(header):
        col = [r[i] for r in rows]
        try:
            table[name] = [float(x) for x in col]
        except ValueError:
            table[name] = col
    return table, settings


def table_paths(script, utility, table, png):
    """(the .dat file, the .png file) of a plotting script's command line
    'script [table.dat [out.png]]': by default
    postProcessing/<utility>/0/<table> next to the script and png beside it."""
    here = os.path.dirname(os.path.abspath(script))
    dat = sys.argv[1] if len(sys.argv) > 1 else \
        os.path.join(here, "postProcessing", utility, "0", table)
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(dat), png)
    return dat, out


def paphitis(Re):
    """Paphitis (2001), mean curve: theta_cr at Re* = u* d/nu"""
    return 0.188/(1 + Re) + 0.0475*(1 - 0.699*math.exp(-0.015*Re))


def soulsby_whitehouse(Dstar):
    """Soulsby & Whitehouse (1997): theta_cr at D* = d ((s-1) g/nu^2)^(1/3)"""
    return 0.30/(1 + 1.2*Dstar) + 0.055*(1 - math.exp(-0.020*Dstar))


def brownlie(Rep):
    """Brownlie (1981): theta_cr at Re_p = sqrt((s-1) g d) d/nu"""
    return 0.22*Rep**-0.6 + 0.06*10**(-7.7*Rep**-0.6)


def shade_disagreement(ax):
    """The Re* < 1 band where the experimental fits disagree, and the
    diagram's axes limits (Re* 0.02 .. 1e4, theta 0.01 .. 2)."""
    ax.axvspan(1e-3, 1.0, color="0.93", zorder=-1)
    ax.text(0.026, 0.0115,
            "Below Re* ~ 1 the experimental\nfits disagree with one another\nby a factor of several",
            fontsize=9, va="bottom")
    ax.set_xlim(0.02, 1e4)
    ax.set_ylim(0.01, 2.0)
