//! MotorCar's linear lateral stability on straight, smooth track, from the model's own
//! equations: the least damped lateral mode's frequency and damping ratio over speed, and the
//! linear critical speed where its damping crosses zero.
//!
//!     cargo run --release -p fmu-vehicle --example stability [NAME=VALUE ...]
//!
//! NAME=VALUE overrides a real parameter of MotorCar (e.g. lambda=0.1, c_yd=600000).

use fmi_core::Values;
use fmu_vehicle::setup::build;
use fmu_vehicle::stability::{critical_speed, least_damped};
use fmu_vehicle::variables::{INTEGERS, REALS};

fn main() {
    let mut v = Values::from_start(REALS, INTEGERS, &[]);
    for arg in std::env::args().skip(1) {
        let parsed = arg.split_once('=').and_then(|(name, x)| {
            let k = REALS.iter().position(|r| r.name == name)?;
            Some((k, x.parse::<f64>().ok()?))
        });
        match parsed {
            Some((k, x)) => v.reals[k] = x,
            None => {
                eprintln!("stability: '{arg}' is not NAME=VALUE for a real parameter of MotorCar");
                std::process::exit(2);
            }
        }
    }
    let veh = match build(&v) {
        Ok(veh) => veh,
        Err(e) => {
            eprintln!("stability: {e}");
            std::process::exit(2);
        }
    };
    println!("speed_kmh,frequency_hz,damping_ratio");
    for kmh in (1..=30).map(|k| 20.0 * k as f64) {
        let m = least_damped(&veh, kmh / 3.6);
        println!("{kmh:.0},{:.4},{:.5}", m.frequency, m.damping);
    }
    match critical_speed(&veh, 10.0, 250.0) {
        Some(c) => eprintln!("linear critical speed {:.1} km/h", 3.6 * c),
        None => eprintln!("no linear critical speed between 36 and 900 km/h"),
    }
}
