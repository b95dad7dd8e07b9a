//! The 66-DOF motor car: state layout, force elements, wheel–rail contact, drive trains,
//! equations of motion `M q̈ = Q(q, q̇, t)` with a diagonal mass matrix, and the mechanical
//! energy. The formulation follows `vehicle-model.md` (frames: x forward, y left, z up;
//! small motions about the design position, large X and spins; every deflection is a
//! difference of coordinates).

use crate::creep::Polach;
use crate::gear::Gear;

/// Number of mechanical degrees of freedom (Table 2).
pub const NQ: usize = 66;
/// Index of the first Maxwell (anti-yaw damper) force state.
pub const I_MAXWELL: usize = 2 * NQ;
/// Index of the work integral (motor and resistance work minus dissipation).
pub const I_WORK: usize = 2 * NQ + 4;
/// Length of the ODE state: q, q̇, four Maxwell forces, the work integral.
pub const NY: usize = I_WORK + 1;

/// DOF index helpers. Within a 6-DOF body: X, Y, Z, Φ (roll), θ (pitch), Ψ (yaw).
pub mod dof {
    pub const BODY: usize = 0;
    pub const fn frame(k: usize) -> usize {
        6 + 6 * k
    }
    pub const fn wheelset(j: usize) -> usize {
        18 + 6 * j
    }
    /// Axle box of wheelset `j`, side 0 = left, 1 = right.
    pub const fn axle_box(j: usize, side: usize) -> usize {
        42 + 2 * j + side
    }
    pub const fn gearbox(j: usize) -> usize {
        50 + j
    }
    pub const fn gear(j: usize) -> usize {
        54 + j
    }
    pub const fn pinion(j: usize) -> usize {
        58 + j
    }
    pub const fn rotor(j: usize) -> usize {
        62 + j
    }
}

/// Where an element end sits: translation DOF (three from `t`), rotation DOF about x, y, z,
/// and the arm ρ from the body's reference point to the attachment point.
#[derive(Debug, Clone, Copy)]
pub struct Attach {
    t: usize,
    r: [usize; 3],
    rho: [f64; 3],
}

impl Attach {
    /// The DOF that takes this end's pitch moment.
    pub fn pitch_dof(&self) -> usize {
        self.r[1]
    }
}

/// Piecewise-linear damper law `f(v)`: slope `c1` up to `|v| = vk`, then `c2`.
#[derive(Debug, Clone, Copy)]
pub struct Bilinear {
    pub c1: f64,
    pub vk: f64,
    pub c2: f64,
}

impl Bilinear {
    pub const NONE: Bilinear = Bilinear {
        c1: 0.0,
        vk: f64::INFINITY,
        c2: 0.0,
    };
    pub fn linear(c: f64) -> Bilinear {
        Bilinear {
            c1: c,
            vk: f64::INFINITY,
            c2: c,
        }
    }
    #[inline]
    pub fn force(&self, v: f64) -> f64 {
        if v.abs() <= self.vk {
            self.c1 * v
        } else {
            v.signum() * (self.c1 * self.vk + self.c2 * (v.abs() - self.vk))
        }
    }
    /// Inverse law: the velocity at which the damper carries `f`.
    #[inline]
    pub fn velocity(&self, f: f64) -> f64 {
        let fk = self.c1 * self.vk;
        if f.abs() <= fk {
            f / self.c1
        } else {
            f.signum() * (self.vk + (f.abs() - fk) / self.c2)
        }
    }
}

/// The constitutive law of an element; the force acts on end `j`, its opposite on end `i`.
#[derive(Debug, Clone, Copy)]
pub enum Law {
    /// Diagonal spring with preload and linear dampers, in track axes.
    Spring {
        k: [f64; 3],
        f0: [f64; 3],
        c: [f64; 3],
    },
    /// Spring along one axis with preload and a bilinear damper.
    Axis {
        axis: usize,
        k: f64,
        f0: f64,
        damper: Bilinear,
    },
    /// Bump stop with clearance: `F = −sgn(u)(k1 e + k3 e³)`, `e = max(|u| − gap, 0)`.
    Stop {
        axis: usize,
        gap: f64,
        k1: f64,
        k3: f64,
    },
    /// Maxwell element (series spring and bilinear damper) whose tension is state `slot`.
    Maxwell {
        axis: usize,
        slot: usize,
        ks: f64,
        damper: Bilinear,
    },
    /// A constant force (the weight of an off-centre CoG) on end `j`; end `i` is ignored.
    Constant { f: [f64; 3] },
}

/// Which output an element's force feeds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Slot {
    None,
    AirSpring(usize),
    Primary(usize),
    TractionRod(usize),
    YawDamper(usize),
}

#[derive(Debug, Clone, Copy)]
pub struct Element {
    pub i: Attach,
    pub j: Attach,
    pub law: Law,
    pub slot: Slot,
}

/// Wheel–rail contact constants (conical profile, Hertz, Polach).
#[derive(Debug, Clone, Copy)]
pub struct Contact {
    pub lambda: f64,
    pub b0: f64,
    pub r0: f64,
    pub c_hertz: f64,
    pub delta0: f64,
    pub inv_sqrt_delta0: f64,
    pub n0: f64,
    pub a0: f64,
    pub b0_semi: f64,
    pub shear: f64,
    pub c11: f64,
    pub c22: f64,
    pub v_eps: f64,
    pub polach: Polach,
}

/// Generalised contact loads on one wheelset (X, Y, Z, Φ, θ, Ψ) and the creep power.
pub struct WheelsetLoads {
    pub q: [f64; 6],
    pub power: f64,
}

impl Contact {
    /// Normal (Hertz) and creep (Polach) forces of both wheels of the wheelset whose first
    /// DOF is `w`, as generalised loads (virtual power, vehicle-model.md §6).
    #[inline]
    pub fn wheelset(
        &self,
        q: &[f64],
        qd: &[f64],
        w: usize,
        mut diag: Option<(&mut Diag, usize)>,
    ) -> WheelsetLoads {
        let c = self;
        let (y_w, z_w, phi, psi) = (q[w + 1], q[w + 2], q[w + 3], q[w + 5]);
        let (xd, yd, phid, omega, psid) = (qd[w], qd[w + 1], qd[w + 3], qd[w + 4], qd[w + 5]);
        let inv_v_hat = 1.0 / (xd * xd + c.v_eps * c.v_eps).sqrt();
        let mut out = WheelsetLoads {
            q: [0.0; 6],
            power: 0.0,
        };
        for (side, s) in [(0usize, 1.0f64), (1, -1.0)] {
            let delta = c.delta0 - z_w - s * c.b0 * phi + s * c.lambda * y_w;
            let sqrt_delta = if delta > 0.0 { delta.sqrt() } else { 0.0 };
            let n = c.c_hertz * delta * sqrt_delta;
            let r = c.r0 + s * c.lambda * y_w;
            let vx = xd - r * omega - s * c.b0 * psid;
            let vy = yd + c.r0 * phid - c.r0 * omega * psi;
            let (nx, ny) = (vx * inv_v_hat, vy * inv_v_hat);
            let sn = (nx * nx + ny * ny).sqrt();
            let (fx, fy) = if n > 0.0 {
                // Semi-axes scale as N^(1/3) = (C_H δ^(3/2))^(1/3) ∝ √δ.
                let scale = sqrt_delta * c.inv_sqrt_delta0;
                let cjj = if sn > 0.0 {
                    ((c.c11 * nx).powi(2) + (c.c22 * ny).powi(2)).sqrt() / sn
                } else {
                    c.c11
                };
                let mu = c.polach.mu((vx * vx + vy * vy).sqrt());
                let fps = c.polach.force_per_creepage(
                    sn,
                    n,
                    c.shear * c.a0 * c.b0_semi * scale * scale * cjj,
                    mu,
                );
                (-fps * nx, -fps * ny)
            } else {
                (0.0, 0.0)
            };
            out.q[0] += fx;
            out.q[1] += fy - c.lambda * s * n;
            out.q[2] += n;
            out.q[3] += c.b0 * s * n + c.r0 * fy;
            out.q[4] += -r * fx - c.r0 * psi * fy;
            out.q[5] += -c.b0 * s * fx;
            out.power += fx * vx + fy * vy;
            if let Some((d, j)) = diag.as_mut() {
                let i = 2 * *j + side;
                d.normal[i] = n;
                d.creepage_x[i] = nx;
                d.force_x[i] = fx;
            }
        }
        out
    }
}

/// The contact torque on each wheelset spin, linearised in the spin velocity Ω and the
/// wheelset's forward velocity at the start of a multirate macro step.
#[derive(Debug, Clone, Copy, Default)]
pub struct Linear {
    base: [f64; 4],
    omega0: [f64; 4],
    x_dot0: [f64; 4],
    d_omega: [f64; 4],
    d_x_dot: [f64; 4],
    /// Moment of hanger rod and weight on each gearbox housing, linear in its pitch and
    /// pitch rate (the rod is a linear spring-damper) about the step's start.
    housing: [f64; 4],
    theta0: [f64; 4],
    rate0: [f64; 4],
    d_theta: [f64; 4],
    d_rate: [f64; 4],
}

impl Linear {
    #[inline]
    fn torque(&self, j: usize, omega: f64, x_dot: f64) -> f64 {
        self.base[j]
            + self.d_omega[j] * (omega - self.omega0[j])
            + self.d_x_dot[j] * (x_dot - self.x_dot0[j])
    }

    #[inline]
    fn housing_moment(&self, j: usize, theta: f64, rate: f64) -> f64 {
        self.housing[j]
            + self.d_theta[j] * (theta - self.theta0[j])
            + self.d_rate[j] * (rate - self.rate0[j])
    }
}

/// Secondary-suspension loads held over a slow step (their modes are below 10 Hz; holding
/// them for 1e-4 s costs a negative damping of order ωH/4 < 2e-3, far below their own).
#[derive(Debug, Clone, Copy)]
pub struct Held {
    pub f: [f64; NQ],
    pub maxwell: [f64; 4],
    pub dissipated: f64,
}

/// Which forces an evaluation of the equations of motion computes (multirate integration).
#[derive(Debug, Clone, Copy)]
pub enum Part<'a> {
    /// Everything.
    All,
    /// All but the drive-train internal forces, with the secondary suspension held from the
    /// step's start: for the slow DOFs (fast DOFs taken from the fast trajectory).
    Slow(&'a Held),
    /// The drive-train forces and the linearised contact torque and housing moments: for
    /// the fast DOFs (slow DOFs extrapolated).
    Fast(&'a Linear),
}

/// Drive-train constants (per drive, all alike).
#[derive(Debug, Clone, Copy)]
pub struct Drive {
    pub gear: Gear,
    pub z_pinion: f64,
    pub c_mesh: f64,
    pub half_backlash: f64,
    pub phi0: f64,
    pub k_c: f64,
    pub c_c: f64,
    pub k_gw: f64,
    pub c_gw: f64,
}

/// Everything the equations of motion need, fixed after initialisation.
#[derive(Debug, Clone)]
pub struct Vehicle {
    pub mass: [f64; NQ],
    pub inv_mass: [f64; NQ],
    /// Elements with an end on a wheelset, axle box or gearbox (primary suspension, hanger
    /// rods, housing weights).
    pub primary: Vec<Element>,
    /// Elements between frames and car body (secondary suspension).
    pub secondary: Vec<Element>,
    /// The elements acting on fast DOFs (hanger rods, housing weights), for [`Part::Fast`].
    pub fast_elements: Vec<Element>,
    pub contact: Contact,
    pub drive: Drive,
    pub k_ar: f64,
    /// Weights acting at the reference points: body, frames, wheelset groups (without the
    /// gearbox, whose weight is a `Constant` element at its CoG).
    pub weights: Vec<(usize, f64)>,
    /// Running resistance coefficients in SI: F = m_t·(a + b v + c v²), v in m/s, m_t in t.
    pub resistance: [f64; 3],
    pub total_mass: f64,
    pub spin_inertia: [f64; 2],
}

/// Diagnostic quantities of one evaluation (the model's outputs).
#[derive(Debug, Clone, Default)]
pub struct Diag {
    pub normal: [f64; 8],
    pub creepage_x: [f64; 8],
    pub force_x: [f64; 8],
    pub mesh_force: [f64; 4],
    pub mesh_deflection: [f64; 4],
    pub mesh_stiffness: [f64; 4],
    pub coupling: [f64; 4],
    pub gear_axle: [f64; 4],
    pub air_spring: [f64; 4],
    pub primary: [f64; 8],
    pub traction_rod: [f64; 2],
    pub yaw_damper: [f64; 4],
    pub resistance: f64,
    pub motor_power: f64,
    pub accel: [f64; 3],
}

#[inline(always)]
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Position and velocity of an attachment point relative to its design position, and the
/// current arm ρ′ = ρ + θ×ρ.
#[inline(always)]
fn kinematics(a: &Attach, q: &[f64], qd: &[f64]) -> ([f64; 3], [f64; 3], [f64; 3]) {
    let th = [q[a.r[0]], q[a.r[1]], q[a.r[2]]];
    let w = [qd[a.r[0]], qd[a.r[1]], qd[a.r[2]]];
    let tr = cross(th, a.rho);
    let vr = cross(w, a.rho);
    let p = [q[a.t] + tr[0], q[a.t + 1] + tr[1], q[a.t + 2] + tr[2]];
    let v = [qd[a.t] + vr[0], qd[a.t + 1] + vr[1], qd[a.t + 2] + vr[2]];
    let rho_p = [a.rho[0] + tr[0], a.rho[1] + tr[1], a.rho[2] + tr[2]];
    (p, v, rho_p)
}

#[inline(always)]
fn apply(a: &Attach, f: [f64; 3], rho_p: [f64; 3], sign: f64, out: &mut [f64; NQ]) {
    let m = cross(rho_p, f);
    for k in 0..3 {
        out[a.t + k] += sign * f[k];
        out[a.r[k]] += sign * m[k];
    }
}

/// Along one axis `a` (with `b`, `c` the next two cyclically): the displacement and velocity
/// components of an attachment point and the two arm components that carry moments.
#[inline(always)]
fn axis_kinematics(at: &Attach, a: usize, q: &[f64], qd: &[f64]) -> (f64, f64, f64, f64) {
    let (b, c) = ((a + 1) % 3, (a + 2) % 3);
    let th = [q[at.r[0]], q[at.r[1]], q[at.r[2]]];
    let w = [qd[at.r[0]], qd[at.r[1]], qd[at.r[2]]];
    let rho = at.rho;
    let u = q[at.t + a] + th[b] * rho[c] - th[c] * rho[b];
    let v = qd[at.t + a] + w[b] * rho[c] - w[c] * rho[b];
    // ρ′ = ρ + θ×ρ, components b and c.
    let rb = rho[b] + th[c] * rho[a] - th[a] * rho[c];
    let rc = rho[c] + th[a] * rho[b] - th[b] * rho[a];
    (u, v, rb, rc)
}

/// A force `f` along axis `a` at an attachment with arm components `rb`, `rc` of ρ′.
#[inline(always)]
fn apply_axis(at: &Attach, a: usize, f: f64, rb: f64, rc: f64, out: &mut [f64; NQ]) {
    let (b, c) = ((a + 1) % 3, (a + 2) % 3);
    out[at.t + a] += f;
    // M = ρ′ × (f e_a): M_b = ρ′_c f, M_c = −ρ′_b f.
    out[at.r[b]] += rc * f;
    out[at.r[c]] -= rb * f;
}

/// Second-order displacement of an attachment point: d + θ×ρ + ½ θ×(θ×ρ).
fn displacement2(a: &Attach, q: &[f64]) -> [f64; 3] {
    let th = [q[a.r[0]], q[a.r[1]], q[a.r[2]]];
    let t1 = cross(th, a.rho);
    let t2 = cross(th, t1);
    [0, 1, 2].map(|k| q[a.t + k] + t1[k] + 0.5 * t2[k])
}

impl Vehicle {
    /// Attachment on the car body, a frame (k), an axle box (j, side) or a gearbox (j), for
    /// the design point `p` and the body's reference point `reference`.
    pub fn attach_body(first: usize, p: [f64; 3], reference: [f64; 3]) -> Attach {
        Attach {
            t: first,
            r: [first + 3, first + 4, first + 5],
            rho: [0, 1, 2].map(|k| p[k] - reference[k]),
        }
    }
    /// A body slaved to wheelset `j` (translation, roll, yaw) with its own pitch DOF.
    pub fn attach_slaved(j: usize, pitch: usize, p: [f64; 3], reference: [f64; 3]) -> Attach {
        let w = dof::wheelset(j);
        Attach {
            t: w,
            r: [w + 3, pitch, w + 5],
            rho: [0, 1, 2].map(|k| p[k] - reference[k]),
        }
    }

    /// The right-hand side: `dy = f(y)` for motor torques `tm`; fills `diag` if given.
    pub fn rhs(&self, y: &[f64], tm: &[f64; 4], dy: &mut [f64], diag: Option<&mut Diag>) {
        self.rhs_part(y, tm, dy, diag, Part::All)
    }

    /// The right-hand side restricted to `part` (see [`Part`]).
    pub fn rhs_part(
        &self,
        y: &[f64],
        tm: &[f64; 4],
        dy: &mut [f64],
        mut diag: Option<&mut Diag>,
        part: Part,
    ) {
        let fast = matches!(part, Part::Fast(_));
        let slow = matches!(part, Part::Slow(_));
        let (q, qd) = (&y[..NQ], &y[NQ..2 * NQ]);
        let mut f = [0.0; NQ];
        let mut dissipated = 0.0;

        match part {
            Part::All => {
                dissipated +=
                    self.element_forces(&self.primary, y, &mut f, dy, diag.as_deref_mut());
                dissipated +=
                    self.element_forces(&self.secondary, y, &mut f, dy, diag.as_deref_mut());
            }
            Part::Slow(held) => {
                dissipated += self.element_forces(&self.primary, y, &mut f, dy, None);
                for (fi, hi) in f.iter_mut().zip(&held.f) {
                    *fi += hi;
                }
                dy[I_MAXWELL..I_MAXWELL + 4].copy_from_slice(&held.maxwell);
                dissipated += held.dissipated;
            }
            Part::Fast(lin) => {
                for j in 0..4 {
                    let b = dof::gearbox(j);
                    f[b] += lin.housing_moment(j, q[b], qd[b]);
                }
            }
        }
        // Anti-roll bars: M_x = k_ar (Φ_f − Φ_c) on the body, the opposite on the frame.
        for k in (0..2).filter(|_| !fast) {
            let m = self.k_ar * (q[dof::frame(k) + 3] - q[dof::BODY + 3]);
            f[dof::BODY + 3] += m;
            f[dof::frame(k) + 3] -= m;
        }

        for &(i, w) in self.weights.iter().filter(|_| !fast) {
            f[i] -= w;
        }

        let mut creep_power = 0.0;
        for j in 0..4 {
            let w = dof::wheelset(j);
            if let Part::Fast(lin) = part {
                // Contact torque on the spin, linearised at the macro step's start.
                let torque = lin.torque(j, qd[w + 4], qd[w]);
                f[w + 4] += torque;
                // The creep power splits by DOF (virtual power): the spin's share is here.
                creep_power += torque * qd[w + 4];
                continue;
            }
            let loads = self
                .contact
                .wheelset(q, qd, w, diag.as_deref_mut().map(|d| (d, j)));
            for (k, x) in loads.q.iter().enumerate() {
                f[w + k] += x;
            }
            creep_power += loads.power;
            if slow {
                // The spin's share of the creep power belongs to the fast part.
                // (q[4] holds creep terms only: normal forces act through the axle.)
                creep_power -= loads.q[4] * qd[w + 4];
            }
            // Gyroscopic moments of the spinning wheelset and gear (workless).
            let h = self.spin_inertia[0] * qd[w + 4] + self.spin_inertia[1] * qd[dof::gear(j)];
            f[w + 3] += h * qd[w + 5];
            f[w + 5] -= h * qd[w + 3];
        }

        let dr = &self.drive;
        let (rb1, rb2) = (dr.gear.rb1, dr.gear.rb2);
        let mut motor_power = 0.0;
        let mut param_power = 0.0;
        for (j, &t_m) in tm.iter().enumerate() {
            let (r, p, g, b) = (dof::rotor(j), dof::pinion(j), dof::gear(j), dof::gearbox(j));
            let spin = dof::wheelset(j) + 4;
            let frame_pitch = dof::frame(j / 2) + 4;
            if slow {
                f[frame_pitch] += t_m;
                continue;
            }
            let tw = q[r] - q[p];
            let twd = qd[r] - qd[p];
            let t_c = dr.k_c * tw + dr.c_c * twd;
            f[r] += -t_c - t_m;
            f[p] += t_c;
            f[frame_pitch] += t_m;
            motor_power += t_m * (qd[frame_pitch] - qd[r]);
            dissipated += dr.c_c * twd * twd;

            let delta = -rb1 * (q[p] - q[b]) - rb2 * (q[g] - q[b]);
            let deltad = -rb1 * (qd[p] - qd[b]) - rb2 * (qd[g] - qd[b]);
            let turns = dr.z_pinion * (q[b] - q[p]) / std::f64::consts::TAU + dr.phi0;
            let (shape, slope) = dr.gear.shape_and_slope(turns);
            let k = dr.gear.k_mean * shape;
            let bh = dr.half_backlash;
            let (fe, engaged) = if delta > bh {
                (delta - bh, true)
            } else if delta < -bh {
                (delta + bh, true)
            } else {
                (0.0, false)
            };
            let fm = k * fe + if engaged { dr.c_mesh * deltad } else { 0.0 };
            f[p] += rb1 * fm;
            f[g] += rb2 * fm;
            f[b] -= (rb1 + rb2) * fm;
            if engaged {
                dissipated += dr.c_mesh * deltad * deltad;
            }
            let kdot =
                dr.gear.k_mean * slope * dr.z_pinion * (qd[b] - qd[p]) / std::f64::consts::TAU;
            param_power += 0.5 * kdot * fe * fe;

            let tg = q[g] - q[spin];
            let tgd = qd[g] - qd[spin];
            let t_gw = dr.k_gw * tg + dr.c_gw * tgd;
            f[g] -= t_gw;
            f[spin] += t_gw;
            dissipated += dr.c_gw * tgd * tgd;
            if let Some(d) = diag.as_deref_mut() {
                d.mesh_force[j] = fm;
                d.mesh_deflection[j] = delta;
                d.mesh_stiffness[j] = k;
                d.coupling[j] = t_c;
                d.gear_axle[j] = t_gw;
            }
        }

        // Running resistance, Eq. (15), at the car body CoG.
        let vx = qd[dof::BODY];
        let v = vx.abs();
        let [ra, rb, rc] = self.resistance;
        let f_res = if fast {
            0.0
        } else {
            -(self.total_mass / 1000.0) * (ra + rb * v + rc * v * v) * (vx / 0.01).clamp(-1.0, 1.0)
        };
        f[dof::BODY] += f_res;

        if fast {
            for &d in &FAST_DOFS {
                dy[d] = qd[d];
                dy[NQ + d] = f[d] * self.inv_mass[d];
            }
        } else {
            dy[..NQ].copy_from_slice(qd);
            for i in 0..NQ {
                dy[NQ + i] = f[i] * self.inv_mass[i];
            }
        }
        dy[I_WORK] = motor_power + f_res * vx - dissipated + creep_power + param_power;
        if let Some(d) = diag {
            d.resistance = -f_res;
            d.motor_power = motor_power;
            d.accel = [dy[NQ], dy[NQ + 1], dy[NQ + 2]];
        }
    }

    /// Forces of a list of elements into `f` (and Maxwell rates into `dy`); returns the
    /// power they dissipate.
    fn element_forces(
        &self,
        elements: &[Element],
        y: &[f64],
        f: &mut [f64; NQ],
        dy: &mut [f64],
        mut diag: Option<&mut Diag>,
    ) -> f64 {
        let (q, qd) = (&y[..NQ], &y[NQ..2 * NQ]);
        let mut dissipated = 0.0;
        for e in elements {
            if let Law::Constant { f: fc } = e.law {
                let (_, _, rhoj) = kinematics(&e.j, q, qd);
                apply(&e.j, fc, rhoj, 1.0, f);
                continue;
            }
            if let Law::Spring { k, f0, c } = e.law {
                let (pi, vi, rhoi) = kinematics(&e.i, q, qd);
                let (pj, vj, rhoj) = kinematics(&e.j, q, qd);
                let mut force = [0.0; 3];
                for a in 0..3 {
                    let (u, ud) = (pj[a] - pi[a], vj[a] - vi[a]);
                    let fd = c[a] * ud;
                    force[a] = f0[a] - k[a] * u - fd;
                    dissipated += fd * ud;
                }
                apply(&e.j, force, rhoj, 1.0, f);
                apply(&e.i, force, rhoi, -1.0, f);
                if let (Some(d), Slot::AirSpring(n)) = (diag.as_deref_mut(), e.slot) {
                    d.air_spring[n] = force[2];
                }
                continue;
            }
            let axis = match e.law {
                Law::Axis { axis, .. } | Law::Stop { axis, .. } | Law::Maxwell { axis, .. } => axis,
                Law::Spring { .. } | Law::Constant { .. } => unreachable!("handled above"),
            };
            let (ui, vi, rbi, rci) = axis_kinematics(&e.i, axis, q, qd);
            let (uj, vj, rbj, rcj) = axis_kinematics(&e.j, axis, q, qd);
            let (u, ud) = (uj - ui, vj - vi);
            let force = match e.law {
                Law::Axis { k, f0, damper, .. } => {
                    let fd = damper.force(ud);
                    dissipated += fd * ud;
                    f0 - k * u - fd
                }
                Law::Stop { gap, k1, k3, .. } => {
                    let ex = u.abs() - gap;
                    if ex > 0.0 {
                        -u.signum() * (k1 * ex + k3 * ex * ex * ex)
                    } else {
                        0.0
                    }
                }
                Law::Maxwell {
                    slot, ks, damper, ..
                } => {
                    let tension = y[I_MAXWELL + slot];
                    let vd = damper.velocity(tension);
                    dy[I_MAXWELL + slot] = ks * (ud - vd);
                    dissipated += tension * vd;
                    -tension
                }
                Law::Spring { .. } | Law::Constant { .. } => unreachable!("handled above"),
            };
            apply_axis(&e.j, axis, force, rbj, rcj, f);
            apply_axis(&e.i, axis, -force, rbi, rci, f);
            if let Some(d) = diag.as_deref_mut() {
                match e.slot {
                    Slot::None | Slot::AirSpring(_) => {}
                    Slot::Primary(n) => d.primary[n] = force,
                    Slot::TractionRod(n) => d.traction_rod[n] = force,
                    Slot::YawDamper(n) => d.yaw_damper[n] = -force,
                }
            }
        }

        dissipated
    }

    /// The secondary suspension (car body ↔ frames) at `y`, held over a multirate slow step.
    pub fn secondary(&self, y: &[f64]) -> Held {
        let mut held = Held {
            f: [0.0; NQ],
            maxwell: [0.0; 4],
            dissipated: 0.0,
        };
        let mut dy = [0.0; NY];
        held.dissipated = self.element_forces(&self.secondary, y, &mut held.f, &mut dy, None);
        held.maxwell.copy_from_slice(&dy[I_MAXWELL..I_MAXWELL + 4]);
        held
    }

    /// Mechanical energy: kinetic, gravitational (including the preloads that balance it)
    /// and elastic, J. Zero-point: the design position at rest has the Hertz and preload
    /// terms only.
    pub fn energy(&self, y: &[f64]) -> f64 {
        let (q, qd) = (&y[..NQ], &y[NQ..2 * NQ]);
        let mut e: f64 = (0..NQ).map(|i| 0.5 * self.mass[i] * qd[i] * qd[i]).sum();
        for &(i, w) in &self.weights {
            e += w * q[i];
        }
        for el in self.primary.iter().chain(&self.secondary) {
            if let Law::Constant { f } = el.law {
                let dj = displacement2(&el.j, q);
                e -= f[0] * dj[0] + f[1] * dj[1] + f[2] * dj[2];
                continue;
            }
            let (pi, _, _) = kinematics(&el.i, q, qd);
            let (pj, _, _) = kinematics(&el.j, q, qd);
            let u = [pj[0] - pi[0], pj[1] - pi[1], pj[2] - pi[2]];
            let di = displacement2(&el.i, q);
            let dj = displacement2(&el.j, q);
            let u2 = [dj[0] - di[0], dj[1] - di[1], dj[2] - di[2]];
            e += match el.law {
                Law::Spring { k, f0, .. } => (0..3)
                    .map(|a| 0.5 * k[a] * u[a] * u[a] - f0[a] * u2[a])
                    .sum(),
                Law::Axis { axis, k, f0, .. } => 0.5 * k * u[axis] * u[axis] - f0 * u2[axis],
                Law::Stop { axis, gap, k1, k3 } => {
                    let ex = (u[axis].abs() - gap).max(0.0);
                    0.5 * k1 * ex * ex + 0.25 * k3 * ex.powi(4)
                }
                Law::Maxwell { slot, ks, .. } => {
                    let t = y[I_MAXWELL + slot];
                    t * t / (2.0 * ks)
                }
                Law::Constant { .. } => unreachable!("handled above"),
            };
        }
        for k in 0..2 {
            let d = q[dof::frame(k) + 3] - q[dof::BODY + 3];
            e += 0.5 * self.k_ar * d * d;
        }
        let c = &self.contact;
        for j in 0..4 {
            let w = dof::wheelset(j);
            for s in [1.0, -1.0] {
                let delta = c.delta0 - q[w + 2] - s * c.b0 * q[w + 3] + s * c.lambda * q[w + 1];
                if delta > 0.0 {
                    e += 0.4 * c.c_hertz * delta * delta * delta.sqrt();
                }
            }
        }
        let dr = &self.drive;
        for j in 0..4 {
            let (r, p, g, b) = (dof::rotor(j), dof::pinion(j), dof::gear(j), dof::gearbox(j));
            let tw = q[r] - q[p];
            e += 0.5 * dr.k_c * tw * tw;
            let delta = -dr.gear.rb1 * (q[p] - q[b]) - dr.gear.rb2 * (q[g] - q[b]);
            let bh = dr.half_backlash;
            let fe = if delta > bh {
                delta - bh
            } else if delta < -bh {
                delta + bh
            } else {
                0.0
            };
            let turns = dr.z_pinion * (q[b] - q[p]) / std::f64::consts::TAU + dr.phi0;
            e += 0.5 * dr.gear.k_mean * dr.gear.shape(turns) * fe * fe;
            let tg = q[g] - q[dof::wheelset(j) + 4];
            e += 0.5 * dr.k_gw * tg * tg;
        }
        e
    }
}

/// One classical Runge–Kutta step of size `h` in place; `k` is scratch of four stages and
/// a temporary.
pub fn rk4_step(v: &Vehicle, y: &mut [f64], tm: &[f64; 4], h: f64, k: &mut [[f64; NY]; 5]) {
    let [k1, k2, k3, k4, tmp] = k;
    v.rhs(y, tm, k1, None);
    for i in 0..NY {
        tmp[i] = y[i] + 0.5 * h * k1[i];
    }
    v.rhs(tmp, tm, k2, None);
    for i in 0..NY {
        tmp[i] = y[i] + 0.5 * h * k2[i];
    }
    v.rhs(tmp, tm, k3, None);
    for i in 0..NY {
        tmp[i] = y[i] + h * k3[i];
    }
    v.rhs(tmp, tm, k4, None);
    for i in 0..NY {
        y[i] += h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
    }
}

/// The fast DOFs of the multirate scheme: per wheelset the spin, gear, pinion, rotor and
/// gearbox housing (the drive train with the 1.6 kHz mesh and the 5 kHz gear restraint).
pub const FAST_DOFS: [usize; 20] = {
    let mut d = [0usize; 20];
    let mut j = 0;
    while j < 4 {
        d[5 * j] = dof::wheelset(j) + 4;
        d[5 * j + 1] = dof::gear(j);
        d[5 * j + 2] = dof::pinion(j);
        d[5 * j + 3] = dof::rotor(j);
        d[5 * j + 4] = dof::gearbox(j);
        j += 1;
    }
    d
};

/// Slow DOFs the fast part reads, extrapolated over the slow step.
const EXTRAPOLATED: [usize; 6] = [
    dof::frame(0) + 4,
    dof::frame(1) + 4,
    dof::wheelset(0),
    dof::wheelset(1),
    dof::wheelset(2),
    dof::wheelset(3),
];

const IS_FAST: [bool; NY] = {
    let mut m = [false; NY];
    let mut k = 0;
    while k < 20 {
        m[FAST_DOFS[k]] = true;
        m[NQ + FAST_DOFS[k]] = true;
        k += 1;
    }
    m
};

/// Scratch of the multirate step.
#[derive(Debug, Clone)]
pub struct Multirate {
    y0: [f64; NY],
    tmp: [f64; NY],
    z: [f64; NY],
    slow: [[f64; NY]; 4],
    fast: [[f64; NY]; 4],
    snaps: [[f64; NY]; 3],
}

impl Default for Multirate {
    fn default() -> Self {
        Multirate {
            y0: [0.0; NY],
            tmp: [0.0; NY],
            z: [0.0; NY],
            slow: [[0.0; NY]; 4],
            fast: [[0.0; NY]; 4],
            snaps: [[0.0; NY]; 3],
        }
    }
}

impl Vehicle {
    /// The contact torque on every spin and its derivatives in Ω and Ẋ_w at `y`; `slow`
    /// is the slow part's derivative at `y`, whose spin accelerations are the contact torque
    /// alone (the drive train is not in it).
    fn linearise_contact(&self, y: &[f64], slow: &[f64]) -> Linear {
        let (q, qd) = (&y[..NQ], &y[NQ..2 * NQ]);
        let mut lin = Linear::default();
        let mut v = [0.0; NQ];
        v.copy_from_slice(qd);
        for j in 0..4 {
            let w = dof::wheelset(j);
            let torque = |v: &[f64]| self.contact.wheelset(q, v, w, None).q[4];
            let base = slow[NQ + w + 4] * self.mass[w + 4];
            let d_om = 1e-6 * (1.0 + qd[w + 4].abs());
            v[w + 4] += d_om;
            let t_om = torque(&v);
            v[w + 4] = qd[w + 4];
            let d_x = 1e-6 * (1.0 + qd[w].abs());
            v[w] += d_x;
            let t_x = torque(&v);
            v[w] = qd[w];
            lin.base[j] = base;
            lin.omega0[j] = qd[w + 4];
            lin.x_dot0[j] = qd[w];
            lin.d_omega[j] = (t_om - base) / d_om;
            lin.d_x_dot[j] = (t_x - base) / d_x;
        }
        // Housing moments: all four pitches perturbed at once (each housing's moment
        // depends on its own pitch only).
        let moments = |z: &[f64]| {
            let mut f = [0.0; NQ];
            let mut scratch = [0.0; NY];
            self.element_forces(&self.fast_elements, z, &mut f, &mut scratch, None);
            [0, 1, 2, 3].map(|j| f[dof::gearbox(j)])
        };
        let mut z = [0.0; NY];
        z.copy_from_slice(y);
        let base = moments(&z);
        let (d_th, d_rt) = (1e-6, 1e-4);
        for j in 0..4 {
            z[dof::gearbox(j)] += d_th;
        }
        let m_th = moments(&z);
        for j in 0..4 {
            z[dof::gearbox(j)] = y[dof::gearbox(j)];
            z[NQ + dof::gearbox(j)] += d_rt;
        }
        let m_rt = moments(&z);
        for j in 0..4 {
            let b = dof::gearbox(j);
            lin.housing[j] = base[j];
            lin.theta0[j] = y[b];
            lin.rate0[j] = y[NQ + b];
            lin.d_theta[j] = (m_th[j] - base[j]) / d_th;
            lin.d_rate[j] = (m_rt[j] - base[j]) / d_rt;
        }
        lin
    }
}

/// One multirate step of length `big_h`: the drive trains (fast DOFs) in two RK4 steps of
/// `big_h/2` with the other DOFs extrapolated from the step's start and the contact torque
/// linearised there; then everything else (slow DOFs, Maxwell forces, work) in one RK4 step
/// of `big_h` whose stages take the fast DOFs from that fast trajectory (at 0, ½, 1).
pub fn multirate_step(v: &Vehicle, y: &mut [f64], tm: &[f64; 4], big_h: f64, s: &mut Multirate) {
    let Multirate {
        y0,
        tmp,
        z,
        slow,
        fast,
        snaps,
    } = s;
    y0.copy_from_slice(y);
    let held = v.secondary(y0);
    v.rhs_part(y0, tm, &mut slow[0], None, Part::Slow(&held));
    let lin = v.linearise_contact(y0, &slow[0]);
    let h = 0.5 * big_h;
    z.copy_from_slice(y0);
    tmp.copy_from_slice(y0);
    snaps[0].copy_from_slice(y0);
    let mut fast_work = 0.0;
    for sub in 0..2 {
        let t0 = sub as f64 * h;
        for stage in 0..4 {
            let (dt, from) = [
                (0.0, None),
                (0.5 * h, Some(0)),
                (0.5 * h, Some(1)),
                (h, Some(2)),
            ][stage];
            let tau = t0 + dt;
            // The fast part reads the frame pitch rates (motor power) and the wheelsets'
            // forward velocities (linearised contact torque) of the slow DOFs.
            for i in EXTRAPOLATED {
                if !IS_FAST[i] {
                    let a = slow[0][NQ + i];
                    tmp[i] = y0[i] + tau * (y0[NQ + i] + 0.5 * tau * a);
                    tmp[NQ + i] = y0[NQ + i] + tau * a;
                }
            }
            for &d in &FAST_DOFS {
                for i in [d, NQ + d] {
                    tmp[i] = match from {
                        None => z[i],
                        Some(k) => z[i] + dt * fast[k][i],
                    };
                }
            }
            v.rhs_part(tmp, tm, &mut fast[stage], None, Part::Fast(&lin));
        }
        for &d in &FAST_DOFS {
            for i in [d, NQ + d] {
                z[i] += h / 6.0 * (fast[0][i] + 2.0 * (fast[1][i] + fast[2][i]) + fast[3][i]);
            }
        }
        fast_work += h / 6.0
            * (fast[0][I_WORK] + 2.0 * (fast[1][I_WORK] + fast[2][I_WORK]) + fast[3][I_WORK]);
        for &d in &FAST_DOFS {
            snaps[sub + 1][d] = z[d];
            snaps[sub + 1][NQ + d] = z[NQ + d];
        }
    }
    for (stage, (dt, snap)) in [(0.5 * big_h, 1), (0.5 * big_h, 1), (big_h, 2)]
        .into_iter()
        .enumerate()
    {
        for i in 0..NY {
            tmp[i] = if IS_FAST[i] {
                snaps[snap][i]
            } else {
                y0[i] + dt * slow[stage][i]
            };
        }
        v.rhs_part(tmp, tm, &mut slow[stage + 1], None, Part::Slow(&held));
    }
    for i in 0..NY {
        y[i] = if IS_FAST[i] {
            snaps[2][i]
        } else {
            y0[i] + big_h / 6.0 * (slow[0][i] + 2.0 * (slow[1][i] + slow[2][i]) + slow[3][i])
        };
    }
    y[I_WORK] += fast_work;
}
