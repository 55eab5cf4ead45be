//! The discretised system the integrator advances: it knows nothing of elements.

use faer::sparse::SymbolicSparseColMatRef;

/// A second-order system $M\ddot q + C\dot q + f(t, q, \dot q) = 0$ on $n$ free unknowns.
///
/// $f = Q_\text{int}(q) - Q_\text{ext}(t, q, \dot q)$ is the net force *without* the
/// Rayleigh damping, which the [`super::Stepper`] adds itself. All matrices share one fixed
/// sparsity pattern ([`Self::pattern`]): compressed sparse columns, **both triangles**, rows
/// sorted in each column, the diagonal present. Values are written in the order of that
/// pattern's entries.
pub trait DynamicSystem {
    /// Number of unknowns $n$.
    fn dof_count(&self) -> usize;

    /// The fixed symmetric sparsity pattern of $M$ and $\partial f/\partial q$ ($n\times n$).
    fn pattern(&self) -> SymbolicSparseColMatRef<'_, usize>;

    /// Writes the constant mass matrix values (kg) on the pattern into `values`.
    fn mass_values(&self, values: &mut [f64]);

    /// Writes $f(t, q, \dot q)$ (N) into `force`; when `tangent` is given also the values of
    /// $\partial f/\partial q$ on the pattern (symmetric; contact stiffness included).
    ///
    /// Must not allocate if the caller is to stay allocation-free. Non-finite output (e.g.
    /// from a NaN input) is caught by the stepper and reported as an error.
    fn force(
        &mut self,
        t: f64,
        q: &[f64],
        v: &[f64],
        force: &mut [f64],
        tangent: Option<&mut [f64]>,
    );

    /// Re-evaluates the discrete status (dropper slack, contact) at `q` and returns `true`
    /// when it differs from the status at the previous call: the stepper then refactorises.
    /// The force must be exact whatever the status; the status only decides when the tangent
    /// is stale. Default: no active set.
    fn update_active_set(&mut self, _q: &[f64]) -> bool {
        false
    }
}
