#!/usr/bin/env python3
"""The original report's algorithm, unchanged in its physics (including its defects), with the
inputs given as arguments instead of input() prompts and without plotting, so that it can be
timed beside the Rust core on the same machine.

    python3 scripts/report_algorithm.py --bench        # times dt = 0.1, 0.01, 0.001
    python3 scripts/report_algorithm.py --samples 0.01 # every sample of the example, as
                                                       # t,altitude,velocity,acceleration (repr)
"""
import os
import sys
import time


def report_simulation(Initial_mass, Fuel_mass, Thrust, Burn_rate, cd, Cross_section_Area, dt):
    """The loop of the report's pythonproject.py, verbatim but for the function wrapper."""
    Gravitational_acceleration = 9.81
    Air_density = 1.225
    Initial_time = 0
    Altitude = 0
    velocity = 0
    mass = Initial_mass
    time_data = []
    altitude_data = []
    velocity_data = []
    acceleration_data = []
    while Altitude >= 0:
        weight = mass * Gravitational_acceleration
        drag = 0.5 * Air_density * velocity ** 2 * cd * Cross_section_Area
        if Fuel_mass > 0:
            net_force = Thrust - drag - weight
            Fuel_mass -= Burn_rate * dt
            mass -= Burn_rate * dt
        else:
            net_force = -drag - weight
        acceleration = net_force / mass
        velocity += acceleration * dt
        Altitude += velocity * dt
        time_data.append(Initial_time)
        altitude_data.append(Altitude)
        velocity_data.append(velocity)
        acceleration_data.append(acceleration)
        Initial_time += dt
        if Altitude < 0:
            break
    return time_data, altitude_data, velocity_data, acceleration_data


EXAMPLE = dict(Initial_mass=1000, Fuel_mass=500, Thrust=20000, Burn_rate=5, cd=0.2,
               Cross_section_Area=0.5)


def bench():
    print("| dt (s) | samples | median per simulation | runs | apogee (m) | impact speed (m/s) |")
    print("|---|---|---|---|---|---|")
    for dt in (0.1, 0.01, 0.001):
        times = []
        started = time.perf_counter()
        while time.perf_counter() - started < 3.0 or len(times) < 3:
            t0 = time.perf_counter()
            t, h, v, a = report_simulation(dt=dt, **EXAMPLE)
            times.append(time.perf_counter() - t0)
        times.sort()
        median = times[len(times) // 2]
        print(f"| {dt} | {len(t)} | {median * 1e3:.1f} ms | {len(times)} | {max(h):.0f} | {abs(v[-1]):.0f} |")
        note(f"python_ms_{dt}", median * 1e3)


def note(key, value):
    """Appends `key=value` to the file named by BENCH_SUMMARY, if any (scripts/bench's table)."""
    path = os.environ.get("BENCH_SUMMARY")
    if path:
        with open(path, "a") as summary:
            summary.write(f"{key}={value}\n")


def samples(dt):
    """Every sample of the example at `dt`, each number in repr (shortest exact) form."""
    for row in zip(*report_simulation(dt=dt, **EXAMPLE)):
        print(",".join(repr(float(x)) for x in row))


if __name__ == "__main__":
    if "--bench" in sys.argv:
        bench()
    elif "--samples" in sys.argv:
        samples(float(sys.argv[sys.argv.index("--samples") + 1]))
    else:
        t, h, v, a = report_simulation(dt=0.1, **EXAMPLE)
        print(f"apogee {max(h):.1f} m, impact speed {abs(v[-1]):.1f} m/s after {t[-1]:.1f} s")
