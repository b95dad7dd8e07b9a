"""Baseline for the bench scripts: an FMU driven from Python by fmpy's FMU2Slave with the
same per-step calls as the Rust bench (setReal inputs, doStep, getReal outputs).

    bench_fmpy.py FMU SECONDS --set NAME=VALUE ... --input NAME=VALUE ... --ramp NAME=SLOPE ...
                  --output NAME ...
--set: start values in initialization mode; --input: constant inputs each step; --ramp:
inputs growing as SLOPE * t; --output: outputs read each step.
"""
import argparse
import statistics
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave


def pairs(items):
    return [(k, float(v)) for k, v in (s.split("=") for s in items)]


def run(path, seconds, start, inputs, ramps, outputs):
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    for k, v in start:
        fmu.setReal([vr[k]], [v])
    fmu.exitInitializationMode()
    ins = [vr[k] for k, _ in inputs + ramps]
    outs = [vr[k] for k in outputs]
    h = 1e-4
    t0 = time.perf_counter()
    for k in range(round(seconds / h)):
        t = k * h
        fmu.setReal(ins, [v for _, v in inputs] + [s * t for _, s in ramps])
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        fmu.getReal(outs)
    wall = time.perf_counter() - t0
    fmu.terminate()
    fmu.freeInstance()
    return wall


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("fmu")
    ap.add_argument("seconds", type=float)
    ap.add_argument("--set", nargs="*", default=[])
    ap.add_argument("--input", nargs="*", default=[])
    ap.add_argument("--ramp", nargs="*", default=[])
    ap.add_argument("--output", nargs="*", default=[])
    a = ap.parse_args()
    walls = [run(a.fmu, a.seconds, pairs(a.set), pairs(a.input), pairs(a.ramp), a.output) for _ in range(3)]
    med = statistics.median(walls)
    print(f"baseline fmpy FMU2Slave master, {a.seconds} s: median wall {med:.3f} s -> {a.seconds / med:.1f} x real time")


if __name__ == "__main__":
    main()
