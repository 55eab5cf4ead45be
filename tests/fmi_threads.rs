//! No global state: 8 instances (4 FMI 2.0, 4 FMI 3.0) stepped from 4 threads give results
//! identical, bit for bit, to one instance stepped alone.

use std::sync::Arc;

use integration_tests::{LogSink, fmi2, fmi3, load, status};

const MODEL: &str = "PantographLumped";
const STEPS: u32 = 2000;
const H: f64 = 5e-4;

fn force(n: u32) -> f64 {
    let t = f64::from(n) * H;
    169.0 + 50.0 * (2.0 * std::f64::consts::PI * 3.0 * t).sin()
}

/// Either kind of instance, stepped the same way.
enum Any {
    V2(fmi2::Instance, [u32; 2]),
    V3(fmi3::Instance, [u32; 2]),
}

impl Any {
    fn step(&self, n: u32) -> u64 {
        let t = f64::from(n) * H;
        match self {
            Any::V2(i, [force_vr, head]) => {
                assert_eq!(i.set_real(*force_vr, force(n)), status::OK);
                assert_eq!(i.do_step(t, H), status::OK);
                i.get_reals(&[*head]).1[0].to_bits()
            }
            Any::V3(i, [force_vr, head]) => {
                assert_eq!(i.set_float64(*force_vr, force(n)), status::OK);
                assert_eq!(i.do_step(t, H).status, status::OK);
                i.get_float64s(&[*head]).1[0].to_bits()
            }
        }
    }
}

#[test]
fn eight_instances_in_four_threads_match_one_instance() {
    let fmu2 = Arc::new(load(MODEL, 2));
    let fmu3 = Arc::new(load(MODEL, 3));
    let make = move |k: usize| -> Any {
        let vrs = |f: &integration_tests::LoadedFmu| {
            [
                f.value_reference("contact_force"),
                f.value_reference("head_position"),
            ]
        };
        if k.is_multiple_of(2) {
            let i = fmi2::Instance::try_new(
                fmi2::api(&fmu2),
                &format!("p{k}"),
                &fmu2.token(),
                Arc::new(LogSink::default()),
            )
            .unwrap();
            i.initialize(None);
            Any::V2(i, vrs(&fmu2))
        } else {
            let i = fmi3::Instance::try_new(
                fmi3::api(&fmu3),
                &format!("p{k}"),
                &fmu3.token(),
                None,
                false,
                Arc::new(LogSink::default()),
            )
            .unwrap();
            i.initialize(None);
            Any::V3(i, vrs(&fmu3))
        }
    };
    let alone = make(1);
    let reference: Vec<u64> = (0..STEPS).map(|n| alone.step(n)).collect();
    drop(alone);

    let instances: Vec<Any> = (0..8).map(&make).collect();
    let mut pairs = Vec::new();
    let mut iter = instances.into_iter();
    while let (Some(a), Some(b)) = (iter.next(), iter.next()) {
        pairs.push((a, b));
    }
    let handles: Vec<_> = pairs
        .into_iter()
        .map(|(a, b)| {
            std::thread::spawn(move || {
                // Interleave the two instances of this thread step by step.
                let mut ya = Vec::with_capacity(STEPS as usize);
                let mut yb = Vec::with_capacity(STEPS as usize);
                for n in 0..STEPS {
                    ya.push(a.step(n));
                    yb.push(b.step(n));
                }
                (ya, yb)
            })
        })
        .collect();
    for handle in handles {
        let (ya, yb) = handle.join().expect("thread");
        assert_eq!(ya, reference);
        assert_eq!(yb, reference);
    }
    assert!(
        reference
            .iter()
            .any(|&bits| f64::from_bits(bits).abs() > 1e-3),
        "the head moves"
    );
}
