//! Moving-load oracle: a 120 N upward force moving at 300 km/h along the single oracle wire
//! (L = 60 m, 240 elements, 20 kN, pinned ends, no gravity), Newmark average acceleration,
//! dt = 0.5 ms. Reference: Exudyn ANCF cable with the same inputs (tests/reference/oracles.toml,
//! with its source; a 200-mode analytical solution lies within ~1 % of it).
//!
//! Also checks that [`Stepper::step`] does not allocate (a counting global allocator,
//! per thread) once the run is going.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use catenary::assembly::{Assembly, LoadCase};
use catenary::dynamics::{DynamicState, DynamicsParams, MovingLoad, Stepper, StructureSystem};
use catenary::line::builtin_line;
use catenary::mesh::mesh_line;
use nalgebra::Vector3;

struct CountingAllocator;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
}

// SAFETY: forwards to the system allocator; the counter is a const-initialised
// thread-local Cell without destructor, so touching it never allocates or reenters.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn allocations() -> usize {
    ALLOCATIONS.with(|c| c.get())
}

#[test]
fn moving_load_on_the_oracle_wire_matches_the_reference_within_2_percent() {
    let line = builtin_line("single-wire").unwrap();
    let assembly = Assembly::try_new(mesh_line(&line).unwrap()).unwrap();
    let configuration = assembly.mesh.reference.clone();
    let no_gravity = LoadCase {
        gravity_factor: 0.0,
    };
    let mut system = StructureSystem::try_new(&assembly, no_gravity, &configuration).unwrap();
    // Records, load and tolerance: tests/reference/oracles.toml (Exudyn ANCF).
    let oracle = &contactline_reference::oracles().oracle_wire.moving_load;
    let speed = oracle.speed_kmh / 3.6;
    system.set_moving_loads(&[MovingLoad {
        x0: 0.0,
        speed,
        force: Vector3::new(0.0, 0.0, oracle.force),
    }]);
    let params = DynamicsParams::default(); // Newmark average acceleration, 0.5 ms
    let mut state = DynamicState::at_rest(0.0, system.unknowns_of(&configuration));
    let mut stepper = Stepper::try_new(&mut system, params, &mut state).unwrap();
    let z0 = line_height(&mut system, &state, 30.0);

    let steps_per_record = (6.0 / speed / params.dt).round() as usize; // 144
    let mut worst: f64 = 0.0;
    let mut allocating_steps = 0;
    let mut iterations = 0;
    let mut factorizations = 0;
    for (k, &[x_ref, under_ref, mid_ref]) in oracle.records.iter().enumerate() {
        for _ in 0..steps_per_record {
            let before = allocations();
            let report = stepper.step(&mut system, &mut state).unwrap();
            if allocations() != before {
                allocating_steps += 1;
            }
            iterations += report.iterations;
            factorizations += report.factorizations;
        }
        let x = speed * state.t;
        assert!((x - x_ref).abs() < 1e-9, "record {k} at x = {x}");
        let under = (line_height(&mut system, &state, x) - z0) * 1e3;
        let mid = (line_height(&mut system, &state, 30.0) - z0) * 1e3;
        // 2 % of the reference, at least 2 % of 10 mm where the reference is near zero.
        let floor = oracle.floor_mm;
        let tolerance = |r: f64| oracle.tolerance * r.abs().max(floor);
        let e_under = (under - under_ref) / under_ref.abs().max(floor);
        let e_mid = (mid - mid_ref) / mid_ref.abs().max(floor);
        eprintln!(
            "x {x:5.1} m  under load {under:7.2} mm (ref {under_ref:7.2}, {:+.2} %)  midspan {mid:7.2} mm (ref {mid_ref:7.2}, {:+.2} %)",
            100.0 * e_under,
            100.0 * e_mid
        );
        assert!(
            (under - under_ref).abs() <= tolerance(under_ref),
            "under the load at x = {x}"
        );
        assert!(
            (mid - mid_ref).abs() <= tolerance(mid_ref),
            "midspan at x = {x}"
        );
        worst = worst.max(e_under.abs()).max(e_mid.abs());
    }
    let steps = oracle.records.len() * steps_per_record;
    eprintln!(
        "worst relative error {:.2} %, {steps} steps, {iterations} Newton iterations, {factorizations} factorisations, {allocating_steps} allocating steps",
        100.0 * worst
    );
    assert_eq!(allocating_steps, 0, "Stepper::step allocated");
}

fn line_height(system: &mut StructureSystem<'_>, state: &DynamicState, x: f64) -> f64 {
    system.configuration_of(&state.q);
    let point = system.contact_wire_point(x).unwrap();
    system.position(point).z
}
