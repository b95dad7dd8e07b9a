"""Stand-alone start-up of the TractionMotor FMU in its lumped-mechanics mode, driven by fmpy.

Writes results/motor-startup/startup.csv (fmpy-readable) and startup.png: torque, speed,
stator and rotor phase currents and the stator flux magnitude of a 0 -> 153 rad/s start with
the rotor inertia alone, then a load step.
"""
import argparse
import os

import fmpy
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy.util import write_csv  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--fmu", default="target/fmu/TractionMotor.fmu")
    ap.add_argument("--out", default="results/motor-startup")
    ap.add_argument("--stop-time", type=float, default=0.6)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)

    # Load step of 2000 N.m at 0.4 s (positive = braking the forward motion).
    t_in = np.array([0.0, 0.4, 0.4, args.stop_time])
    # omega_m and T_ref_in are unused in this mode (lumped mechanics, speed control).
    names = ["time", "omega_m", "omega_ref", "T_ref_in", "T_load"]
    inputs = np.zeros(len(t_in), dtype=[(n, "f8") for n in names])
    inputs["time"] = t_in
    inputs["omega_ref"] = 153.0
    inputs["T_load"] = [0.0, 0.0, 2000.0, 2000.0]
    outputs = ["T_e", "T_e_avg", "T_ref", "omega_rotor", "psi_s", "f_s",
               "i_s_a", "i_s_b", "i_s_c", "i_r_a", "i_r_b", "i_r_c", "P_dc", "P_mech", "P_loss"]
    res = fmpy.simulate_fmu(args.fmu, stop_time=args.stop_time, step_size=1e-4, output_interval=1e-4,
                            start_values={"lumped_mechanics": True}, input=inputs, output=outputs)
    write_csv(os.path.join(args.out, "startup.csv"), res)

    t = res["time"]
    fig, ax = plt.subplots(4, 1, figsize=(10, 11), sharex=True)
    ax[0].plot(t, res["T_e"], lw=0.4, label="T_e (air gap)")
    ax[0].plot(t, res["T_e_avg"], lw=1.0, label="T_e, step mean")
    ax[0].plot(t, res["T_ref"], "--", lw=1.0, label="T_ref")
    ax[0].set_ylabel("torque [N·m]")
    ax[0].legend(loc="upper right")
    ax[1].plot(t, res["omega_rotor"], label="rotor speed")
    ax[1].axhline(153.0, color="gray", ls=":", label="reference")
    ax[1].set_ylabel("speed [rad/s]")
    ax[1].legend(loc="lower right")
    for ph in "abc":
        ax[2].plot(t, res["i_s_" + ph], lw=0.5, label="i_s_" + ph)
        ax[3].plot(t, res["i_r_" + ph], lw=0.5, label="i_r_" + ph)
    ax[2].set_ylabel("stator current [A]")
    ax[3].set_ylabel("rotor current [A]")
    ax[2].legend(loc="upper right")
    ax[3].legend(loc="upper right")
    ax[3].set_xlabel("time [s]")
    fig.suptitle("TractionMotor stand-alone start-up (lumped inertia J, load step at 0.4 s)")
    fig.tight_layout()
    png = os.path.join(args.out, "startup.png")
    fig.savefig(png, dpi=110)
    peak = max(np.abs(res["i_s_" + ph]).max() for ph in "abc")
    print(f"wrote {png}; stator current peak {peak:.0f} A, final speed {res['omega_rotor'][-1]:.2f} rad/s")


if __name__ == "__main__":
    main()
