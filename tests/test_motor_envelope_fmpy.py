"""TractionMotor.fmu's torque-speed envelope through fmpy's FMU2Slave (mirrors the Rust tests
in fmu-motor/tests/envelope.rs): full torque commands in the constant-power, field-weakening
region and braking at omega_max, a braking flying start in speed control, coasting at zero
torque, the one warning a command beyond the envelope logs, the DC-link voltage driven as an
input (the envelope follows it) and pulse blocking.

The expectations are computed here, from the parameters' start values in the model
description, with the machine's T-equivalent circuit in the synchronous frame of the stator
flux (power-invariant alpha-beta): torque and stator current as functions of the slip
frequency at a stator flux magnitude, the pull-out torque as the maximum over the slip, the
circular-path voltage (pi/3) cos(pi/6) sqrt(2/3) Vdc, the flux reference
min(psi_ref, k_u U / (n_p omega)) and the envelope
T = min(T_max, P_max/omega, k_po T_pullout(psi), T at 90 % of the current limit).
"""
import math
import shutil

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from test_motor_fmpy import Slave, vrs

H = 1e-4  # communication step, s
MAGNETISING, LIMITED, FIELD_WEAKENING = 1, 2, 32  # status flags
POWER_BOUND = 2  # `limit` output: P_max sets T_limit
REALS = ("T_e_avg", "T_limit", "psi_ref_fw", "i_s_peak", "P_mech", "P_dc")


@pytest.fixture(scope="module")
def model(motor_fmu):
    """The model description and the unzipped FMU."""
    d = extract(motor_fmu)
    yield read_model_description(motor_fmu), d
    shutil.rmtree(d, ignore_errors=True)


@pytest.fixture(scope="module")
def env(model):
    return Envelope(model[0])


class Envelope:
    """The drive's envelope from the declared start values and the T-equivalent circuit."""

    def __init__(self, md, vdc=None):
        # Parameters and inputs (Vdc is an input) at their start values.
        self.p = p = {
            v.name: float(v.start)
            for v in md.modelVariables
            if v.causality in ("parameter", "input") and v.type in ("Real", "Integer")
        }
        if vdc is not None:
            p["Vdc"] = vdc
        self.ls, self.lr, self.lm = p["Lm"] + p["Lls"], p["Lm"] + p["Llr"], p["Lm"]
        self.n_p = p["n_p"]
        # Slip frequencies (electrical, rad/s) fine enough for a 1e-6 relative maximum.
        self.slips = np.geomspace(1e-3, 1e4, 40001)

    def circuit(self, psi, slip):
        """Torque (N.m) and stator current magnitude (A, alpha-beta) at stator flux psi (Wb,
        on the real axis) and slip frequency slip (rad/s): the rotor winding shorted,
        0 = Rr i_r + j slip psi_r, with psi_s = Ls i_s + Lm i_r, psi_r = Lm i_s + Lr i_r."""
        d = self.ls * self.lr - self.lm**2
        rr = self.p["Rr"]
        psi_r = psi * (rr * self.lm / d) / (rr * self.ls / d + 1j * np.asarray(slip))
        i_s = (psi * self.lr - psi_r * self.lm) / d
        return self.n_p * psi * i_s.imag, np.abs(i_s)

    def voltage(self):
        """Mean voltage of a circular flux path on the inverter's hexagon, V."""
        return math.pi / 3 * math.cos(math.pi / 6) * math.sqrt(2 / 3) * self.p["Vdc"]

    def omega_fw(self):
        return self.p["k_u"] * self.voltage() / (self.n_p * self.p["psi_ref"])

    def flux(self, omega):
        return min(self.p["psi_ref"], self.p["k_u"] * self.voltage() / (self.n_p * abs(omega)))

    def pullout(self, psi):
        torque, _ = self.circuit(psi, self.slips)
        return torque.max()

    def current_torque(self, psi):
        """Torque with |i_s| at 90 % of I_max (a phase amplitude: x sqrt(1.5) for alpha-beta),
        below the pull-out slip; the pull-out torque if the limit is not reached before it."""
        limit = 0.9 * self.p["I_max"] * math.sqrt(1.5)
        torque, current = self.circuit(psi, self.slips)
        k = torque.argmax()
        if current[k] <= limit:
            return torque[k]
        slip = np.interp(limit, current[: k + 1], self.slips[: k + 1])
        return float(self.circuit(psi, slip)[0])

    def torque(self, omega):
        psi = self.flux(omega)
        return min(
            self.p["T_max"],
            self.p["P_max"] / abs(omega),
            self.p["k_po"] * self.pullout(psi),
            self.current_torque(psi),
        )


class Drive(Slave):
    """Slave with an optional logger; records real and integer outputs at every step."""

    def __init__(self, model, ints, callbacks=None, **inputs):
        md, unzipped = model
        self.vr = vrs(md)
        self.fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=unzipped,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName="envelope",
        )
        self.fmu.instantiate(callbacks=callbacks, loggingOn=callbacks is not None)
        self.init(ints=ints)
        self.set(**inputs)

    def record(self, seconds, reals=REALS, ints=("status", "limit")):
        """Steps for `seconds`; arrays of the outputs after each step and of its end time."""
        rv, iv = [self.vr[k] for k in reals], [self.vr[k] for k in ints]
        r, i = [], []
        for _ in range(round(seconds / H)):
            self.step(H)
            r.append(self.fmu.getReal(rv))
            i.append(self.fmu.getInteger(iv))
        out = dict(zip(reals, np.array(r).T))
        out.update(zip(ints, np.array(i).T))
        out["t"] = H * np.arange(1, len(r) + 1)
        return out


def torque_mode(model, omega, torque, **kw):
    return Drive(model, {"control_mode": 1}, omega_m=omega, T_ref_in=torque, **kw)


def test_expected_envelope_has_the_regions_the_cases_need(model, env):
    base = env.p["P_max"] / env.p["T_max"]
    assert base < env.omega_fw() < 400.0 < env.p["omega_max"]
    for omega in (400.0, env.p["omega_max"]):
        assert env.torque(omega) == env.p["P_max"] / omega  # the power bound sets it
    drive = torque_mode(model, 0.0, 0.0)
    names = ["omega_base", "omega_fw", "T_pullout"]
    derived = drive.fmu.getReal([drive.vr[k] for k in names])
    drive.close()
    want = [base, env.omega_fw(), env.pullout(env.p["psi_ref"])]
    assert np.allclose(derived, want, rtol=1e-6), dict(zip(names, derived))


@pytest.mark.parametrize(
    "omega, sign", [(400.0, 1.0), ("omega_max", -1.0)], ids=["traction-400", "braking-omega_max"]
)
def test_full_command_follows_the_envelope(model, env, omega, sign):
    omega = env.p["omega_max"] if omega == "omega_max" else omega
    want, t_max, i_max = env.torque(omega), env.p["T_max"], env.p["I_max"]
    drive = torque_mode(model, omega, sign * 1.2 * t_max)
    r = drive.record(0.5)
    drive.close()
    late = r["t"] > 0.3 + H / 2
    mean_torque, mean_power = r["T_e_avg"][late].mean(), r["P_mech"][late].mean()
    print(
        f"{omega} rad/s: mean T_e_avg {mean_torque:.1f} N.m (envelope {sign * want:.1f}), "
        f"peak {r['i_s_peak'].max():.1f} A, mean P_mech {mean_power / 1e3:.1f} kW"
    )
    assert np.allclose(r["T_limit"][late], want, rtol=1e-6)
    assert np.allclose(r["psi_ref_fw"][late], env.flux(omega), rtol=1e-6)
    assert abs(mean_torque - sign * want) <= 0.02 * want
    assert r["i_s_peak"].max() <= i_max
    assert abs(mean_power) <= 1.02 * env.p["P_max"]
    assert np.all(r["status"][late] & LIMITED) and np.all(r["status"][late] & FIELD_WEAKENING)
    assert np.all(r["limit"][late] == POWER_BOUND)


def test_braking_flying_start_in_speed_control(model, env):
    omega, t_max = 300.0, env.p["T_max"]
    target = -env.torque(omega)
    drive = Drive(model, {"control_mode": 0}, omega_m=omega, omega_ref=omega - 30.0)
    r = drive.record(0.4)
    drive.close()
    assert np.allclose(r["T_limit"], -target, rtol=1e-6)
    near = np.flatnonzero(np.abs(r["T_e_avg"] - target) < 0.02 * t_max)
    assert near.size, f"never within 2 % of {target:.1f} N.m"
    reached = r["t"][near[0]]
    magnetising = (r["status"] & MAGNETISING) != 0
    # Consecutive 20 ms means of P_dc from the step after the torque is reached to the end.
    after = r["P_dc"][near[0] + 1 :]
    windows = after[: after.size // 200 * 200].reshape(-1, 200).mean(axis=1)
    print(
        f"reached {target:.1f} N.m at {reached * 1e3:.1f} ms; magnetising {magnetising.sum()}"
        f" steps, |T_e_avg| <= {np.abs(r['T_e_avg'][magnetising]).max():.1f} N.m; peak"
        f" {r['i_s_peak'].max():.1f} A; P_dc 20 ms means {windows.min() / 1e3:.1f} .."
        f" {windows.max() / 1e3:.1f} kW"
    )
    assert reached < 0.1
    assert magnetising.any() and np.abs(r["T_e_avg"][magnetising]).max() <= 0.05 * t_max
    assert r["i_s_peak"].max() <= env.p["I_max"]
    assert windows.size and np.all(windows < 0.0)


def test_coasting_holds_zero_torque(model, env):
    drive = torque_mode(model, 153.0, 0.0)
    r = drive.record(0.6)
    drive.close()
    mean_torque = r["T_e_avg"][r["t"] > 0.3 + H / 2].mean()
    print(f"coasting at 153 rad/s: mean T_e_avg {mean_torque:.2f} N.m")
    assert abs(mean_torque) <= 0.01 * env.p["T_max"]


def test_command_beyond_the_envelope_warns_once(model, env):
    messages = []

    def log(environment, name, status, category, message):
        messages.append((status, category.decode(), message.decode()))

    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(log)
    drive = torque_mode(model, 400.0, 1.2 * env.p["T_max"], callbacks=callbacks)
    r = drive.record(0.5)
    drive.close()
    assert np.any(r["status"] & LIMITED)
    beyond = [m for m in messages if "beyond the envelope" in m[2]]
    assert len(beyond) == 1, beyond
    assert beyond[0][:2] == (1, "logStatusWarning")  # fmi2Warning


def test_dc_link_voltage_as_an_input_moves_the_envelope(model, env):
    """Vdc 3000 -> 2000 -> 3000 V at 400 rad/s with a full command: each voltage's envelope
    (computed here for that voltage) within 2 %, reached within 50 ms of the step."""
    omega = 400.0
    drive = torque_mode(model, omega, 1.2 * env.p["T_max"])
    drive.record(0.3)
    md = model[0]
    for vdc in (3000.0, 2000.0, 3000.0):
        want = Envelope(md, vdc=vdc).torque(omega)
        drive.set(Vdc=vdc)
        r = drive.record(0.25)
        mean = r["T_e_avg"][r["t"] > 0.05].mean()
        print(f"{vdc:.0f} V at {omega} rad/s: {mean:.1f} N.m, envelope {want:.1f}")
        assert abs(r["T_limit"][-1] - want) <= 1e-3 * want
        assert abs(mean - want) <= 0.02 * want
        assert r["i_s_peak"].max() <= env.p["I_max"]
    drive.close()
    assert Envelope(md, vdc=2000.0).torque(omega) < 0.9 * env.torque(omega)


def test_pulse_block_gives_zero_torque_and_the_drive_restarts(model, env):
    """pulse_block (a Boolean input) for 0.5 s at 300 rad/s: status bit 1024, zero torque
    and current; released, the torque is back within 0.1 s."""
    blocked_bit = 1024
    drive = torque_mode(model, 300.0, 1000.0)
    drive.record(0.2)
    vr = drive.vr["pulse_block"]
    drive.fmu.setBoolean([vr], [True])
    r = drive.record(0.5)
    assert np.all(r["status"] & blocked_bit)
    assert np.all(r["T_e_avg"][1:] == 0.0)
    drive.fmu.setBoolean([vr], [False])
    r = drive.record(0.2)
    drive.close()
    back = r["t"][np.abs(r["T_e_avg"] - 1000.0) < 0.02 * env.p["T_max"]]
    assert back.size and back[0] < 0.1
    assert r["i_s_peak"].max() <= env.p["I_max"]
