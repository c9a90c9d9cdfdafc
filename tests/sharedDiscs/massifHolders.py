#!/usr/bin/env python3
"""The heap of a massif file (tests/sharedDiscs/massif.sh) by holder.

    massifHolders.py massif.file [snapshot] [-v]

(-v: the largest allocation sites of each holder)

At the peak snapshot (or the given detailed one) each allocation path of the
heap tree is put under the first holder whose pattern one of its frames
matches, the frames read from the allocation outwards: the rank's own World
(discDecomposition's split, build, hand-over), the whole scene read at
start-up (bodyScene::read: the scene's discs vector and the contacts as
read), the guard's last good state, the integrator's arrays, the coupling's
per-disc arrays (bedCoupling, exposure, flight rule, flux), the gather for a
write, Open MPI, the OpenFOAM mesh and fields. A measurement, not a test.
"""
import re
import sys

# (holder, frame pattern) in priority order: a path belongs to the first
# holder that one of its frames matches
HOLDERS = [
    ("gather for a write (completeScene)", r"completeScene|gatherStates|gatherContacts"),
    ("guard's last good state", r"guardLooked|keepLastGood|lastGood|StabilityGuard"),
    ("a World's contacts (the rank's; replicated and serial: the scene's)", r"fillContacts|discDecomposition::build"),
    ("integrator arrays", r"dda::ExplicitIntegrator|dda::Integrator|newIntegrator"),
    ("rank's World: discs, split, hand-over, halo exchange",
     r"discDecomposition::(split|handOver|resplit|assign|exchange|start|merge|sumContactLoads|advance|gatherCentres)"),
    ("whole scene as read (discs, contacts)", r"bodyScene::read|readDiscsCsv|readContacts|readRestart"),
    ("Open MPI", r"UPstream|ompi_|opal_|mca_|pmix|PMIx|MPI_"),
    ("OpenFOAM mesh-sized fields and mesh",
     r"GeometricField|fvPatchField|fvsPatchField|fvMesh|polyMesh|primitiveMesh|DimensionedField|Foam::Field<|fvMatrix|lduAddressing|lduMatrix|Foam::Time::"),
    ("coupling's per-disc arrays", r"bedCoupling|sedimentFlux|dda::Exposure|dda::BedMembership|bodyScene"),
    ("OpenFOAM other", r"Foam::"),
]


def snapshots(lines):
    out, cur = [], None
    for i, line in enumerate(lines):
        if line.startswith("snapshot="):
            cur = {"n": int(line.split("=")[1]), "start": i}
            out.append(cur)
        elif cur is not None and "=" in line and not line.startswith(" "):
            key, _, value = line.partition("=")
            cur[key] = value
    return out


def leaves(lines, start):
    """(bytes, frames innermost first) of each leaf of the tree at start"""
    stack = []
    i = start
    while i < len(lines) and not lines[i].startswith("n"):
        i += 1
    for line in lines[i:]:
        m = re.match(r"^( *)n(\d+): (\d+) (.*)$", line)
        if not m:
            break
        depth, children, size = len(m.group(1)), int(m.group(2)), int(m.group(3))
        del stack[depth:]
        stack.append(function(m.group(4)))
        if children == 0:
            yield size, stack[1:]


def function(frame):
    """the function's qualified name of a frame, its arguments left out (a
    pattern must not match an argument's type)"""
    frame = re.sub(r"^0x[0-9A-Fa-f]+: ", "", frame).replace("(anonymous namespace)", "anon")
    return frame if frame.startswith("(") else frame.split("(")[0]


def holder(frames):
    """(holder, site): site the project's innermost frame of the path (the
    frame that matched when none is the project's)"""
    for name, pattern in HOLDERS:
        for f in frames:
            if re.search(pattern, f):
                own = [g for g in frames if re.search(r"ddaFoam::|dda::|anon::", g)]
                return name, own[0] if own else f
    return "below massif's threshold or unnamed", ""


def main():
    lines = open(sys.argv[1]).read().split("\n")
    snaps = [s for s in snapshots(lines) if s.get("heap_tree") in ("peak", "detailed")]
    args = [a for a in sys.argv[2:] if a != "-v"]
    verbose = 8 if "-v" in sys.argv else 0
    if args:
        snap = next(s for s in snaps if s["n"] == int(args[0]))
    else:
        snap = max(snaps, key=lambda s: int(s["mem_heap_B"]))
    total = int(snap["mem_heap_B"])
    sums, sites = {}, {}
    for size, frames in leaves(lines, snap["start"]):
        name, site = holder(frames)
        sums[name] = sums.get(name, 0) + size
        sites.setdefault(name, {})
        sites[name][site] = sites[name].get(site, 0) + size
    print(f"snapshot {snap['n']} ({snap['heap_tree']}), heap {total / 1048576:.2f} MiB"
          f" + {int(snap['mem_heap_extra_B']) / 1048576:.2f} MiB malloc overhead")
    for name, size in sorted(sums.items(), key=lambda kv: -kv[1]):
        print(f"    {size / 1048576:7.2f} MiB  {name}")
        for site, b in sorted(sites[name].items(), key=lambda kv: -kv[1])[:verbose]:
            if b >= 0.05 * 1048576:
                print(f"        {b / 1048576:7.2f} MiB  {site[:150]}")


if __name__ == "__main__":
    main()
