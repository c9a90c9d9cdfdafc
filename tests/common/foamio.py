"""Small readers shared by the case tests' check scripts (no OpenFOAM
Python bindings needed): a patch's values of an ascii field file, and the
csv tables ddaFoam writes."""
import csv
import re


def patch_values(path, patch, n=None):
    """The 'value' entry of boundaryField/<patch> of an ascii OpenFOAM
    field file: a list of floats (scalar field) or of 3-tuples (vector
    field). A uniform value is repeated n times (n required then)."""
    text = open(path).read()
    start = text.index("boundaryField")
    m = re.search(r"\n\s*" + re.escape(patch) + r"\s*\n\s*\{", text[start:])
    if not m:
        raise KeyError(f"{path}: no patch {patch}")
    body = text[start + m.end():]
    v = body.index("value")
    rest = body[v + len("value"):].lstrip()
    if rest.startswith("uniform"):
        rest = rest[len("uniform"):].lstrip()
        if rest.startswith("("):
            val = tuple(float(x) for x in rest[1:rest.index(")")].split())
        else:
            val = float(rest.split(";")[0])
        if n is None:
            raise ValueError(f"{path}: {patch} is uniform; give n")
        return [val] * n
    m = re.match(r"nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", rest)
    if not m:
        raise ValueError(f"{path}: cannot read the value of {patch}")
    count = int(m.group(2))
    data = rest[m.end():]
    if m.group(1) == "scalar":
        vals = [float(x) for x in data.split(")")[0].split()[:count]]
    else:
        vals = [tuple(float(x) for x in t.split())
                for t in re.findall(r"\(([^()]*)\)", data)[:count]]
    if len(vals) != count:
        raise ValueError(f"{path}: {patch}: {len(vals)} values, expected {count}")
    return vals


def read_csv(path):
    """A csv file with a header line as a list of dicts of floats."""
    with open(path) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
