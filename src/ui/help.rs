//! A one-line explanation of a term on demand: a small button that shows or hides it,
//! reachable by keyboard and announced to screen readers (`aria-expanded`, `aria-controls`).

use leptos::prelude::*;

/// The terms the page explains, each in one sentence a student can follow.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Term {
    /// The drag coefficient.
    Cd,
    /// The Mach number.
    Mach,
    /// Dynamic pressure.
    DynamicPressure,
    /// The integration methods: Euler, Runge–Kutta 4, Dormand–Prince.
    Integrator,
    /// RASP `.eng` thrust-curve files.
    Eng,
    /// Newton-seconds, total impulse.
    NewtonSeconds,
}

impl Term {
    fn id(self) -> &'static str {
        match self {
            Term::Cd => "cd",
            Term::Mach => "mach",
            Term::DynamicPressure => "dynamic-pressure",
            Term::Integrator => "integrator",
            Term::Eng => "eng",
            Term::NewtonSeconds => "newton-seconds",
        }
    }

    fn name(self) -> &'static str {
        match self {
            Term::Cd => "the drag coefficient (Cd)",
            Term::Mach => "the Mach number",
            Term::DynamicPressure => "dynamic pressure",
            Term::Integrator => "the integrator",
            Term::Eng => "a RASP .eng file",
            Term::NewtonSeconds => "N·s",
        }
    }

    fn explanation(self) -> &'static str {
        match self {
            Term::Cd => "Drag coefficient (Cd): how strongly the rocket's shape resists the air, for its size; about 0.3 to 0.75 for model rockets. Drag = ½ × air density × speed² × Cd × area.",
            Term::Mach => "Mach number: the rocket's speed divided by the speed of sound in the air around it (about 340 m/s near the ground); above 1 it flies faster than sound.",
            Term::DynamicPressure => "Dynamic pressure: ½ × air density × speed², the push of the oncoming air on each square metre; where it is largest (Max Q) the rocket is loaded most.",
            Term::Integrator => "Integrator: how the flight is stepped forward in time. Euler, the original student program's, uses each step's starting speed and acceleration all through it: simplest, least accurate. Runge–Kutta 4 averages four looks within each step: far more accurate at the same step. Dormand–Prince chooses its own steps to keep its error below the tolerances; the time step then only sets how often a point is plotted.",
            Term::Eng => "RASP .eng: the plain-text file of a motor's thrust curve (pairs of time and thrust) that thrustcurve.org, OpenRocket and RockSim use.",
            Term::NewtonSeconds => "N·s (newton-seconds): total impulse, the thrust added up over the burn; motor classes go by it (a C motor has 5 to 10 N·s).",
        }
    }
}

/// A "?" button after a term, and the term's explanation under it while open.
#[component]
pub fn Help(
    /// The term explained.
    term: Term,
) -> impl IntoView {
    let open = RwSignal::new(false);
    // The term can be explained in several places (a motor picker per stage): each
    // explanation gets an id of its own for aria-controls.
    static INSTANCES: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = INSTANCES.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let test_id = format!("help-{}", term.id());
    let id = format!("{test_id}-{n}");
    view! {
        <button
            type="button"
            class="help"
            data-testid=test_id
            aria-expanded=move || if open.get() { "true" } else { "false" }
            aria-controls=id.clone()
            aria-label=format!("What is {}?", term.name())
            on:click=move |_| open.update(|o| *o = !*o)
        >
            "?"
        </button>
        <span class="help-text" id=id data-testid="help-text" role="note" hidden=move || !open.get()>
            {term.explanation()}
        </span>
    }
}

/// "About this model": what the original student report did, and what this simulator changes.
#[component]
pub fn AboutModel() -> impl IntoView {
    view! {
        <details class="about" data-testid="about">
            <summary>"About this model"</summary>
            <p>
                "This simulator grew out of a student report that modelled a rocket flying straight up: thrust while the fuel lasts, air drag growing with the square of the speed, and weight, stepped forward in time with Euler's method and stopped at the ground. Its example is the starting rocket here: 1 000 kg with 500 kg of fuel, 20 kN of thrust for 100 s, Cd 0.2 on 0.5 m²."
            </p>
            <p>"What this simulator fixes in the report's program:"</p>
            <ul>
                <li>"Its drag always pulled down, also while the rocket fell, so it hit the ground at about 31 km/s; here drag always opposes the motion, and the fall ends near the terminal speed of about 283 m/s."</li>
                <li>"A rocket whose thrust was less than its weight fell through the launch pad; here it waits on the pad until the thrust exceeds its weight."</li>
                <li>"Its last burn step used more fuel than was left; here the burn ends exactly when the fuel is gone."</li>
                <li>"Its last point lay below the ground and its clock ran one step behind; here the landing is found at altitude 0 and every point has its own time."</li>
            </ul>
            <p>"Beyond the report: more accurate methods (Runge–Kutta 4, Dormand–Prince), real motors' thrust curves, the standard atmosphere, gravity that weakens with height, stages and a parachute, in the folded Advanced models."</p>
        </details>
    }
}
