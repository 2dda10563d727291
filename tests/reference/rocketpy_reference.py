#!/usr/bin/env python3
"""RocketPy 6-DOF reference flights for validating another flight simulator.

Run:  python3 -m venv venv && venv/bin/pip install rocketpy==1.13.0 &&
      RESULTS_JSON=rocketpy_results.json venv/bin/python tests/reference/rocketpy_reference.py
(kept results: rocketpy_results.json, RocketPy 1.13.0, numpy 2.4.6, scipy 1.17.1;
src/sim/tests/sim_turning.rs compares the core's flights with them.)
Writes results.json and flight_{still,wind10,wind5}.csv next to this file and
prints the same JSON to stdout (RocketPy warnings go to stderr).

Conventions (RocketPy 1.x, checked in the installed source):
* Rocket axis coordinates: coordinate_system_orientation="nose_to_tail",
  origin at the nose tip, so every position below is "metres aft of the nose
  tip".
* Flight frame: x = East, y = North, z = up (altitude above sea level; the pad
  is at elevation 0, so z is also height above the pad).
  NOTE: RocketPy's state x, y, z, vx, vy, vz are those of the rocket's centre
  of DRY mass (CDM, rocket + empty motor, here 1.30 m from the nose), not of
  the instantaneous CG.  The CSVs contain exactly RocketPy's state.
* Environment wind_u = wind velocity component towards EAST, wind_v = towards
  NORTH (RocketPy docstring: "wind speed heading East").  So wind FROM the
  west at 10 m/s is wind_u=+10, wind_v=0.
* Heading 0 = rocket pointed north (irrelevant at 90 deg inclination).
"""
import importlib.metadata
import json
import math
import os
import sys
import warnings

import numpy as np
import scipy
import rocketpy
from rocketpy import Environment, Flight, GenericMotor, Rocket

HERE = os.path.dirname(os.path.abspath(__file__))
ENG = os.path.join(HERE, "..", "..", "src", "sim", "motor", "data", "Cesaroni_M1670.eng")

# --------------------------------------------------------------------------
# Targets given in the brief
# --------------------------------------------------------------------------
M_ROCKET = 14.426          # rocket without motor, kg
M_MOTOR = 5.231            # loaded motor (eng header), kg
M_PROP = 3.101             # propellant (eng header), kg
M_MOTOR_DRY = M_MOTOR - M_PROP          # 2.130 kg empty motor case
M0 = M_ROCKET + M_MOTOR                 # 19.657 kg liftoff
MB = M_ROCKET + M_MOTOR_DRY             # 16.556 kg burnout
CG0, CGB = 1.475, 1.30                  # CG from nose tip, liftoff / burnout
I0_TARGET, IB_TARGET = 11.22, 8.35      # transverse I about CG, kg m^2

RADIUS = 0.0635
LENGTH = 2.5
MOTOR_LEN = 0.757
MOTOR_RADIUS = 0.075 / 2

# --------------------------------------------------------------------------
# Mass-property design
# --------------------------------------------------------------------------
# Motor: GenericMotor, coordinate_system_orientation
# "nozzle_to_combustion_chamber" (motor axis points forward), motor origin =
# nozzle exit, placed at the rocket tail (2.5 m from nose).  A motor-local
# coordinate s therefore sits at 2.5 - s from the nose.
MOTOR_POS = LENGTH
# Motor dry CG: middle of the 757 mm case -> 2.5 - 0.3785 = 2.1215 m from nose.
MOTOR_DRY_CG_LOCAL = MOTOR_LEN / 2
x_motor_dry = MOTOR_POS - MOTOR_DRY_CG_LOCAL
# Empty case inertia: thin tube, m (r^2/2 + L^2/12) transverse, m r^2 axial.
MOTOR_DRY_I11 = M_MOTOR_DRY * (MOTOR_RADIUS**2 / 2 + MOTOR_LEN**2 / 12)
MOTOR_DRY_I33 = M_MOTOR_DRY * MOTOR_RADIUS**2

# Rocket-without-motor CG chosen so the burnout CG (rocket + empty motor) is
# exactly 1.30 m:  M_R x_R + m_md x_md = MB * CGB
X_ROCKET = (MB * CGB - M_MOTOR_DRY * x_motor_dry) / M_ROCKET

# Propellant CG: GenericMotor keeps the propellant CG FIXED at chamber_position
# (it only loses mass; no grain regression model).  Choose it so the liftoff CG
# is exactly 1.475 m:  MB*CGB + m_p x_p = M0*CG0.
X_PROP = (M0 * CG0 - MB * CGB) / M_PROP        # ~2.409 m from nose
CHAMBER_POS_LOCAL = MOTOR_POS - X_PROP          # ~0.091 m forward of nozzle
# GenericMotor models the propellant as a solid cylinder of radius
# chamber_radius and height chamber_height centred at chamber_position; its
# own transverse inertia m(3r^2+h^2)/12 only adds to the liftoff inertia, so
# it is kept small: h = 0.18 m is the longest cylinder centred at 2.409 m that
# still ends at the tail.  (The physical grain is longer; see the report.)
CHAMBER_RADIUS = MOTOR_RADIUS
CHAMBER_HEIGHT = 2 * (LENGTH - X_PROP)
I_PROP_OWN0 = M_PROP * (3 * CHAMBER_RADIUS**2 + CHAMBER_HEIGHT**2) / 12

# Inertia consistency: with the masses and both CGs fixed, the propellant's
# parallel-axis contribution fixes I_cg(0) - I_cg(burnout):
#   dI = I_own + m_p (x_p - CG0)^2 + MB (CGB - CG0)^2   (exact, rigid bodies)
DELTA_I = I_PROP_OWN0 + M_PROP * (X_PROP - CG0) ** 2 + MB * (CGB - CG0) ** 2
# NB: last term: I_cg0 = I_b + MB (CGB-CG0)^2 + I_own + m_p (x_p-CG0)^2.
# DELTA_I ~ 3.22 kg m^2 > 11.22 - 8.35 = 2.87, so both inertia targets cannot
# be met together.  MATCH selects which one is met exactly:
#   "liftoff"  (default): I_cg(0) = 11.22, burnout comes out lower;
#   "burnout": I_cg(burnout) = 8.35, liftoff comes out higher.
MATCH = os.environ.get("MATCH_INERTIA", "liftoff")
I_DRY_ABOUT_CDM = (I0_TARGET - DELTA_I) if MATCH == "liftoff" else IB_TARGET
# Rocket-without-motor inertia about its own CG so that the dry (rocket +
# empty motor) inertia about the CDM (= 1.30 m) equals I_DRY_ABOUT_CDM.
I_ROCKET_11 = (I_DRY_ABOUT_CDM
               - M_ROCKET * (X_ROCKET - CGB) ** 2
               - MOTOR_DRY_I11 - M_MOTOR_DRY * (x_motor_dry - CGB) ** 2)
# Roll inertia not specified: thin shell of radius 0.0635 m (no effect here:
# no cant, symmetric rocket, roll rate stays ~0).
I_ROCKET_33 = M_ROCKET * RADIUS**2

CD = 0.5  # constant drag coefficient (float -> RocketPy constant Function)


def build_rocket():
    motor = GenericMotor(
        thrust_source=ENG,           # RocketPy prepends (0 s, 0 N); linear interp
        burn_time=None,              # -> taken from curve: 0 .. 3.9 s
        chamber_radius=CHAMBER_RADIUS,
        chamber_height=CHAMBER_HEIGHT,
        chamber_position=CHAMBER_POS_LOCAL,
        propellant_initial_mass=M_PROP,
        nozzle_radius=MOTOR_RADIUS / 2,  # only used for jet-damping gyration term
        dry_mass=M_MOTOR_DRY,
        center_of_dry_mass_position=MOTOR_DRY_CG_LOCAL,
        dry_inertia=(MOTOR_DRY_I11, MOTOR_DRY_I11, MOTOR_DRY_I33),
        nozzle_position=0,
        interpolation_method="linear",
        coordinate_system_orientation="nozzle_to_combustion_chamber",
        reference_pressure=None,     # no pressure-thrust correction
    )
    rocket = Rocket(
        radius=RADIUS,
        mass=M_ROCKET,
        inertia=(I_ROCKET_11, I_ROCKET_11, I_ROCKET_33),
        power_off_drag=CD,
        power_on_drag=CD,
        center_of_mass_without_motor=X_ROCKET,
        coordinate_system_orientation="nose_to_tail",
    )
    rocket.add_motor(motor, position=MOTOR_POS)
    rocket.add_nose(length=0.6, kind="von karman", position=0.0)
    # position = root-chord leading edge (point of root chord nearest nose)
    rocket.add_trapezoidal_fins(
        n=4, root_chord=0.30, tip_chord=0.15, span=0.15, position=2.2,
        cant_angle=0.0, sweep_length=0.15, airfoil=None,
    )
    if os.environ.get("FREEZE_MACH", "0") == "1":
        # Optional sensitivity variant: RocketPy's Barrowman fin CNalpha varies
        # with Mach (compressibility factor in the Diederich planform term);
        # freeze every surface's lift slope at its Mach-0 value.
        from rocketpy import Function
        for surf, _ in rocket.aerodynamic_surfaces:
            def make_cl(c0):
                return lambda a, m: a * c0
            surf.cl = Function(make_cl(float(surf.clalpha(0))),
                               ["Alpha (rad)", "Mach"], "Cl")
    # No rail buttons: RocketPy then takes the rail exit when the CDM has
    # travelled rail_length (= 1.0 m) along the rail (effective_1rl =
    # rail_length).  No tail cone, no parachute.
    return rocket, motor


def build_env(wind_u=0.0, wind_v=0.0):
    # Constant gravity 9.80665 m/s^2 (Environment(gravity=float)).
    env = Environment(gravity=9.80665, latitude=0.0, longitude=0.0, elevation=0.0)
    # custom_atmosphere with pressure/temperature None -> ISA (ISO 2533)
    # pressure & temperature; constant wind at all heights.
    env.set_atmospheric_model(type="custom_atmosphere", pressure=None,
                              temperature=None, wind_u=wind_u, wind_v=wind_v)
    # RocketPy adds Coriolis acceleration -2 w_E x v (w_E from latitude).
    # Disabled here (flat, non-rotating Earth) for comparison with a simple
    # simulator; set CORIOLIS=1 to keep RocketPy's default at latitude 0.
    if os.environ.get("CORIOLIS", "0") != "1":
        env.earth_rotation_vector = [0.0, 0.0, 0.0]
    return env


def mass_properties(rocket, motor):
    tb = motor.burn_out_time
    out = {}
    for label, t in (("liftoff_t0", 0.0), ("burnout", tb)):
        m = float(rocket.total_mass(t))
        cg = float(rocket.center_of_mass(t))          # metres from nose tip
        cdm = float(rocket.center_of_dry_mass_position)
        i_cdm = float(rocket.I_11(t))                  # RocketPy: about the CDM
        i_cg = i_cdm - m * (cg - cdm) ** 2             # parallel axis -> about CG
        out[label] = {
            "t_s": t, "mass_kg": m, "cg_from_nose_m": cg,
            "I11_about_cdm_kgm2 (rocket.I_11)": i_cdm,
            "I11_about_cg_kgm2": i_cg,
            "I33_kgm2": float(rocket.I_33(t)),
            "static_margin_cal": float(rocket.static_margin(t)),
        }
    surf = {}
    for s, pos in rocket.aerodynamic_surfaces:
        surf[s.name] = {
            "clalpha_mach0_per_rad": float(s.clalpha(0)),
            "clalpha_mach0.8_per_rad": float(s.clalpha(0.8)),
            "cp_from_nose_m": float(pos.z + s.cpz),  # nose_to_tail: z + cpz
        }
    out["aero"] = {
        "cp_from_nose_mach0_m": float(rocket.cp_position(0)),
        "cp_from_nose_mach0.8_m": float(rocket.cp_position(0.8)),
        "total_CNalpha_mach0_per_rad": float(rocket.total_lift_coeff_der(0)),
        "total_CNalpha_mach0.8_per_rad": float(rocket.total_lift_coeff_der(0.8)),
        "surfaces": surf,
    }
    out["inputs"] = {
        "rocket_without_motor_cg_m": X_ROCKET,
        "rocket_without_motor_I11_about_own_cg": I_ROCKET_11,
        "rocket_without_motor_I33": I_ROCKET_33,
        "motor_nozzle_at_m": MOTOR_POS,
        "motor_dry_cg_from_nose_m": x_motor_dry,
        "motor_dry_I11": MOTOR_DRY_I11,
        "propellant_cg_from_nose_m (fixed)": X_PROP,
        "chamber_height_m": CHAMBER_HEIGHT, "chamber_radius_m": CHAMBER_RADIUS,
        "propellant_own_I11_t0": I_PROP_OWN0,
        "rigid_body_I0_minus_Ib": DELTA_I,
        "inertia_matched": MATCH,
        "burn_out_time_s": float(motor.burn_out_time),
        "total_impulse_Ns": float(motor.total_impulse),
    }
    return out


def fly(rocket, env, **kw):
    return Flight(rocket=rocket, environment=env, rail_length=1.0,
                  inclination=90.0, heading=0.0, terminate_on_apogee=False,
                  max_time=600, **kw)


def aoa_linear(fl):
    """RocketPy's fl.angle_of_attack is a *spline* through the solver nodes;
    it overshoots badly where the AoA jumps (e.g. 0 -> 180 deg at the apogee
    of the still-air flight, giving >180 deg).  Use linear interpolation of
    RocketPy's own node values instead (identical at the nodes)."""
    src = fl.angle_of_attack.get_source()
    return lambda t: np.interp(t, src[:, 0], src[:, 1]), src


def aoa_robust(fl):
    """AoA recomputed from RocketPy's solution nodes with the quaternion
    re-normalised and atan2(|a x u|, a.u) instead of arccos.  RocketPy's
    angle_of_attack uses the un-normalised attitude vector and clips the cosine
    to 1, so with the default atol (1e-6 on quaternions, norm drift ~6e-6) any
    AoA below ~0.2 deg is reported as exactly 0.  Linear between nodes."""
    S = fl.solution_array
    t, z, v, e = S[:, 0], S[:, 3], S[:, 4:7], S[:, 7:11]
    e = e / np.linalg.norm(e, axis=1)[:, None]
    e0, e1, e2, e3 = e.T
    a = np.column_stack([2 * (e1 * e3 + e0 * e2), 2 * (e2 * e3 - e0 * e1),
                         1 - 2 * (e1**2 + e2**2)])           # body axis, inertial
    w = np.column_stack([[fl.env.wind_velocity_x(h) for h in z],
                         [fl.env.wind_velocity_y(h) for h in z], np.zeros_like(z)])
    u = v - w                                                 # air-relative velocity
    ang = np.degrees(np.arctan2(np.linalg.norm(np.cross(a, u), axis=1),
                                np.einsum("ij,ij->i", a, u)))
    ang[np.linalg.norm(u, axis=1) < 1e-6] = 0.0
    return (lambda tq: np.interp(tq, t, ang)), np.column_stack([t, ang])


def summarize(fl):
    t_rail = float(fl.out_of_rail_time)
    t_end = float(fl.t_final)
    t_apo = float(fl.apogee_time)
    ax, ay = float(fl.apogee_x), float(fl.apogee_y)
    aoa_f, nodes = aoa_linear(fl)
    # Max AoA over RocketPy solver nodes (= max of the linear interpolant)
    def node_max(mask):
        j = int(np.flatnonzero(mask)[np.argmax(nodes[mask, 1])])
        return float(nodes[j, 1]), float(nodes[j, 0])
    tn = nodes[:, 0]
    aoa_all = node_max(tn >= 0)
    aoa_asc = node_max((tn >= t_rail - 1e-9) & (tn <= t_apo))
    aoa_post = node_max(tn >= t_rail - 1e-9)
    # Speed: RocketPy's max_speed is over solver nodes; also 1 ms resampling
    # of its interpolant, restricted to the ascent (before apogee).
    td = np.arange(0.0, t_apo, 0.001)
    spd = np.array([fl.speed(t) for t in td])
    i_ms = int(np.argmax(spd))
    rob_f, rob = aoa_robust(fl)
    trb = rob[:, 0]
    mask = (trb >= t_rail - 1e-9) & (trb <= t_apo)
    jr = int(np.flatnonzero(mask)[np.argmax(rob[mask, 1])])
    return {
        "rail_exit_time_s": t_rail,
        "rail_exit_speed_mps (out_of_rail_velocity)": float(fl.out_of_rail_velocity),
        "apogee_m_above_pad": float(fl.apogee) - float(fl.env.elevation),
        "apogee_time_s": t_apo,
        "apogee_x_east_m": ax, "apogee_y_north_m": ay,
        "apogee_horizontal_distance_m": math.hypot(ax, ay),
        "apogee_bearing_deg_from_north_cw": (math.degrees(math.atan2(ax, ay)) % 360
                                             if math.hypot(ax, ay) > 1e-6 else None),
        "landing_x_east_m": float(fl.x_impact),
        "landing_y_north_m": float(fl.y_impact),
        "flight_time_s": t_end,
        "impact_speed_mps": abs(float(fl.impact_velocity)),
        "max_speed_mps (RocketPy fl.max_speed, whole flight)": float(fl.max_speed),
        "max_speed_time_s (RocketPy, whole flight)": float(fl.max_speed_time),
        "max_speed_ascent_mps (1 ms resampled)": float(spd[i_ms]),
        "max_speed_ascent_time_s": float(td[i_ms]),
        "max_aoa_deg_whole_flight_incl_rail": aoa_all[0],
        "max_aoa_time_s_whole_flight_incl_rail": aoa_all[1],
        "max_aoa_deg_rail_exit_to_apogee": aoa_asc[0],
        "max_aoa_time_s_rail_exit_to_apogee": aoa_asc[1],
        "max_aoa_deg_after_rail_exit_incl_descent": aoa_post[0],
        "max_aoa_time_s_after_rail_exit_incl_descent": aoa_post[1],
        "aoa_deg_at (linear on nodes)": {str(t): float(aoa_f(t)) for t in (0.5, 1.0, 2.0, 4.0)},
        "aoa_deg_at (RocketPy spline)": {str(t): float(fl.angle_of_attack(t)) for t in (0.5, 1.0, 2.0, 4.0)},
        "aoa_deg_at (robust recomputed)": {str(t): float(rob_f(t)) for t in (0.5, 1.0, 2.0, 4.0)},
        "max_aoa_deg_rail_exit_to_apogee (robust)": float(rob[jr, 1]),
        "max_aoa_time_s_rail_exit_to_apogee (robust)": float(rob[jr, 0]),
        "aoa_at_rail_exit_deg": float(aoa_f(t_rail)),
        "n_solver_steps": int(len(fl.time)),
    }


def write_csv(fl, path):
    t = np.arange(0.0, float(fl.t_final) + 1e-9, 0.05)
    # x..vz: RocketPy's Functions (spline through solver nodes);
    # AoA: linear through RocketPy's node values (see aoa_linear).
    # aoa_robust_deg: see aoa_robust (use it where AoA < ~0.2 deg).
    aoa_f, _ = aoa_linear(fl)
    rob_f, _ = aoa_robust(fl)
    cols = [t] + [np.array([f(ti) for ti in t]) for f in
                  (fl.x, fl.y, fl.z, fl.vx, fl.vy, fl.vz)] + [aoa_f(t), rob_f(t)]
    cols[3] = cols[3] - float(fl.env.elevation)
    hdr = "t_s,x_east_m,y_north_m,z_alt_above_pad_m,vx_mps,vy_mps,vz_mps,aoa_deg,aoa_robust_deg"
    np.savetxt(path, np.column_stack(cols), delimiter=",", header=hdr,
               comments="", fmt="%.6f")


def main():
    warnings.simplefilter("ignore")
    rocket, motor = build_rocket()
    res = {
        "versions": {"rocketpy": importlib.metadata.version("rocketpy"), "numpy": np.__version__,
                     "scipy": scipy.__version__, "python": sys.version.split()[0]},
        "settings": {"coriolis": os.environ.get("CORIOLIS", "0") == "1",
                     "ode_solver": "LSODA (default)",
                     "default_rtol": 1e-6,
                     "default_atol": "6*[1e-3] + 4*[1e-6] + 3*[1e-3]"},
        "mass_properties": mass_properties(rocket, motor),
        "cases": {},
    }
    cases = {"still": 0.0, "wind10": 10.0, "wind5": 5.0}
    for name, wu in cases.items():
        fl = fly(rocket, build_env(wind_u=wu))
        res["cases"][name] = summarize(fl)
        if os.environ.get("NO_CSV", "0") != "1":
            write_csv(fl, os.path.join(HERE, f"flight_{name}.csv"))
    # Still air, perfectly vertical: nothing ever tilts the rocket, so it falls
    # back TAIL-FIRST (AoA = 180 deg).  RocketPy applies the Cd force along
    # the body -z axis (towards the tail) whatever the flow direction, so in a
    # tail-first fall "drag" pushes the rocket DOWN: the still-air descent
    # (flight time, impact speed) is a RocketPy modelling artefact.  A 0.01 m/s
    # east wind is enough to make it turn over at apogee and fall nose-first.
    fl = fly(rocket, build_env(wind_u=0.01))
    res["cases"]["still_perturbed_wind0.01"] = summarize(fl)
    # Convergence check of case (b): tight tolerances (and a 10 ms step cap)
    tight = dict(rtol=1e-8, atol=6 * [1e-6] + 4 * [1e-9] + 3 * [1e-6])
    fl = fly(rocket, build_env(wind_u=10.0), **tight)
    res["cases"]["wind10_rtol1e-8"] = summarize(fl)
    fl = fly(rocket, build_env(wind_u=10.0), max_time_step=0.01, **tight)
    res["cases"]["wind10_rtol1e-8_dtmax0.01"] = summarize(fl)
    if os.environ.get("NO_CSV", "0") != "1":
        write_csv(fl, os.path.join(HERE, "flight_wind10_tight.csv"))
    res["settings"]["tight"] = "rtol=1e-8, atol=6*[1e-6]+4*[1e-9]+3*[1e-6]"

    out = os.environ.get("RESULTS_JSON", os.path.join(HERE, "results.json"))
    txt = json.dumps(res, indent=2)
    with open(out, "w") as f:
        f.write(txt + "\n")
    print(txt)


if __name__ == "__main__":
    main()
