//! Force elements between the bodies: where their ends attach (small rotations of the
//! bodies, second-order displacements for the energy), their constitutive laws (springs with
//! preload, bilinear dampers, bump stops, Maxwell elements, constant weights), the
//! generalised forces they apply and the potential energy they store.

use crate::dof::{self, I_MAXWELL, NQ};
use crate::dynamics::Diag;

/// Where an element end sits: translation DOF (three from `t`), rotation DOF about x, y, z,
/// and the arm ρ from the body's reference point to the attachment point.
#[derive(Debug, Clone, Copy)]
pub struct Attach {
    t: usize,
    r: [usize; 3],
    rho: [f64; 3],
}

impl Attach {
    /// Attachment on the car body, a frame (k), an axle box (j, side) or a gearbox (j), for
    /// the design point `p` and the body's reference point `reference`.
    pub fn body(first: usize, p: [f64; 3], reference: [f64; 3]) -> Attach {
        Attach {
            t: first,
            r: [first + 3, first + 4, first + 5],
            rho: [0, 1, 2].map(|k| p[k] - reference[k]),
        }
    }
    /// A body slaved to wheelset `j` (translation, roll, yaw) with its own pitch DOF.
    pub fn slaved(j: usize, pitch: usize, p: [f64; 3], reference: [f64; 3]) -> Attach {
        let w = dof::wheelset(j);
        Attach {
            t: w,
            r: [w + 3, pitch, w + 5],
            rho: [0, 1, 2].map(|k| p[k] - reference[k]),
        }
    }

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

impl Element {
    /// Potential energy stored in the element (the work of its preload included; a
    /// `Constant` weight counts as a potential −f·d with the second-order displacement d),
    /// J.
    pub fn energy(&self, y: &[f64]) -> f64 {
        let el = self;
        let (q, qd) = (&y[..NQ], &y[NQ..2 * NQ]);
        if let Law::Constant { f } = el.law {
            let dj = displacement2(&el.j, q);
            return -(f[0] * dj[0] + f[1] * dj[1] + f[2] * dj[2]);
        }
        let (pi, _, _) = kinematics(&el.i, q, qd);
        let (pj, _, _) = kinematics(&el.j, q, qd);
        let u = [pj[0] - pi[0], pj[1] - pi[1], pj[2] - pi[2]];
        let di = displacement2(&el.i, q);
        let dj = displacement2(&el.j, q);
        let u2 = [dj[0] - di[0], dj[1] - di[1], dj[2] - di[2]];
        match el.law {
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
        }
    }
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

/// Forces of a list of elements into `f` (and Maxwell rates into `dy`); returns the
/// power they dissipate.
pub fn forces(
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
