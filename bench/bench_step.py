"""Cost of one real-time step (dt = 1 ms) per muscle-step, for every model, N = 1, 100,
1000, 10000 muscles, next to OpenSim 4.6 (Millard2012EquilibriumMuscle), MuJoCo
(<muscle> actuators) and a C reference of the baseline's own equations
(bench/c_reference/, compiled here with the system's C compiler; its trajectory is
checked against ours before it is timed), stepped the same way: one call per 1 ms step
with new inputs each step, during a 2 Hz, 3 mm length oscillation at full activation;
only the step call is timed. With --against REV, the same models at another commit too (a git worktree of REV,
stepped in a process of its own): the old code beside the new on the same machine at
the same time.

Measured side by side in one run, in interleaved rounds (this is a shared 2-vCPU VM;
interleaving keeps slow spells from landing on one engine): each figure is the median
over rounds of the median step time in a round. Ratios are against wfm-exp (parallel)
at the same N. Prints a table and one JSON line per figure.

Run: bash scripts/bench.sh bench/bench_step.py   (installs OpenSim and MuJoCo on first use)
     bash scripts/bench.sh bench/bench_step.py --engines --sizes 1000 --against HEAD~1
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set
from wfm_core.physics.declare import decay_factors
from wfm_core.resources import DEFAULT_MODEL, DEFAULT_PARAMETER_SET

ROOT = Path(__file__).resolve().parents[1]
PARAMS = ROOT / "config" / "parameter_sets" / "herzog_leonard2002_cat_soleus.yaml"
DEFAULT = "default"  # the product's default set (wfm_core.resources), in place of the cat set
# (kind, WFM topology, WFM CE law, set): None takes the set's own (the cat set's CE law is
# force_velocity); the damper row shows what the force-velocity CE costs; the last row is
# what muscle_node steps by default (its hold mechanisms and series element).
MODELS = [("wfm-exp", "parallel", None, None), ("wfm-exp", "parallel", "damper", None),
          ("wfm-exp", "literal", None, None), ("wfm-linear", "parallel", None, None),
          ("series-titin", None, None, None), ("hill", None, None, None), (DEFAULT_MODEL, None, None, DEFAULT)]
BASELINE = "wfm-exp (parallel)"
DT = 1e-3  # s
AMPLITUDE, FREQUENCY = 3e-3, 2.0  # m, Hz
ENGINES = ("c", "mujoco", "opensim")
C_SOURCE = ROOT / "bench" / "c_reference" / "wfm_exp_parallel.c"
# The C build: optimised for this CPU as numba compiles ours, without contracting a * b +
# c into one rounding (neither does numba), so that both compute the same numbers.
C_FLAGS = ("-O3", "-march=native", "-ffp-contract=off", "-fno-math-errno", "-shared", "-fPIC")
# The C reference's trajectory against ours before it is timed: CHECK_STEPS steps of the
# oscillation from the same state; they must agree within CHECK_TOLERANCE of l_opt in
# CE length (the solver's own tolerance is 1e-9 l_opt).
CHECK_STEPS, CHECK_TOLERANCE = 2000, 1e-9
C_LABEL = "C reference (wfm-exp parallel)"


def length_at(k: int, base: np.ndarray) -> np.ndarray:
    return base + AMPLITUDE * np.sin(2 * np.pi * FREQUENCY * k * DT)


@dataclass
class Entry:
    name: str
    n: int
    step: Callable[[int], None]  # step(k): the k-th step, inputs set outside the timed call
    prepare: Callable[[int], None] = lambda k: None
    k: int = 0  # steps taken so far (the oscillation goes on from there)

    def measure(self, seconds: float, min_steps: int) -> float:
        """The median of one step's wall time [s] over `seconds` (at least min_steps)."""
        samples = []
        t_end = time.perf_counter() + seconds
        while time.perf_counter() < t_end or len(samples) < min_steps:
            self.prepare(self.k)
            t0 = time.perf_counter()
            self.step(self.k)
            samples.append(time.perf_counter() - t0)
            self.k += 1
        return float(np.median(samples))


def model_label(kind: str, topology: str | None, ce_law: str | None, pset: str | None = None) -> str:
    if pset == DEFAULT:
        return f"the default ({kind}, its fitted set)"
    return f"{kind} ({topology}{f', {ce_law} CE' if ce_law else ''})" if topology else kind


def set_path(root: Path, pset: str | None) -> Path:
    return root / "config" / DEFAULT_PARAMETER_SET if pset == DEFAULT else root / PARAMS.relative_to(ROOT)


def our_model(kind: str, topology: str | None, ce_law: str | None, pset_name: str | None, n: int) -> Entry:
    pset = load_parameter_set(set_path(ROOT, pset_name))
    if ce_law is not None:
        pset = pset.with_options(wfm_ce_law=ce_law)
    model = make_model(kind, pset, topology=topology)
    base = model.p["reference_length"] + np.linspace(-2e-3, 2e-3, n)
    holder = {"state": model.initial_state(1.0, base), "length": base}
    activation = np.ones(n)

    def prepare(k):
        holder["length"] = length_at(k, base)

    def step(k):
        holder["state"] = model.step(holder["state"], activation, holder["length"], DT)

    return Entry(model_label(kind, topology, ce_law, pset_name), n, step, prepare)


# The --against worker: this file's our_model and Entry.measure, run in the other tree
# with that tree's wfm_core (only its public API: load_parameter_set, make_model,
# initial_state, step). It reads "kind topology ce_law set n seconds" lines (set: a
# parameter file in that tree) and answers each with the median step time [s].
WORKER = """
import os, sys, time
import numpy as np
sys.path.insert(0, ".")
from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set
DT, AMPLITUDE, FREQUENCY = {dt!r}, {amplitude!r}, {frequency!r}
models = {{}}
for line in sys.stdin:
    kind, topology, ce_law, params, n, seconds = line.split()
    key = (kind, topology, ce_law, params, int(n))
    if key not in models and not os.path.exists(params):  # a set that tree does not have
        print("nan", flush=True)
        continue
    if key not in models:
        pset = load_parameter_set(params)
        if ce_law != "-":
            pset = pset.with_options(wfm_ce_law=ce_law)
        model = make_model(kind, pset, topology=None if topology == "-" else topology)
        base = model.p["reference_length"] + np.linspace(-2e-3, 2e-3, int(n))
        models[key] = [model, model.initial_state(1.0, base), base, 0]
    entry = models[key]
    model, state, base, k = entry
    activation = np.ones(int(n))
    samples = []
    t_end = time.perf_counter() + float(seconds)
    while time.perf_counter() < t_end or len(samples) < 3:
        length = base + AMPLITUDE * np.sin(2 * np.pi * FREQUENCY * k * DT)
        t0 = time.perf_counter()
        state = model.step(state, activation, length, DT)
        samples.append(time.perf_counter() - t0)
        k += 1
    entry[1], entry[3] = state, k
    print(float(np.median(samples)), flush=True)
"""


class OtherTree:
    """The models at another commit: a detached git worktree of `rev` in a temporary
    folder, and one worker process there; removed again by `close`."""

    def __init__(self, rev: str):
        self.rev = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", rev], check=True,
                                  capture_output=True, text=True).stdout.strip()
        self.folder = Path(tempfile.mkdtemp(prefix="bench_step_")) / self.rev
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(self.folder), self.rev],
                       check=True, capture_output=True)
        script = WORKER.format(dt=DT, amplitude=AMPLITUDE, frequency=FREQUENCY)
        self.worker = subprocess.Popen([sys.executable, "-c", script], cwd=self.folder, stdin=subprocess.PIPE,
                                       stdout=subprocess.PIPE, text=True)

    def entry(self, kind: str, topology: str | None, ce_law: str | None, pset: str | None, n: int) -> Entry:
        entry = Entry(f"{model_label(kind, topology, ce_law, pset)} @{self.rev}", n, lambda k: None)
        request = f"{kind} {topology or '-'} {ce_law or '-'} {set_path(self.folder, pset)} {n}"

        def measure(seconds: float, min_steps: int) -> float:
            self.worker.stdin.write(f"{request} {seconds}\n")
            self.worker.stdin.flush()
            answer = self.worker.stdout.readline()
            if not answer:
                raise RuntimeError(f"the worker at {self.rev} stopped")
            return float(answer)

        entry.measure = measure
        return entry

    def close(self) -> None:
        self.worker.stdin.close()
        self.worker.wait(timeout=60)
        subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(self.folder)], check=True)


class CReference:
    """bench/c_reference/wfm_exp_parallel.c built in a temporary folder with `cc`, beside
    a params.h made from the model's parameter record (one double per field, in the
    record's order: the record's bytes are the C struct)."""

    def __init__(self, compiler: str):
        import ctypes

        self.model = make_model("wfm-exp", load_parameter_set(PARAMS), topology="parallel")
        if self.model.variant != (0, 0, 1, 0):
            raise SystemExit(f"the C reference is written for variant (0, 0, 1, 0), the set gives {self.model.variant}")
        self.records = np.ascontiguousarray(self.model.records[:1])
        self.decay = np.ascontiguousarray(decay_factors(self.records, self.model.physics.DECAYS, DT))
        self.folder = Path(tempfile.mkdtemp(prefix="bench_step_c_"))
        header = "".join(self._struct(name, dtype) for name, dtype in (("params", self.records.dtype),
                                                                       ("decays", self.decay.dtype)))
        (self.folder / "params.h").write_text(header)
        library = self.folder / "wfm_exp_parallel.so"
        subprocess.run([compiler, *C_FLAGS, "-I", str(self.folder), str(C_SOURCE), "-o", str(library), "-lm"],
                       check=True, capture_output=True, text=True)
        self.compiler = subprocess.run([compiler, "--version"], capture_output=True, text=True).stdout.split("\n")[0]
        lib = ctypes.CDLL(str(library))
        self.function = lib.wfm_exp_parallel_step
        pointer = ctypes.c_void_p
        self.function.argtypes = (pointer, pointer, pointer, ctypes.c_double, ctypes.c_size_t, pointer, pointer)
        self.function.restype = ctypes.c_int

    @staticmethod
    def _struct(name: str, dtype: np.dtype) -> str:
        if any(dtype[f] != np.float64 for f in dtype.names) or dtype.itemsize != 8 * len(dtype.names):
            raise SystemExit(f"the {name} record is not packed doubles: {dtype}")
        return f"struct {name} {{\n" + "".join(f"    double {f};\n" for f in dtype.names) + "};\n"

    def step(self, state: np.ndarray, activation: np.ndarray, length: np.ndarray) -> None:
        failed = self.function(state.ctypes.data, activation.ctypes.data, length.ctypes.data, DT, state.shape[1],
                               self.records.ctypes.data, self.decay.ctypes.data)
        if failed:
            raise RuntimeError(f"the C reference's solve found no bracket for {failed} muscles")

    def check(self, n: int) -> dict:
        """Both from the same state through CHECK_STEPS steps: the largest difference of
        CE length [m] and of total force [N] (ours, from each side's state)."""
        base = self.model.p["reference_length"] + np.linspace(-2e-3, 2e-3, n)
        ours = self.model.initial_state(1.0, base)
        theirs = np.ascontiguousarray(ours, dtype=np.float64).copy()
        activation = np.ones(n)
        worst_ce = worst_force = 0.0
        for k in range(CHECK_STEPS):
            length = length_at(k, base)
            ours = self.model.step(ours, activation, length, DT)
            self.step(theirs, activation, length)
            worst_ce = max(worst_ce, float(np.max(np.abs(ours[1] - theirs[1]))))
            forces = [self.model.outputs(x, length)["total_force"] for x in (ours, theirs)]
            worst_force = max(worst_force, float(np.max(np.abs(forces[0] - forces[1]))))
        l_opt = float(self.model.p["optimal_fiber_length"])
        return {"bench": "step_c_check", "steps": CHECK_STEPS, "n_muscles": n, "max_ce_difference_m": worst_ce,
                "max_force_difference_N": worst_force, "tolerance_m": CHECK_TOLERANCE * l_opt,
                "agrees": worst_ce <= CHECK_TOLERANCE * l_opt, "compiler": self.compiler,
                "flags": " ".join(C_FLAGS)}

    def entry(self, n: int) -> Entry:
        base = self.model.p["reference_length"] + np.linspace(-2e-3, 2e-3, n)
        holder = {"state": np.ascontiguousarray(self.model.initial_state(1.0, base), dtype=np.float64).copy(),
                  "length": base}
        activation = np.ones(n)

        def prepare(k):
            holder["length"] = length_at(k, base)

        def step(k):
            self.step(holder["state"], activation, holder["length"])

        return Entry(C_LABEL, n, step, prepare)

    def close(self) -> None:
        import shutil

        shutil.rmtree(self.folder, ignore_errors=True)


def opensim_entry(n: int) -> Entry:
    """n Millard2012EquilibriumMuscles (cat soleus size), each from ground to a body on a
    prescribed slider (the length), excitation 1 by a PrescribedController; one
    Manager.integrate per 1 ms step, default integrator (Runge-Kutta-Merson)."""
    import opensim as osim

    osim.Logger.setLevelString("error")
    p = load_parameter_set(PARAMS)
    model = osim.Model()
    model.setGravity(osim.Vec3(0, 0, 0))
    controller = osim.PrescribedController()
    ref = p.si("reference_length")
    for i in range(n):
        body = osim.Body(f"b{i}", 0.01, osim.Vec3(0), osim.Inertia(1e-6))
        model.addBody(body)
        joint = osim.SliderJoint(f"j{i}", model.getGround(), osim.Vec3(0), osim.Vec3(0), body, osim.Vec3(0),
                                 osim.Vec3(0))
        coord = joint.updCoordinate()
        coord.setName(f"q{i}")
        coord.setPrescribedFunction(osim.Sine(AMPLITUDE, 2 * np.pi * FREQUENCY, 0.0, ref))
        coord.setDefaultIsPrescribed(True)
        model.addJoint(joint)
        muscle = osim.Millard2012EquilibriumMuscle(
            f"m{i}", p.si("max_isometric_force"), p.si("optimal_fiber_length"), p.si("tendon_slack_length"),
            p.si("pennation_angle_at_optimal"))
        muscle.addNewPathPoint("origin", model.getGround(), osim.Vec3(0, 0, 0))
        muscle.addNewPathPoint("insertion", body, osim.Vec3(0, 0, 0))
        model.addForce(muscle)
        controller.addActuator(muscle)
        controller.prescribeControlForActuator(f"m{i}", osim.Constant(1.0))
    model.addController(controller)
    state = model.initSystem()
    model.equilibrateMuscles(state)
    manager = osim.Manager(model)
    state.setTime(0.0)
    manager.initialize(state)

    keep_alive = (model, controller, state)  # the Manager holds raw pointers into these

    def step(k, _owned=keep_alive):
        manager.integrate((k + 1) * DT)

    return Entry("OpenSim Millard2012", n, step)


def mujoco_entry(n: int) -> Entry:
    """n <muscle> actuators, each on its own slide joint; qpos and qvel set to the length
    and its rate before each mj_step (outside the timing)."""
    import mujoco

    p = load_parameter_set(PARAMS)
    ref = p.si("reference_length")
    bodies = "".join(f'<body name="b{i}"><joint name="j{i}" type="slide" axis="1 0 0"/>'
                     f'<geom type="sphere" size="0.01" mass="0.01" contype="0" conaffinity="0"/></body>'
                     for i in range(n))
    muscles = "".join(f'<muscle name="m{i}" joint="j{i}" force="{p.si("max_isometric_force")}" '
                      f'lengthrange="{ref - 0.01} {ref + 0.01}" ctrllimited="true" ctrlrange="0 1"/>'
                      for i in range(n))
    xml = (f'<mujoco><option timestep="{DT}" gravity="0 0 0"/><worldbody>{bodies}</worldbody>'
           f"<actuator>{muscles}</actuator></mujoco>")
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    data.ctrl[:] = 1.0
    base = np.full(n, ref)

    def prepare(k):
        data.qpos[:] = length_at(k, base)
        data.qvel[:] = AMPLITUDE * 2 * np.pi * FREQUENCY * np.cos(2 * np.pi * FREQUENCY * k * DT)

    def step(k):
        mujoco.mj_step(model, data)

    return Entry(f"MuJoCo {mujoco.__version__} muscle", n, step, prepare)


def versions() -> dict[str, str]:
    import numba

    out = {"python": platform.python_version(), "numpy": np.__version__, "numba": numba.__version__}
    for name in ("opensim", "mujoco"):
        try:
            module = __import__(name)
            out[name] = str(getattr(module, "__version__", "?"))
        except ImportError:
            out[name] = "not installed"
    return out


def cpu_model() -> str:
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.machine()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", type=int, nargs="+", default=[1, 100, 1000, 10000])
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--seconds", type=float, default=0.2, help="time per figure per round [s]")
    parser.add_argument("--opensim-max", type=int, default=100,
                        help="largest N for OpenSim (its step grows faster than N: 35 ms at 100)")
    parser.add_argument("--engines", nargs="*", choices=ENGINES, default=list(ENGINES),
                        help="what to measure besides our models (none: just ours)")
    parser.add_argument("--against", metavar="REV", help="also measure our models at this git revision")
    args = parser.parse_args()

    c_reference, c_check = None, None
    if "c" in args.engines:
        import shutil

        compiler = shutil.which("cc")
        if compiler is None:
            print("# C reference: not run (no C compiler `cc` on PATH)")
        else:
            c_reference = CReference(compiler)
            c_check = c_reference.check(min(args.sizes[-1], 100))
            print(json.dumps(c_check))
            if not c_check["agrees"]:
                c_reference.close()
                raise SystemExit(f"the C reference differs from ours by {c_check['max_ce_difference_m']:.3g} m of CE "
                                 f"length over {CHECK_STEPS} steps (tolerance {c_check['tolerance_m']:.3g} m)")
    other = OtherTree(args.against) if args.against else None
    entries: list[Entry] = []
    for n in args.sizes:
        for kind, topology, ce_law, pset in MODELS:
            entries.append(our_model(kind, topology, ce_law, pset, n))
            if other is not None:
                entries.append(other.entry(kind, topology, ce_law, pset, n))
        if c_reference is not None:
            entries.append(c_reference.entry(n))
        if "mujoco" in args.engines:
            entries.append(mujoco_entry(n))
        if "opensim" in args.engines and n <= args.opensim_max:
            entries.append(opensim_entry(n))

    rounds: dict[tuple[str, int], list[float]] = {}
    try:
        for e in entries:  # warm-up: compiled code loaded, caches filled
            e.measure(0.02, 3)
        for _ in range(args.rounds):
            for e in entries:
                rounds.setdefault((e.name, e.n), []).append(e.measure(args.seconds, 3))
    finally:
        if other is not None:
            other.close()
        if c_reference is not None:
            c_reference.close()
    figures = {key: float(np.median(v)) for key, v in rounds.items()}

    names = list(dict.fromkeys(e.name for e in entries))
    print(f"# bench_step {time.strftime('%Y-%m-%d')}, {cpu_model()}, {os.cpu_count()} CPUs, "
          + ", ".join(f"{k} {v}" for k, v in versions().items()))
    print(f"# ns per muscle-step (x ratio to {BASELINE} at the same N); median of {args.rounds} rounds")
    if c_check is not None:
        print(f"# {C_LABEL}: {c_check['compiler']}, {c_check['flags']}; over {CHECK_STEPS} steps its CE length "
              f"differs from ours by at most {c_check['max_ce_difference_m']:.3g} m, its force by "
              f"{c_check['max_force_difference_N']:.3g} N")
    print("| model | " + " | ".join(f"N={n}" for n in args.sizes) + " |")
    print("|---|" + "---|" * len(args.sizes))
    for name in names:
        cells = []
        for n in args.sizes:
            if (name, n) not in figures:
                cells.append("not run")
                continue
            per = figures[(name, n)] / n * 1e9
            cells.append(f"{per:,.0f} (x{figures[(name, n)] / figures[(BASELINE, n)]:.2f})")
        print(f"| {name} | " + " | ".join(cells) + " |")
    for (name, n), seconds in figures.items():
        print(json.dumps({"bench": "step", "engine": name, "n_muscles": n, "step_s": seconds,
                          "per_muscle_step_ns": seconds / n * 1e9,
                          "ratio_to_wfm_exp": seconds / figures[(BASELINE, n)],
                          "rounds_s": rounds[(name, n)]}))
    if other is not None:
        # The best round beside the median: on a shared VM a slow spell can take the
        # median of one side, while each side's best round is its least disturbed.
        print(f"# this tree against @{other.rev}: its time over the other's (below 1: faster here), "
              "median round / best round")
        print("| model | " + " | ".join(f"N={n}" for n in args.sizes) + " |")
        print("|---|" + "---|" * len(args.sizes))
        for kind, topology, ce_law, pset in MODELS:
            name = model_label(kind, topology, ce_law, pset)
            pairs = [((name, n), (f"{name} @{other.rev}", n)) for n in args.sizes]
            ratios = [figures[ours] / figures[theirs] for ours, theirs in pairs]
            best = [min(rounds[ours]) / min(rounds[theirs]) for ours, theirs in pairs]
            print(f"| {name} | " + " | ".join(f"x{r:.2f} / x{b:.2f}" for r, b in zip(ratios, best)) + " |")
            for n, ratio, best_ratio in zip(args.sizes, ratios, best):
                print(json.dumps({"bench": "step_against", "engine": name, "n_muscles": n, "against": other.rev,
                                  "ratio_to_against": ratio, "best_round_ratio": best_ratio}))
    if 1000 in args.sizes:
        base = figures[(BASELINE, 1000)] / 1000 * 1e9
        c_ratio = ({"wfm_exp_x_c_reference_at_1000": figures[(BASELINE, 1000)] / figures[(C_LABEL, 1000)]}
                   if (C_LABEL, 1000) in figures else {})
        print(json.dumps({"bench": "step_summary", "wfm_exp_ns_at_1000": base, **c_ratio,
                          **{f"{name}_x_wfm_exp_at_1000": figures[(name, 1000)] / figures[(BASELINE, 1000)]
                             for name in names if (name, 1000) in figures}}))


if __name__ == "__main__":
    main()
