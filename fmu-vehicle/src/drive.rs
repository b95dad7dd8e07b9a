//! The four drive trains: motor rotor, flexible coupling, pinion, the helical gear mesh
//! (time-varying stiffness from [`crate::gear`], backlash, damping along the line of
//! action), the gear held on its axle by a stiff restraint, and the gearbox housing that
//! takes the mesh reaction. Their forces, powers and stored energy.

use crate::dof::{self, NQ};
use crate::dynamics::Diag;
use crate::excitation::Excitation;
use crate::gear::Gear;

/// Drive-train constants (per drive, all alike but for the gears' excitations).
#[derive(Debug, Clone)]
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
    /// The gear is held on its axle rigidly (a constraint applied by the equations of
    /// motion) instead of through the restraint `k_gw`, `c_gw`.
    pub rigid_seat: bool,
    /// Each pair's transmission error, run-out and tooth fault ([`crate::excitation`]).
    pub excitation: [Excitation; 4],
}

/// Powers summed over an evaluation of the equations of motion, W.
#[derive(Debug, Clone, Copy, Default)]
pub struct Powers {
    /// Delivered by the motors (air-gap torque times rotor speed relative to its frame).
    pub motor: f64,
    /// Dissipated by dampers (and the anti-yaw dampers' Maxwell elements).
    pub dissipated: f64,
    /// Put in by the time-varying mesh stiffness and the transmission error:
    /// ½ k̇ (δ − e)² − k (δ − e) ė.
    pub parametric: f64,
}

impl Drive {
    /// Mesh deflection beyond the backlash and whether the teeth are in contact.
    #[inline]
    fn engagement(&self, delta: f64) -> (f64, bool) {
        let bh = self.half_backlash;
        if delta > bh {
            (delta - bh, true)
        } else if delta < -bh {
            (delta + bh, true)
        } else {
            (0.0, false)
        }
    }

    /// Mesh deflection along the line of action, m, and the mesh cycles turned.
    #[inline]
    fn mesh(&self, j: usize, q: &[f64]) -> (f64, f64) {
        let (p, g, b) = (dof::pinion(j), dof::gear(j), dof::gearbox(j));
        let delta = -self.gear.rb1 * (q[p] - q[b]) - self.gear.rb2 * (q[g] - q[b]);
        let turns = self.z_pinion * (q[b] - q[p]) / std::f64::consts::TAU + self.phi0;
        (delta, turns)
    }

    /// Mesh stiffness, N/m, the transmission error, m, and their derivatives in mesh cycles
    /// of drive `j` at `turns`.
    #[inline]
    fn stiffness_and_error(&self, j: usize, turns: f64) -> (f64, f64, f64, f64) {
        let (shape, slope) = self.gear.shape_and_slope(turns);
        let x = &self.excitation[j];
        if !x.is_active() {
            return (self.gear.k_mean * shape, self.gear.k_mean * slope, 0.0, 0.0);
        }
        let (factor, dfactor) = x.stiffness(turns);
        let (e, de) = x.error(turns);
        let k = self.gear.k_mean * shape * factor;
        let dk = self.gear.k_mean * (slope * factor + shape * dfactor);
        (k, dk, e, de)
    }

    /// Whether the mesh of drive `j` bears on the flank against its motor torque `t_m`
    /// (N·m, above 1 N·m either way): the transmission error drives the mesh through zero,
    /// where teeth with backlash would separate and strike the other flank (rattle), and this
    /// model, with both flanks in contact, is no longer valid. Only pairs with excitations
    /// are watched (without them the mesh follows the torque).
    pub fn flank_reversed(&self, j: usize, q: &[f64], t_m: f64) -> bool {
        if !self.excitation[j].is_active() || t_m.abs() <= 1.0 {
            return false;
        }
        let (delta, turns) = self.mesh(j, q);
        let (_, _, e, _) = self.stiffness_and_error(j, turns);
        let (fe, engaged) = self.engagement(delta - e);
        engaged && fe * t_m < 0.0
    }

    /// The forces of drive `j` with motor torque `t_m` into `f`, its powers into `powers`.
    #[inline]
    pub fn forces(
        &self,
        j: usize,
        t_m: f64,
        y: &[f64],
        f: &mut [f64; NQ],
        powers: &mut Powers,
        diag: Option<&mut Diag>,
    ) {
        let (q, qd) = (&y[..NQ], &y[NQ..2 * NQ]);
        let (rb1, rb2) = (self.gear.rb1, self.gear.rb2);
        let (r, p, g, b) = (dof::rotor(j), dof::pinion(j), dof::gear(j), dof::gearbox(j));
        let spin = dof::wheelset(j) + 4;
        let frame_pitch = dof::frame(j / 2) + 4;
        let tw = q[r] - q[p];
        let twd = qd[r] - qd[p];
        let t_c = self.k_c * tw + self.c_c * twd;
        f[r] += -t_c - t_m;
        f[p] += t_c;
        f[frame_pitch] += t_m;
        powers.motor += t_m * (qd[frame_pitch] - qd[r]);
        powers.dissipated += self.c_c * twd * twd;

        let (delta, turns) = self.mesh(j, q);
        let deltad = -rb1 * (qd[p] - qd[b]) - rb2 * (qd[g] - qd[b]);
        let (k, dk, e, de) = self.stiffness_and_error(j, turns);
        let turns_d = self.z_pinion * (qd[b] - qd[p]) / std::f64::consts::TAU;
        let (fe, engaged) = self.engagement(delta - e);
        let fm = k * fe
            + if engaged {
                self.c_mesh * (deltad - de * turns_d)
            } else {
                0.0
            };
        f[p] += rb1 * fm;
        f[g] += rb2 * fm;
        f[b] -= (rb1 + rb2) * fm;
        if engaged {
            powers.dissipated += self.c_mesh * (deltad - de * turns_d).powi(2);
        }
        // The mesh damper does work on the bodies at δ̇ but dissipates at δ̇ − ė: the
        // transmission error puts in the difference, with the spring's −k (δ − e) ė.
        let damper = if engaged {
            self.c_mesh * (deltad - de * turns_d)
        } else {
            0.0
        };
        powers.parametric += 0.5 * dk * turns_d * fe * fe - (k * fe + damper) * de * turns_d;

        // With a rigid seat the constraint torque follows from the accelerations
        // (`Vehicle::rhs_part`); here it is the restraint's.
        let t_gw = if self.rigid_seat {
            0.0
        } else {
            let tg = q[g] - q[spin];
            let tgd = qd[g] - qd[spin];
            powers.dissipated += self.c_gw * tgd * tgd;
            self.k_gw * tg + self.c_gw * tgd
        };
        f[g] -= t_gw;
        f[spin] += t_gw;
        if let Some(d) = diag {
            d.mesh_force[j] = fm;
            d.mesh_deflection[j] = delta;
            d.mesh_stiffness[j] = k;
            d.coupling[j] = t_c;
            d.gear_axle[j] = t_gw;
        }
    }

    /// Energy stored in drive `j`: coupling, mesh and gear-axle restraint, J (in that
    /// order, to be summed as such).
    pub fn energy(&self, j: usize, q: &[f64]) -> [f64; 3] {
        let (r, p, g) = (dof::rotor(j), dof::pinion(j), dof::gear(j));
        let tw = q[r] - q[p];
        let (delta, turns) = self.mesh(j, q);
        let (k, _, e, _) = self.stiffness_and_error(j, turns);
        let (fe, _) = self.engagement(delta - e);
        let tg = q[g] - q[dof::wheelset(j) + 4];
        [
            0.5 * self.k_c * tw * tw,
            0.5 * k * fe * fe,
            if self.rigid_seat {
                0.0
            } else {
                0.5 * self.k_gw * tg * tg
            },
        ]
    }
}
