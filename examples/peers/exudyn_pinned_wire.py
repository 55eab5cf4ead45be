"""The pinned wire of examples/lines/pinned-wire-600m.toml in Exudyn (an open ANCF code), for
the outside check in docs/performance.md ("Scaling and memory"): static sag under gravity,
first vertical eigenfrequencies, and CPU per Newmark step of the same free vibration that
`cargo bench -p integration-tests --bench scaling -- wire` runs in contactline.

Exudyn is not a dependency of the project. Install it in a throwaway venv outside the repo:

    python3 -m venv /tmp/exudyn-venv && /tmp/exudyn-venv/bin/pip install exudyn numpy scipy
    taskset -c 0 /tmp/exudyn-venv/bin/python examples/peers/exudyn_pinned_wire.py [LINE.toml]

The model: Exudyn's 3D ANCF cable element (ObjectANCFCable, nodes NodePointSlope1 with
position and slope), positions of both end nodes fixed by coordinate constraints, slopes free;
the design tension as prestrain (referenceAxialStrain = -T/EA, axial force EA(eps - eps0)).

Scenario of the timed run (identical in the bench): the static equilibrium under gravity,
released with a vertical velocity v0 sin(pi x / L) (v0 = 0.1 m/s), Newmark average
acceleration (beta 1/4, gamma 1/2), dt 0.5 ms, modified Newton, sparse LU, one thread,
400 steps. Exudyn's own Newton tolerances are kept (its defaults), ours are the Catenary
FMU's defaults; both print Newton iterations where they can.

Frequencies: free vibration without gravity from the straight prestressed wire displaced by
a sin(n pi x / L) (a = 1 cm), period from the upward zero crossings of the node at L/(2n),
400 steps a period (Newmark period error (2 pi / 400)^2 / 12 = 2e-5).
"""

import math
import sys
import time
import tomllib
from pathlib import Path

import numpy as np
import exudyn as exu
from exudyn.itemInterface import ObjectANCFCable
from exudyn.beams import GenerateBeamElementsAlongLine

V0 = 0.1  # m/s, amplitude of the initial velocity of the timed run
STEPS = 400
DT = 5e-4
AMPLITUDE = 0.01  # m, initial displacement of the frequency runs


def wire_of(path):
    line = tomllib.loads(Path(path).read_text())
    wire = line["wires"]["contact"]
    (span,) = line["span_types"].values()
    return {
        "L": span["length"],
        "rho_a": wire["mass_per_length"],
        "ea": wire["axial_stiffness"],
        "ei": wire["bending_stiffness"],
        "T": wire["tension"],
        "h": wire["element_length"],
        "g": line["gravity"],
    }


def build(w, gravity):
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    n = round(w["L"] / w["h"])
    cable = ObjectANCFCable(
        massPerLength=w["rho_a"],
        bendingStiffness=w["ei"],
        axialStiffness=w["ea"],
        referenceAxialStrain=-w["T"] / w["ea"],
    )
    pinned = [True, True, True, False, False, False]
    beam = GenerateBeamElementsAlongLine(
        mbs,
        [0.0, 0.0, 0.0],
        [w["L"], 0.0, 0.0],
        n,
        cable,
        gravity=[0.0, 0.0, -w["g"] if gravity else 0.0],
        groundConstraintsStart=pinned,
        groundConstraintsEnd=pinned,
    )
    mbs.Assemble()
    return sc, mbs, beam["nodes"], n


def settings(steps, dt):
    s = exu.SimulationSettings()
    s.linearSolver.solverType = exu.LinearSolverType.EigenSparse
    s.parallel.numberOfThreads = 1
    s.solution.file.write = False
    s.show.computationTime = False
    s.timeIntegration.verboseMode = 0
    s.staticSolver.verboseMode = 0
    s.timeIntegration.numberOfSteps = steps
    s.timeIntegration.endTime = steps * dt
    s.timeIntegration.generalizedAlpha.useNewmark = True
    s.timeIntegration.generalizedAlpha.newmarkBeta = 0.25
    s.timeIntegration.generalizedAlpha.newmarkGamma = 0.5
    s.timeIntegration.generalizedAlpha.computeInitialAccelerations = True
    s.timeIntegration.newton.useModifiedNewton = True
    return s


def node_z(mbs, node):
    return mbs.GetNodeOutput(node, exu.OutputVariableType.Position)[2]


def static_sag(w):
    sc, mbs, nodes, n = build(w, gravity=True)
    s = settings(1, DT)
    # 30 m of sag from a straight start: many small load steps.
    s.staticSolver.numberOfLoadSteps = 40
    t = time.process_time()
    mbs.SolveStatic(s)
    cpu = time.process_time() - t
    return -node_z(mbs, nodes[n // 2]), cpu, (sc, mbs, nodes, n)


def set_initial(mbs, nodes, w, displacement=None, velocity=None):
    """Initial ODE2 coordinates (displacements from the reference) and velocities per node."""
    q = np.array(mbs.systemData.GetODE2Coordinates(configuration=exu.ConfigurationType.Initial))
    v = np.zeros_like(q)
    for node in nodes:
        i = mbs.GetNodeODE2Index(node)
        x = mbs.GetNodeOutput(node, exu.OutputVariableType.Position, configuration=exu.ConfigurationType.Reference)[0]
        if displacement is not None:
            z, dz = displacement(x)
            q[i + 2] += z
            q[i + 5] += dz
        if velocity is not None:
            vz, dvz = velocity(x)
            v[i + 2] = vz
            v[i + 5] = dvz
    mbs.systemData.SetODE2Coordinates(q.tolist(), configuration=exu.ConfigurationType.Initial)
    mbs.systemData.SetODE2Coordinates_t(v.tolist(), configuration=exu.ConfigurationType.Initial)


def timed_run(w, static):
    sc, mbs, nodes, n = static
    # Start from the static equilibrium: current -> initial.
    q = mbs.systemData.GetODE2Coordinates(configuration=exu.ConfigurationType.Current)
    mbs.systemData.SetODE2Coordinates(q, configuration=exu.ConfigurationType.Initial)
    k = math.pi / w["L"]
    set_initial(mbs, nodes, w, velocity=lambda x: (V0 * math.sin(k * x), V0 * k * math.cos(k * x)))
    s = settings(STEPS, DT)
    solver = exu.MainSolverImplicitSecondOrder()
    t, wall = time.process_time(), time.perf_counter()
    solver.SolveSystem(mbs, s)
    cpu, wall = time.process_time() - t, time.perf_counter() - wall
    newton = solver.it.newtonStepsCount / STEPS
    jacobians = solver.it.newtonJacobiCount / STEPS
    tolerance = (s.timeIntegration.newton.relativeTolerance, s.timeIntegration.newton.absoluteTolerance)
    return cpu, wall, newton, jacobians, tolerance


def frequency(w, mode):
    sc, mbs, nodes, n = build(w, gravity=False)
    k = mode * math.pi / w["L"]
    c = math.sqrt(w["T"] / w["rho_a"])
    f_string = mode * c / (2.0 * w["L"])
    periods = 2.2
    steps = round(periods * 400)
    dt = 1.0 / (f_string * 400)
    set_initial(mbs, nodes, w, displacement=lambda x: (AMPLITUDE * math.sin(k * x), AMPLITUDE * k * math.cos(k * x)))
    watched = nodes[n // (2 * mode)]
    times, zs = [], []

    def record(mbs, t):
        times.append(t)
        zs.append(node_z(mbs, watched))
        return True

    mbs.SetPreStepUserFunction(record)
    s = settings(steps, dt)
    mbs.SolveDynamic(s)
    crossings = []
    for i in range(1, len(zs)):
        if zs[i - 1] < 0.0 <= zs[i]:
            crossings.append(times[i - 1] + (times[i] - times[i - 1]) * (-zs[i - 1]) / (zs[i] - zs[i - 1]))
    if len(crossings) < 2:
        return float("nan")
    return (len(crossings) - 1) / (crossings[-1] - crossings[0])


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else str(Path(__file__).resolve().parents[1] / "lines" / "pinned-wire-600m.toml")
    w = wire_of(path)
    n = round(w["L"] / w["h"])
    print(f"Exudyn {exu.config.Version()}: pinned wire {w['L']} m, {n} ANCF cable elements, {6 * (n + 1)} coordinates")
    sag, cpu_static, static = static_sag(w)
    print(f"static sag at midspan under gravity: {sag:.5f} m (static solve {cpu_static:.2f} s CPU)")
    cpu, wall, newton, jacobians, (rel, abs_) = timed_run(w, static)
    print(
        f"free vibration about the static state, {STEPS} Newmark steps of {DT * 1e3} ms: "
        f"{cpu / STEPS * 1e3:.2f} ms CPU/step ({wall / STEPS * 1e3:.2f} ms wall/step), "
        f"{newton:.2f} Newton iterations and {jacobians:.3f} Jacobians per step "
        f"(Newton tolerances: relative {rel:g}, absolute {abs_:g})"
    )
    for mode in (1, 2, 3):
        print(f"vertical frequency {mode}: {frequency(w, mode):.6f} Hz")


if __name__ == "__main__":
    main()
