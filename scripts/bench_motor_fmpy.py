"""Baseline for scripts/bench-motor: the same TractionMotor FMU and traction window driven
from Python by fmpy's FMU2Slave (set omega_m/omega_ref, doStep, get T_e and six currents)."""
import statistics
import sys
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave


def run(path, seconds):
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    d = extract(path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="TractionMotor", instanceName="b")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    ins = [vr["omega_m"], vr["omega_ref"]]
    outs = [vr[n] for n in ("T_e", "i_s_a", "i_s_b", "i_s_c", "i_r_a", "i_r_b", "i_r_c")]
    h, alpha = 1e-4, 0.948 * (69 / 29) / 0.43
    n = round(seconds / h)
    start = time.perf_counter()
    for k in range(n):
        t = k * h
        fmu.setReal(ins, [alpha * t, 153.0])
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        fmu.getReal(outs)
    wall = time.perf_counter() - start
    fmu.terminate()
    fmu.freeInstance()
    return wall


if __name__ == "__main__":
    path, seconds = sys.argv[1], float(sys.argv[2])
    walls = sorted(run(path, seconds) for _ in range(3))
    print(f"baseline fmpy FMU2Slave master, {seconds} s: median wall {statistics.median(walls):.3f} s "
          f"-> {seconds / statistics.median(walls):.0f} x real time")
