use super::Jet;

/// Central differences of a scalar function: (f, f', f'').
fn finite_differences(f: impl Fn(f64) -> f64, x: f64) -> (f64, f64, f64) {
    let h = 1e-4;
    let (fm, f0, fp) = (f(x - h), f(x), f(x + h));
    (f0, (fp - fm) / (2.0 * h), (fp - 2.0 * f0 + fm) / (h * h))
}

#[test]
fn composite_expression_matches_finite_differences() {
    // exercises every operation once: atan2, acos, sqrt, recip, sin, cos, products
    let expression = |a: Jet| {
        let y = a.sin().scale(1.3) - Jet::constant(0.2);
        let x = a.cos() * a + Jet::constant(0.7);
        let r = (x * x + y * y).sqrt();
        y.atan2(x) + (Jet::constant(0.4) * r.recip()).acos() - (-a)
    };
    for &alpha in &[0.1, 0.45, 0.9, 1.3] {
        let jet = expression(Jet::variable(alpha));
        let (f, d1, d2) = finite_differences(|a| expression(Jet::constant(a)).value, alpha);
        assert!((jet.value - f).abs() < 1e-15, "value at {alpha}");
        assert!(
            (jet.d1 - d1).abs() < 1e-7,
            "d1 at {alpha}: {} vs {d1}",
            jet.d1
        );
        assert!(
            (jet.d2 - d2).abs() < 1e-5,
            "d2 at {alpha}: {} vs {d2}",
            jet.d2
        );
    }
}
