//! Classical fourth-order Runge–Kutta on a fixed internal grid.
//!
//! The entry point is [`substep_count`] + [`rk4_step`]. A communication step Δt is split into
//! $n = \lceil \Delta t / h_{max} \rceil$ equal sub-steps, so for a held input the result depends
//! on the communication step only through the sub-step length: steps that are multiples of
//! $h_{max}$ give bit-identical trajectories. The local error is $O(h^5)$; with the default
//! $h_{max} = 10^{-4}$ s and the fastest mode at ≈ 6 Hz ($\omega h \approx 4\cdot10^{-3}$) the
//! relative amplitude/energy error is below $10^{-9}$ over 10 s (measured by the energy test).

/// Number of equal sub-steps for a communication step `dt` with largest sub-step `max_step`.
pub fn substep_count(dt: f64, max_step: f64) -> usize {
    // the tolerance keeps dt = n·max_step (up to rounding) at n sub-steps, not n + 1
    ((dt / max_step) * (1.0 - 1e-12)).ceil().max(1.0) as usize
}

/// One RK4 step of $\dot x = f(x)$ with step `h`.
///
/// # Errors
/// The first error returned by `f`.
pub fn rk4_step<E>(
    f: impl Fn(&[f64; 4]) -> Result<[f64; 4], E>,
    x: &[f64; 4],
    h: f64,
) -> Result<[f64; 4], E> {
    let shifted = |base: &[f64; 4], slope: &[f64; 4], scale: f64| {
        std::array::from_fn(|i| base[i] + scale * slope[i])
    };
    let k1 = f(x)?;
    let k2 = f(&shifted(x, &k1, 0.5 * h))?;
    let k3 = f(&shifted(x, &k2, 0.5 * h))?;
    let k4 = f(&shifted(x, &k3, h))?;
    Ok(std::array::from_fn(|i| {
        x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
    }))
}
