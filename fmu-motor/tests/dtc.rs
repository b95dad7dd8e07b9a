//! The DTC's discrete parts against geometry: sectors against atan2, and the switching table
//! against what each voltage vector does to the flux vector (radial component = flux change,
//! tangential component = torque change for forward rotation).

use fmu_motor::dtc::{flux_comparator, sector, select_vector, torque_comparator};
use fmu_motor::frames::{clarke, inverse_clarke};
use fmu_motor::inverter::{commutations, phase_voltages, vectors};
use num_complex::Complex64 as C;
use std::f64::consts::PI;

#[test]
fn sectors_match_atan2() {
    for i in 0..7200 {
        let deg = -180.0 + 0.05 * i as f64 + 0.013; // avoid exact boundaries
        let psi = C::from_polar(3.0, deg.to_radians());
        let expected = ((deg + 30.0).rem_euclid(360.0) / 60.0).floor() as u8 + 1;
        assert_eq!(sector(psi), expected, "angle {deg}°");
    }
    // Boundaries are half-open: 30° belongs to sector 2, −30° to sector 1.
    assert_eq!(sector(C::from_polar(1.0, PI / 6.0) * C::new(1.0, 1e-12)), 2);
    assert_eq!(
        sector(C::from_polar(1.0, -PI / 6.0) * C::new(1.0, 1e-12)),
        1
    );
}

#[test]
fn switching_table_moves_the_flux_as_demanded() {
    let u = vectors(3000.0);
    for s in 1..=6u8 {
        let centre = (f64::from(s) - 1.0) * PI / 3.0;
        for offset_deg in [-29.0f64, 0.0, 29.0] {
            let dir = C::from_polar(1.0, centre + offset_deg.to_radians());
            assert_eq!(sector(dir * 4.2), s);
            for flux_up in [true, false] {
                for torque in [1i8, -1] {
                    for previous in 0..8u8 {
                        let k = select_vector(s, flux_up, torque, previous, false);
                        assert!((1..=6).contains(&k));
                        let rel = u[k as usize] * dir.conj();
                        assert_eq!(
                            rel.re > 0.0,
                            flux_up,
                            "sector {s}, {offset_deg}°, flux_up {flux_up}, torque {torque}: U{k}"
                        );
                        assert_eq!(
                            rel.im > 0.0,
                            torque > 0,
                            "sector {s}, {offset_deg}°, torque {torque}: U{k}"
                        );
                    }
                }
            }
        }
        for previous in 0..8u8 {
            for flux_up in [true, false] {
                let z = select_vector(s, flux_up, 0, previous, false);
                assert!(z == 0 || z == 7, "hold must be a zero vector");
                assert_eq!(
                    commutations(previous, z),
                    commutations(previous, 0).min(commutations(previous, 7))
                );
                // Below the flux band a hold magnetises along the sector's own axis.
                let k = select_vector(s, flux_up, 0, previous, true);
                let rel = u[k as usize] * C::from_polar(1.0, -centre);
                assert!(
                    rel.re > 0.0 && rel.im.abs() < 1e-9 * rel.re,
                    "U{k} is radial in sector {s}"
                );
            }
        }
    }
}

#[test]
fn inverter_vectors_have_the_power_invariant_magnitude() {
    let vdc = 3000.0;
    let u = vectors(vdc);
    assert!(u[0].norm() < 1e-12 && u[7].norm() < 1e-12);
    for (k, uk) in u.iter().enumerate().skip(1).take(6) {
        assert!((uk.norm() - (2.0f64 / 3.0).sqrt() * vdc).abs() < 1e-9);
        let angle = uk.arg().rem_euclid(2.0 * PI);
        assert!(
            (angle - (k as f64 - 1.0) * PI / 3.0).abs() < 1e-12,
            "U{k} at {angle}"
        );
        // Phase voltages of a star load with isolated neutral sum to zero.
        let v = phase_voltages(vdc, k as u8);
        assert!((v[0] + v[1] + v[2]).abs() < 1e-9);
    }
}

#[test]
fn clarke_is_power_invariant() {
    let (u, i) = ([310.0, -120.0, -190.0], [12.0, 40.0, -52.0]);
    let p_abc: f64 = u.iter().zip(i).map(|(a, b)| a * b).sum();
    let (ua, ia) = (clarke(u), clarke(i));
    assert!((p_abc - (ua.re * ia.re + ua.im * ia.im)).abs() < 1e-9);
    let back = inverse_clarke(ia);
    for k in 0..3 {
        assert!((back[k] - i[k]).abs() < 1e-12);
    }
    // A balanced set of RMS value X has αβ magnitude √3·X.
    let x = 100.0;
    let set = [0.0, 2.0 * PI / 3.0, 4.0 * PI / 3.0].map(|p: f64| x * 2f64.sqrt() * (0.3 - p).cos());
    assert!((clarke(set).norm() - 3f64.sqrt() * x).abs() < 1e-9);
}

#[test]
fn comparators_have_hysteresis() {
    assert!(flux_comparator(false, 4.17, 4.2, 0.02));
    assert!(!flux_comparator(true, 4.23, 4.2, 0.02));
    assert!(flux_comparator(true, 4.21, 4.2, 0.02));
    assert!(!flux_comparator(false, 4.19, 4.2, 0.02));
    assert_eq!(torque_comparator(0, 151.0, 150.0), 1);
    assert_eq!(torque_comparator(1, 10.0, 150.0), 1);
    assert_eq!(torque_comparator(1, -0.1, 150.0), 0);
    assert_eq!(torque_comparator(0, -149.0, 150.0), 0);
    assert_eq!(torque_comparator(0, -151.0, 150.0), -1);
    assert_eq!(torque_comparator(-1, -10.0, 150.0), -1);
    assert_eq!(torque_comparator(-1, 0.1, 150.0), 0);
}
