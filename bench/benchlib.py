"""Helpers the bench scripts share: timing whole runs side by side, reading report figures."""
import statistics, subprocess, time


def get(d, dotted):
    for k in dotted.split("."):
        d = d[k]
    return d


def run_once(cmd):
    t0 = time.perf_counter()
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    elapsed = time.perf_counter() - t0
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({r.returncode}): {r.stderr.strip()[-400:]}")
    return elapsed


def timed_pair(a, b, repeat):
    """Median wall times of commands a and b, run alternately so that drift hits both alike."""
    ta, tb = [], []
    for _ in range(repeat):
        ta.append(run_once(a))
        tb.append(run_once(b))
    return statistics.median(ta), statistics.median(tb)


def gmsh_version():
    r = subprocess.run(["gmsh", "--version"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return r.stdout.strip()


def gmsh_frontal_delaunay(step, msh, h, h_min):
    """Gmsh's Frontal-Delaunay command line at target h: sizes clamped to [h_min, h] (its own sizes
    from the CAD are far larger); OCCTargetUnit M keeps the STEP file's metres."""
    return ["gmsh", "-2", step, "-format", "msh41", "-setnumber", "Mesh.Algorithm", "6",
            "-clmin", str(h_min), "-clmax", str(h), "-setstring", "Geometry.OCCTargetUnit", "M", "-o", msh]
