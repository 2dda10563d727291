//! Random scenarios for the property tests: most members plausible, some nasty (NaN, ±∞,
//! negative, zero, extreme), every motor kind, drag model, deployment and integrator.

use proptest::prelude::*;
use rocket_sim_core::atmosphere::AtmosphereModel;
use rocket_sim_core::drag::DragModel;
use rocket_sim_core::gravity::GravityModel;
use rocket_sim_core::recovery::{Deployment, Parachute};
use rocket_sim_core::{
    Integrator, IntegratorSettings, Launch, MotorSpec, Scenario, Stage, Wind, WindProfile,
};

/// Values that break naive code, for any numeric member: invalid ones (NaN, ±∞, negative),
/// zeros, and valid but extreme ones (1e-300, the smallest subnormal, 1e300, `f64::MAX`).
pub const NASTY: &[f64] = &[
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    -1.0,
    -1e-300,
    0.0,
    -0.0,
    1e-300,
    5e-324,
    f64::MIN_POSITIVE,
    1e300,
    f64::MAX,
    -1e300,
];

/// The invalid values and zeros of [`NASTY`], without the valid extremes (which
/// `flights_are_finite_and_above_the_pad_for_any_input` adds).
pub const INVALID_OR_ZERO: &[f64] =
    &[f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -1.0, -1e-300, 0.0, -0.0, -1e300];

/// Mostly a plausible value in `lo..hi`, sometimes a nasty one (1 in 31, so that with ~15
/// numeric members about half the scenarios are valid and fly).
pub fn number(lo: f64, hi: f64, nasty: &'static [f64]) -> impl Strategy<Value = f64> {
    prop_oneof![30 => lo..hi, 1 => prop::sample::select(nasty)]
}

/// Mostly 10^e for e in `lo_exp..hi_exp` (log-uniform), sometimes a nasty value.
pub fn log_number(lo_exp: f64, hi_exp: f64, nasty: &'static [f64]) -> impl Strategy<Value = f64> {
    prop_oneof![
        30 => (lo_exp..hi_exp).prop_map(|e| 10f64.powf(e)),
        1 => prop::sample::select(nasty),
    ]
}

/// A time step: mostly 1 ms to 10 s (log-uniform), rarely 0.1 ms to 1 ms (long runs), or nasty.
pub fn time_step_s(nasty: &'static [f64]) -> impl Strategy<Value = f64> {
    prop_oneof![
        30 => (-3.0f64..1.0).prop_map(|e| 10f64.powf(e)),
        2 => (-4.0f64..-3.0).prop_map(|e| 10f64.powf(e)),
        1 => prop::sample::select(nasty),
    ]
}

/// A tolerance: mostly 1e-12 to 1e-3, sometimes nasty.
pub fn tolerance(nasty: &'static [f64]) -> impl Strategy<Value = f64> {
    log_number(-12.0, -3.0, nasty)
}

pub fn integrator(nasty: &'static [f64]) -> impl Strategy<Value = IntegratorSettings> {
    let method = prop::sample::select(Integrator::ALL.to_vec());
    (method, time_step_s(nasty), tolerance(nasty), tolerance(nasty))
        .prop_map(|(method, dt_s, rtol, atol)| IntegratorSettings { method, dt_s, rtol, atol })
}

/// Built-in names, known (in several spellings) and unknown.
pub const MOTOR_NAMES: [&str; 15] = [
    "C6",
    "F50T",
    "AeroTech_H242",
    "h242t",
    "c6",
    " H242T ",
    "B6-0",
    "F50T",
    "M1670-BS",
    "Cesaroni_M1670",
    "Estes_B6-0",
    "Z9",
    "",
    "H242",
    "C6\u{0}",
];

/// A number as an `.eng` file might write it, or not.
pub fn eng_number(nasty: &'static [f64]) -> impl Strategy<Value = String> {
    prop_oneof![
        20 => (0.001f64..100.0).prop_map(|v| format!("{v:.3}")),
        4 => number(-10.0, 3000.0, nasty).prop_map(|v| v.to_string()),
        1 => prop::sample::select(vec!["x".into(), "1e999".into(), "-0".into(), String::new()]),
    ]
}

/// A small `.eng` text: a header, 0 to 6 points, random line endings, maybe a random tail.
/// Mostly well formed (increasing times, propellant lighter than the motor) so that many
/// motors are read and flown; otherwise any numbers in any order.
pub fn eng_text(nasty: &'static [f64]) -> impl Strategy<Value = String> {
    let masses = (0.001f64..1.0, 1.01f64..3.0).prop_map(|(propellant_kg, ratio)| {
        (format!("{propellant_kg:.4}"), format!("{:.4}", propellant_kg * ratio))
    });
    let random_masses = (eng_number(nasty), eng_number(nasty));
    let header = (
        "[A-Z][0-9]{1,3}",
        eng_number(nasty),
        eng_number(nasty),
        prop::sample::select(vec!["0", "P", "3-5-7"]),
        prop_oneof![4 => masses, 1 => random_masses],
        prop::sample::select(vec!["Test", "A B", "Estes ", ""]),
    );
    let increasing =
        prop::collection::vec((0.001f64..0.5, 0.0f64..500.0), 1..7).prop_map(|steps| {
            let mut t_s = 0.0;
            let to_text = |(dt_s, f_n): (f64, f64)| {
                t_s += dt_s;
                (format!("{t_s:.3}"), format!("{f_n:.2}"))
            };
            steps.into_iter().map(to_text).collect::<Vec<_>>()
        });
    let random = prop::collection::vec((eng_number(nasty), eng_number(nasty)), 0..7);
    let points = prop_oneof![4 => increasing, 1 => random];
    let ending = prop::sample::select(vec!["\n", "\r\n", "\r"]);
    let tail = prop_oneof![6 => Just(String::new()), 1 => "[ -~\n;]{0,40}"];
    (header, points, ending, tail).prop_map(|(h, points, ending, tail)| {
        let (propellant, total) = h.4;
        let mut text =
            format!("; random\n{} {} {} {} {propellant} {total} {}", h.0, h.1, h.2, h.3, h.5);
        for (t, f) in points {
            text.push_str(&format!("{ending}{t} {f}"));
        }
        text + ending + &tail
    })
}

pub fn motor(nasty: &'static [f64]) -> impl Strategy<Value = MotorSpec> {
    let constant =
        (log_number(-1.0, 4.7, nasty), log_number(-2.0, 3.0, nasty), log_number(-2.0, 2.0, nasty))
            .prop_map(|(thrust_n, fuel_mass_kg, burn_rate_kg_s)| MotorSpec::Constant {
                thrust_n,
                fuel_mass_kg,
                burn_rate_kg_s,
            });
    let builtin = prop::sample::select(MOTOR_NAMES.to_vec())
        .prop_map(|name| MotorSpec::Builtin { name: name.to_string() });
    let name =
        prop::option::of(prop::sample::select(vec!["A1".to_string(), "a1".into(), "X".into()]));
    let eng =
        (eng_text(nasty), name).prop_map(|(file_text, motor)| MotorSpec::Eng { file_text, motor });
    prop_oneof![4 => constant, 3 => builtin, 2 => eng]
}

pub fn stage(nasty: &'static [f64]) -> impl Strategy<Value = Stage> {
    // Mostly no delay: a first stage must have none.
    let delay = prop_oneof![10 => Just(0.0), 1 => number(0.0, 5.0, nasty)];
    (log_number(-2.0, 2.5, nasty), motor(nasty), delay).prop_map(
        |(dry_mass_kg, motor, ignition_delay_s)| Stage { dry_mass_kg, motor, ignition_delay_s },
    )
}

pub fn drag(nasty: &'static [f64]) -> impl Strategy<Value = DragModel> {
    let constant = number(0.0, 2.0, nasty).prop_map(|cd| DragModel::Constant { cd });
    let points = || prop::collection::vec((number(0.0, 5.0, nasty), number(0.0, 2.0, nasty)), 0..6);
    let sorted = points().prop_map(|mut points| {
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        DragModel::MachTable { points }
    });
    let unsorted = points().prop_map(|points| DragModel::MachTable { points });
    prop_oneof![6 => constant, 3 => sorted, 1 => unsorted]
}

pub fn parachute(nasty: &'static [f64]) -> impl Strategy<Value = Option<Parachute>> {
    let deploy = prop_oneof![
        number(0.0, 10.0, nasty).prop_map(|delay_s| Deployment::Apogee { delay_s }),
        number(-10.0, 3000.0, nasty).prop_map(|altitude_m| Deployment::Altitude { altitude_m }),
    ];
    let chute = (number(0.0, 2.0, nasty), number(0.0, 3.0, nasty), deploy)
        .prop_map(|(cd, diameter_m, deploy)| Parachute { cd, diameter_m, deploy });
    prop::option::of(chute)
}

/// Mostly a vertical rail, sometimes tilted (up to past the accepted 85°).
pub fn launch(nasty: &'static [f64]) -> impl Strategy<Value = Launch> {
    let tilted = (number(0.0, 5.0, nasty), number(0.0, 90.0, nasty), number(0.0, 400.0, nasty))
        .prop_map(|(rail_length_m, angle_deg, azimuth_deg)| Launch {
            rail_length_m,
            angle_deg,
            azimuth_deg,
        });
    prop_oneof![2 => Just(Launch::default()), 1 => tilted]
}

/// Mostly still air, sometimes a constant wind or a power law.
pub fn wind(nasty: &'static [f64]) -> impl Strategy<Value = Wind> {
    let law = (number(0.0, 50.0, nasty), number(0.0, 1.0, nasty)).prop_map(
        |(reference_height_m, exponent)| WindProfile::PowerLaw { reference_height_m, exponent },
    );
    let profile = prop_oneof![Just(WindProfile::Constant), law];
    let windy = (number(0.0, 30.0, nasty), number(0.0, 400.0, nasty), profile)
        .prop_map(|(speed_m_s, from_deg, profile)| Wind { speed_m_s, from_deg, profile });
    prop_oneof![2 => Just(Wind::default()), 1 => windy]
}

pub fn scenario(nasty: &'static [f64]) -> impl Strategy<Value = Scenario> {
    let version = prop_oneof![30 => Just(1u32), 1 => any::<u32>()];
    // Mostly 1 to 3 stages (valid), sometimes none or 4 (too many).
    let stages = prop_oneof![
        1 => prop::collection::vec(stage(nasty), 0..=0),
        12 => prop::collection::vec(stage(nasty), 1..=3),
        1 => prop::collection::vec(stage(nasty), 4..=4),
    ];
    let atmosphere = prop::sample::select(AtmosphereModel::ALL.to_vec());
    let gravity = prop::sample::select(GravityModel::ALL.to_vec());
    let models = (drag(nasty), atmosphere, gravity, parachute(nasty), integrator(nasty));
    let field = (launch(nasty), wind(nasty));
    (version, stages, number(0.0, 1.0, nasty), models, field).prop_map(
        |(version, stages, area_m2, models, (launch, wind))| {
            let (drag, atmosphere, gravity, parachute, integrator) = models;
            Scenario {
                version,
                description: String::new(),
                name: String::new(),
                stages,
                area_m2,
                drag,
                atmosphere,
                gravity,
                parachute,
                launch,
                wind,
                integrator,
                pinned: Vec::new(),
                units: Default::default(),
                rocket: None,
                dispersion: None,
            }
        },
    )
}

/// Plausible members only: every one valid, upper stages with a delay (see models.rs,
/// `event_staging_with_no_delay_dopri5`, for the Dormand–Prince bug with none).
pub fn valid_scenario() -> impl Strategy<Value = Scenario> {
    let constant = (1.0f64..5e4, 0.1f64..500.0, 0.1f64..50.0).prop_map(
        |(thrust_n, fuel_mass_kg, burn_rate_kg_s)| MotorSpec::Constant {
            thrust_n,
            fuel_mass_kg,
            burn_rate_kg_s,
        },
    );
    let builtin = prop::sample::select(vec!["B6-0", "C6", "F50T", "H242T", "M1670-BS"])
        .prop_map(|name| MotorSpec::Builtin { name: name.into() });
    let motor = prop_oneof![constant, builtin];
    let stage = (0.01f64..500.0, motor, 0.01f64..5.0).prop_map(|(dry_mass_kg, motor, delay_s)| {
        Stage { dry_mass_kg, motor, ignition_delay_s: delay_s }
    });
    let stages = prop::collection::vec(stage, 1..=3).prop_map(|mut stages| {
        stages[0].ignition_delay_s = 0.0;
        stages
    });
    let deploy = prop_oneof![
        (0.0f64..5.0).prop_map(|delay_s| Deployment::Apogee { delay_s }),
        (1.0f64..2000.0).prop_map(|altitude_m| Deployment::Altitude { altitude_m }),
    ];
    let chute = prop::option::of(
        (0.1f64..2.0, 0.1f64..3.0, deploy).prop_map(|(cd, diameter_m, deploy)| Parachute {
            cd,
            diameter_m,
            deploy,
        }),
    );
    let method = prop::sample::select(Integrator::ALL.to_vec());
    let integrator = (method, (-2.0f64..0.0).prop_map(|e| 10f64.powf(e)), -10.0f64..-6.0).prop_map(
        |(method, dt_s, e)| IntegratorSettings {
            method,
            dt_s,
            rtol: 10f64.powf(e),
            atol: 10f64.powf(e),
        },
    );
    let air = prop::sample::select(AtmosphereModel::ALL.to_vec());
    let gravity = prop::sample::select(GravityModel::ALL.to_vec());
    let field = (valid_launch(), valid_wind());
    (stages, 0.0f64..0.5, 0.0f64..1.0, air, gravity, chute, integrator, field).prop_map(
        |(stages, area_m2, cd, atmosphere, gravity, parachute, integrator, (launch, wind))| {
            Scenario {
                stages,
                area_m2,
                drag: DragModel::Constant { cd },
                atmosphere,
                gravity,
                parachute,
                launch,
                wind,
                integrator,
                ..Scenario::default()
            }
        },
    )
}

/// A rail of any accepted length, tilt and bearing, a third of the time vertical.
fn valid_launch() -> impl Strategy<Value = Launch> {
    let tilted = (0.0f64..10.0, 0.0f64..85.0, 0.0f64..360.0).prop_map(
        |(rail_length_m, angle_deg, azimuth_deg)| Launch { rail_length_m, angle_deg, azimuth_deg },
    );
    prop_oneof![1 => (0.0f64..10.0).prop_map(|rail_length_m| Launch { rail_length_m, ..Launch::default() }), 2 => tilted]
}

/// Any accepted wind, a third of the time none.
fn valid_wind() -> impl Strategy<Value = Wind> {
    let law = (1.0f64..100.0, 0.0f64..1.0).prop_map(|(reference_height_m, exponent)| {
        WindProfile::PowerLaw { reference_height_m, exponent }
    });
    let profile = prop_oneof![Just(WindProfile::Constant), law];
    let windy = (0.0f64..30.0, 0.0f64..360.0, profile)
        .prop_map(|(speed_m_s, from_deg, profile)| Wind { speed_m_s, from_deg, profile });
    prop_oneof![1 => Just(Wind::default()), 2 => windy]
}
