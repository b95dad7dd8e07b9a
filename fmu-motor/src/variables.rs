//! The one declaration of every TractionMotor variable. Value references are the positions
//! in these tables; the model description, documentation and GUID are generated from them.
//! Source tags (docs/parameters.md): \[P\] the paper, \[S\] a published source, \[M\] commonly quoted,
//! \[E\] engineering estimate or derived.

use fmi_core::Variable as V;

fmi_core::variable_table! { real: pub enum R, pub static REALS {
    // ---- machine (T-equivalent circuit, per phase, power-invariant frame) ----
    Rs => V::parameter("Rs", 0.12, "Ohm", "Stator resistance per phase, Ohm. [E] typical for a 300 kW traction motor (0.10-0.15 changes little)").display("mOhm").range(0.0001, 10.0),
    Rr => V::parameter("Rr", 0.166, "Ohm", "Rotor resistance per phase referred to the stator, Ohm. [E] from the 2 Hz rated slip of a 300 kW, 2000 V, 140 Hz, 4140 rpm MT205-class nameplate [M]").display("mOhm").range(0.0001, 10.0),
    Lls => V::parameter("Lls", 1.2e-3, "H", "Stator leakage inductance, H (Ls = Lm + Lls). [E] from the 1400 A start-up peak = psi/(sigma*Ls)").display("mH").range(1e-06, 0.1),
    Llr => V::parameter("Llr", 1.2e-3, "H", "Rotor leakage inductance referred to the stator, H (Lr = Lm + Llr). [E] as Lls").display("mH").range(1e-06, 0.1),
    Lm => V::parameter("Lm", 32.5e-3, "H", "Magnetising (mutual) inductance, H. [E] from 72 A no-load and 200 A / 185 A stator / rotor RMS at 2500 N.m").display("mH").range(0.0001, 10.0),
    J => V::parameter("J", 2.5, "kg.m2", "Rotor inertia, kg.m2; used only with lumped_mechanics (the vehicle FMU owns the rotor inertia otherwise). [E] 1.5-4").range(0.01, 1000.0),
    D => V::parameter("D", 0.0, "N.m.s/rad", "Viscous damping of the rotor, Eq. (7), N.m.s/rad; lumped_mechanics only. [E]").range(0.0, 1000.0),
    omega_m_start => V::parameter("omega_m_start", 0.0, "rad/s", "Initial rotor speed for lumped_mechanics, rad/s, positive = forward. [E]").display("rpm").range(-2000.0, 2000.0),
    // ---- inverter ----
    Vdc_nom => V::parameter("Vdc_nom", 3000.0, "V", "Rated DC-link voltage of the two-level inverter, V: the field-weakening speed omega_fw is given at it (the drive follows the input Vdc step by step). [S] CRH2 converter description (2600-3000 V)").display("kV").range(10.0, 10000.0),
    Vdc_min => V::parameter("Vdc_min", 300.0, "V", "Lowest DC-link voltage the inverter switches at, V: below it the pulses are blocked (undervoltage protection; status bit 1024), as with pulse_block. [E] a tenth of the rated 3000 V; EN 50163 puts the catenary's lowest non-permanent voltage at 70 % of nominal (17.5 of 25 kV), so a lower DC link is a supply fault").display("kV").range(1.0, 10000.0),
    // ---- direct torque control ----
    psi_ref => V::parameter("psi_ref", 4.2, "Wb", "Stator flux reference as power-invariant alpha-beta magnitude, Wb (= sqrt(3) x per-phase RMS, 2.425 Wb). [E] gives the 72 A no-load current psi/Ls").range(0.01, 100.0),
    psi_band => V::parameter("psi_band", 0.02, "Wb", "Half width of the two-level flux hysteresis band, Wb. [M] Simscape DTC default").range(1e-05, 1.0),
    T_band => V::parameter("T_band", 150.0, "N.m", "Half width of the three-level torque hysteresis band, N.m. [E] reproduces the +-150 N.m ripple of Fig. 8").range(0.1, 100000.0),
    Ts => V::parameter("Ts", 20e-6, "s", "DTC sample time (flux/torque estimation, comparators, switching table, speed PI), s. [E] 50 us and above inflate the cruise rotor current beyond 13 A").display("us").range(1e-07, 0.001),
    Kp => V::parameter("Kp", 900.0, "N.m.s/rad", "Proportional gain of the speed PI, N.m per rad/s. [E]").range(0.0, 1000000.0),
    Ki => V::parameter("Ki", 450.0, "N.m/rad", "Integral gain of the speed PI, N.m per rad. [E]").range(0.0, 100000000.0),
    T_max => V::parameter("T_max", 2500.0, "N.m", "Largest torque of the envelope (constant-torque region, motoring and braking), N.m. [E] the paper's +-2500 N.m plateaus").display("kN.m").range(1.0, 100000.0),
    tau_bias => V::parameter("tau_bias", 0.01, "s", "Time constant of the torque-bias integrator that centres the three-level torque hysteresis on the reference (mean torque = reference), s; 0 = off (the paper's plain comparator, mean torque half a band low). [E]").display("ms").range(0.0, 10.0),
    // ---- rating and envelope (see the equation sheet) ----
    P_max => V::parameter("P_max", 400e3, "W", "Rated mechanical power per motor, motoring and regenerative braking (constant-power region above omega_base = P_max/T_max), W. [M] CRH380A: 9.6 MW over the 24 motors of its 8-car 6M2T set; with T_max the base speed is 160 rad/s (104 km/h), above the paper's 100 km/h").display("kW").range(1000.0, 100000000.0),
    omega_max => V::parameter("omega_max", 538.0, "rad/s", "Maximum rotor speed of the envelope, rad/s (beyond it the status output and a warning say so). [S] CRH380A's 350 km/h design operating speed through r0 = 0.43 m and the 69/29 gear: 537.95 rad/s, 5137 rpm").display("rpm").range(1.0, 2000.0),
    I_max => V::parameter("I_max", 600.0, "A", "Stator current limit, as the phase amplitude of the current space vector (sqrt(2/3)|i_alpha_beta|, = sqrt(2) x RMS in steady state), A; the steady-state torque limit uses 90 % of it, the current guard acts at it. [E] about twice the 284 A amplitude (201 A RMS) at 2500 N.m, within a 1200 A IGBT module's rating").range(1.0, 100000.0),
    k_u => V::parameter("k_u", 0.9, "1", "Voltage margin of field weakening: the flux reference is k_u x the flux that the inverter's circular-path voltage 0.907 x sqrt(2/3) Vdc can drive at the rotor's electrical speed (the rest covers slip, stator resistance and torque dynamics). [E]").range(0.1, 1.0),
    k_po => V::parameter("k_po", 0.75, "1", "Pull-out margin: the torque limit never exceeds k_po x the pull-out torque at the present flux reference. [E]").range(0.1, 1.0),
    // ---- electric brake at low speed ----
    omega_fade_start => V::parameter("omega_fade_start", 15.37, "rad/s", "Rotor speed below which the electric brake fades: the braking torque limit falls linearly from T_max here to 0 at omega_fade_end, and within the band a braking torque is applied only where it feeds power back (its torque x speed covers the machine's losses at that torque, computed from the equivalent circuit with a margin for the DTC's ripple); the rest of the demand is T_brake_undelivered, for the friction brake. rad/s, magnitude in either direction. [E] 10 km/h through r0 = 0.43 m and the 69/29 gear (real drives fade the electric brake over roughly 10 -> 3 km/h; no published band for this drive was found)").display("rpm").range(0.0, 2000.0),
    omega_fade_end => V::parameter("omega_fade_end", 4.611, "rad/s", "Rotor speed at which the faded braking torque limit reaches 0, rad/s (below omega_fade_start). [E] 3 km/h as omega_fade_start").display("rpm").range(0.0, 2000.0),
    // ---- envelope, computed at initialisation ----
    omega_base => V::calculated_parameter("omega_base", "rad/s", "Base speed P_max/T_max: constant torque below, constant power above, rad/s").display("rpm"),
    omega_fw => V::calculated_parameter("omega_fw", "rad/s", "Field-weakening speed at the rated DC-link voltage Vdc_nom: above it the flux reference falls as 1/omega (k_u x voltage limit at psi_ref), rad/s; it scales with the input Vdc").display("rpm"),
    T_pullout => V::calculated_parameter("T_pullout", "N.m", "Pull-out (breakdown) torque at the nominal flux psi_ref, n_p (1 - sigma) psi^2 / (2 sigma Ls), N.m").display("kN.m"),
    // ---- grid side, Eq. (12) and Table 3 ----
    eta_g => V::parameter("eta_g", 0.95, "1", "Traction drive system efficiency eta_g of Eq. (12). [P] Table 3").range(0.01, 1.0),
    eta_M => V::parameter("eta_M", 0.94, "1", "Traction motor efficiency eta_M of Eq. (12). [P] Table 3").range(0.01, 1.0),
    eta_i => V::parameter("eta_i", 0.96, "1", "Power electronics conversion efficiency eta_i of Eq. (12). [P] Table 3").range(0.01, 1.0),
    S_aux => V::parameter("S_aux", 1.576e6, "VA", "Auxiliary inverter capacity S_aux of Eq. (12), VA (4 x 394 kVA). [P] Table 3").display("kVA").range(0.0, 1000000000.0),
    cos_phi_aux => V::parameter("cos_phi_aux", 0.87, "1", "Auxiliary inverter power factor of Eq. (12). [P] Table 3").range(0.0, 1.0),
    tau_grid => V::parameter("tau_grid", 0.02, "s", "Averaging time of the grid power P_grid, s: Eq. (12) is applied to P_mech and P_dc low-passed with this time constant (first order), as the DC link's capacitor and the line converter's power control average the switching ripple (in one 0.1 ms step the field energy the machine exchanges with its DC link moves P_dc by +-20-30 kW, more than its mean at light load, and Eq. (12)'s two lines on each step's sign would bias the mean); 0 = each step's means. [E]").display("ms").range(0.0, 1.0),
    // ---- inputs ----
    omega_m => V::input("omega_m", 0.0, "rad/s", "Rotor mechanical angular velocity from the mechanics (vehicle FMU), rad/s, positive = forward; ignored with lumped_mechanics").display("rpm").range(-2000.0, 2000.0),
    omega_ref => V::input("omega_ref", 153.0, "rad/s", "Rotor speed reference of the speed PI, rad/s, positive = forward. Default [P] the paper's traction reference 153 rad/s (braking: 60 rad/s)").display("rpm").range(-2000.0, 2000.0),
    T_ref_in => V::input("T_ref_in", 0.0, "N.m", "Torque reference in torque-control mode (control_mode = 1), N.m, positive = motoring; limited to the envelope T_limit (a warning and status bit 2 say so)").range(-100000.0, 100000.0),
    T_load => V::input("T_load", 0.0, "N.m", "Load torque T_m of Eq. (7) on the rotor, N.m, positive = braking the forward motion; lumped_mechanics only").range(-100000.0, 100000.0),
    Vdc => V::input("Vdc", 3000.0, "V", "DC-link voltage of the two-level inverter, V, checked every step against its range: the vectors, field weakening, envelope and current guard follow it step by step; below Vdc_min the pulses are blocked. Default the rated 3000 V [S] CRH2 converter description (2600-3000 V)").display("kV").range(0.0, 10000.0),
    // ---- outputs ----
    T_e => V::output("T_e", "N.m", "Electromagnetic (air-gap) torque of the machine, Eq. (6), at the communication point, N.m, positive = motoring (accelerates forward rotation)"),
    T_e_avg => V::output("T_e_avg", "N.m", "Electromagnetic torque averaged over the last communication step (impulse-preserving coupling), N.m, positive = motoring"),
    T_ref => V::output("T_ref", "N.m", "Torque reference of the DTC (speed PI output or T_ref_in, limited to the envelope; 0 while magnetising) at the last sample, N.m"),
    T_limit => V::output("T_limit", "N.m", "Torque limit of the envelope at the present rotor speed (both directions), N.m: min(T_max, P_max/|omega|, k_po x pull-out, current limit); the output 'limit' says which"),
    psi_ref_fw => V::output("psi_ref_fw", "Wb", "Stator flux reference in effect: psi_ref, or less above omega_fw (field weakening), Wb"),
    i_s_peak => V::output("i_s_peak", "A", "Largest stator current over the last step, as the phase amplitude of the space vector sqrt(2/3)|i_s| at the DTC samples and the step end, A (compare with I_max)"),
    T_est => V::output("T_est", "N.m", "DTC torque estimate, Eq. (14), at the last sample, N.m"),
    psi_s => V::output("psi_s", "Wb", "Stator flux linkage magnitude of the machine, power-invariant alpha-beta, Wb"),
    psi_s_est => V::output("psi_s_est", "Wb", "DTC stator flux estimate magnitude, Eq. (13), Wb"),
    psi_s_alpha => V::output("psi_s_alpha", "Wb", "Stator flux linkage, alpha component (stator frame, alpha = phase a axis), Wb"),
    psi_s_beta => V::output("psi_s_beta", "Wb", "Stator flux linkage, beta component, Wb"),
    psi_r => V::output("psi_r", "Wb", "Rotor flux linkage magnitude referred to the stator, Wb"),
    i_s_a => V::output("i_s_a", "A", "Stator current of phase a, A, positive into the machine"),
    i_s_b => V::output("i_s_b", "A", "Stator current of phase b, A, positive into the machine"),
    i_s_c => V::output("i_s_c", "A", "Stator current of phase c, A, positive into the machine"),
    i_r_a => V::output("i_r_a", "A", "Rotor current of phase a, referred to the stator and expressed in stator coordinates, A"),
    i_r_b => V::output("i_r_b", "A", "Rotor current of phase b, referred to the stator and expressed in stator coordinates, A"),
    i_r_c => V::output("i_r_c", "A", "Rotor current of phase c, referred to the stator and expressed in stator coordinates, A"),
    u_s_a => V::output("u_s_a", "V", "Stator phase-to-neutral voltage of phase a from the inverter state at the communication point, V"),
    u_s_b => V::output("u_s_b", "V", "Stator phase-to-neutral voltage of phase b, V"),
    u_s_c => V::output("u_s_c", "V", "Stator phase-to-neutral voltage of phase c, V"),
    omega_rotor => V::output("omega_rotor", "rad/s", "Rotor speed the motor ran at: omega_m, or the integrated speed with lumped_mechanics, rad/s").display("rpm"),
    f_s => V::output("f_s", "Hz", "Stator (flux) frequency averaged over the last communication step, Hz, positive = forward rotating field"),
    f_slip => V::output("f_slip", "Hz", "Slip frequency f_s - n_p*omega_rotor/(2 pi), Hz, positive when motoring"),
    P_mech => V::output("P_mech", "W", "Mechanical (air-gap) power T_e*omega averaged over the last step, W, positive = motoring").display("kW"),
    P_dc => V::output("P_dc", "W", "Electrical power into the machine u.i (= inverter DC-side power for a lossless inverter) averaged over the last step, W, positive = motoring").display("kW"),
    P_loss => V::output("P_loss", "W", "Stator and rotor copper losses averaged over the last step, W").display("kW"),
    P_grid => V::output("P_grid", "W", "Catenary power for n_grid_motors motors like this one plus the auxiliary load, W, positive = drawn, negative = fed back, on P_mech and P_dc averaged over tau_grid: Eq. (12) as written (P_F on P_mech when motoring, -P_B when braking) while the two have one sign; where the drive brakes but its DC link draws (P_mech < 0 < P_dc: plugging) n P_dc/(eta_g eta_i) + S_aux cos phi_aux, drawn, and where it motors while the DC link takes energy back (the field's) n P_dc eta_g eta_i + S_aux cos phi_aux").display("kW"),
    T_brake_undelivered => V::output("T_brake_undelivered", "N.m", "Braking torque demanded of the drive that it does not deliver, at the last sample, N.m, >= 0: the demand against the rotation (T_ref_in, or the speed PI's output within +-T_max) less the braking torque reference applied (T_ref), for a friction brake or an importer's brake blending. Nonzero where the envelope, the brake fade below omega_fade_start, a blocked inverter or the direction rules hold the braking back"),
    i_rr_a => V::output("i_rr_a", "A", "Rotor current of phase a in rotor coordinates (the current in the rotor's own phase a, referred to the stator's turns; at the slip frequency in steady state), A"),
    i_rr_b => V::output("i_rr_b", "A", "Rotor current of phase b in rotor coordinates, referred to the stator, A"),
    i_rr_c => V::output("i_rr_c", "A", "Rotor current of phase c in rotor coordinates, referred to the stator, A"),
} }

fmi_core::variable_table! { integer: pub enum I, pub static INTEGERS {
    n_p => V::integer_parameter("n_p", 2, "Number of pole pairs. [P] 49 Hz stator = 2 x 24.5 Hz pinion rotation").range(1.0, 20.0),
    control_mode => V::integer_parameter("control_mode", 0, "0 = speed control (speed PI on omega_ref - omega_m gives T_ref; [P] the paper's mode), 1 = torque control (T_ref = T_ref_in)").range(0.0, 1.0),
    n_grid_motors => V::integer_parameter("n_grid_motors", 16, "Number of motors in Eq. (12): the '16' read as 4 motor cars x 4 motors of an 8-car train, applied to braking too. [P]/[E]").range(1.0, 1000.0),
    vector => V::integer_output("vector", "Inverter voltage vector applied at the communication point: 0..7 for U0..U7"),
    sector => V::integer_output("sector", "Sector 1..6 of the estimated stator flux (sector 1 = [-30 deg, 30 deg))"),
    torque_state => V::integer_output("torque_state", "Torque comparator output: 1 increase, 0 hold, -1 decrease"),
    flux_state => V::integer_output("flux_state", "Flux comparator output: 1 increase, 0 decrease"),
    limit => V::integer_output("limit", "Which bound sets T_limit at the present speed: 1 T_max (constant torque), 2 P_max (constant power), 3 pull-out, 4 stator current"),
    status => V::integer_output("status", "Drive status over the last step, a sum of flags: 1 magnetising (torque held at 0), 2 torque demand beyond the envelope (limited to T_limit), 4 current guard acted (|i_s| reached I_max), 8 rotor speed beyond omega_max, 16 torque not held (more than 3 bands off for 20 ms), 32 field weakening, 64 stator flux more than 2 bands below its reference for 2 ms (voltage insufficient), 128 rotor turning against the commanded direction faster than 0.05 rad/s for 50 ms (sign of omega_ref in speed mode, the reverse input in torque mode), 256 braking demand not delivered in full (the brake fade below omega_fade_start, or a braking torque whose power would not cover the machine's losses: see T_brake_undelivered), 512 torque demand limited by the DC-link voltage (pull-out or current bound at the weakened flux: the reference cannot be served), 1024 pulses blocked (pulse_block, or Vdc below Vdc_min: zero torque), 2048 blocked with the back-EMF above the DC link's (the blocked inverter's diodes would conduct: outside the model), 4096 Vdc above 1.2 x Vdc_nom (beyond the inverter's rating: outside the model). 0 = inside the envelope at full flux"),
} }

fmi_core::variable_table! { boolean: pub enum B, pub static BOOLEANS {
    plugging => V::boolean_parameter("plugging", false, "true: no brake fade, the drive brakes electrically to standstill as demanded (below about 8 km/h it then draws more power than it feeds back, below about 4 km/h the stator field turns against the rotor: plugging) and a braking torque may run through standstill; false: the brake fades below omega_fade_start and never draws power while braking. [E] false, as real drives"),
    reverse => V::boolean_input("reverse", false, "Direction selector of torque control (control_mode = 1): false forward, true reverse. A torque against the selected direction is applied only as braking of a rotation in that direction, so a braking command does not run through standstill into reverse motoring; speed control takes the direction from the sign of omega_ref"),
    pulse_block => V::boolean_input("pulse_block", false, "true: the inverter's pulses are blocked (as a train does through a neutral section, the phase break in the catenary): the stator is open, the torque is zero and the rotor flux decays; on release the drive makes a flying restart (magnetising, then the torque). Status bit 1024"),
    lumped_mechanics => V::boolean_parameter("lumped_mechanics", false, "true: integrate Eq. (7) with J, D and T_load inside the FMU (stand-alone start-up); false: take omega_m from outside (coupled to the vehicle FMU; [P] the paper's set-up)"),
} }
