//! Envelope (skyline) Cholesky $A = LL^\top$ of a sparse symmetric matrix on a
//! reverse Cuthill–McKee ordering.
//!
//! The catenary is a long, thin structure: ordered by RCM its unknowns couple only within a
//! narrow window, so the lower envelope (row $i$ from its first non-zero column to the
//! diagonal) is short and holds all the fill of the factor. Rows are stored contiguously,
//! so factorisation, triangular solves and the symmetric product are dense dot products and
//! AXPYs on slices, with no index indirection: on the EN 50318 line faster than a general
//! sparse factor. The layout ([`EnvelopeLayout`]) is computed once per pattern.

use faer::sparse::SymbolicSparseColMatRef;

/// Marks a compressed-column entry of the strict upper triangle (not stored).
const UPPER: usize = usize::MAX;

/// Ordering and row layout of the lower envelope of a symmetric pattern.
#[derive(Debug, Clone)]
pub struct EnvelopeLayout {
    /// `order[new] = old`.
    order: Vec<usize>,
    /// First stored column of each (reordered) row.
    first: Vec<usize>,
    /// Row `i` occupies `start[i]..start[i + 1]`, its diagonal last.
    start: Vec<usize>,
    /// Envelope slot of every compressed-column entry of the pattern (`UPPER` for the
    /// entries above the diagonal of the reordered matrix).
    slot_of_entry: Vec<usize>,
}

impl EnvelopeLayout {
    /// The RCM ordering and envelope of a square, structurally symmetric `pattern` (rows of
    /// every column sorted, no gaps).
    pub fn new(pattern: SymbolicSparseColMatRef<'_, usize>) -> Self {
        let n = pattern.ncols();
        let col_ptr = pattern.col_ptr();
        let row_idx = pattern.row_idx();
        let order = reverse_cuthill_mckee(n, col_ptr, row_idx);
        let mut position = vec![0; n];
        for (new, &old) in order.iter().enumerate() {
            position[old] = new;
        }
        let mut first: Vec<usize> = (0..n).collect();
        for j in 0..n {
            for &i in &row_idx[col_ptr[j]..col_ptr[j + 1]] {
                let (r, c) = (position[i], position[j]);
                let (r, c) = if r >= c { (r, c) } else { (c, r) };
                first[r] = first[r].min(c);
            }
        }
        let mut start = Vec::with_capacity(n + 1);
        start.push(0);
        for i in 0..n {
            start.push(start[i] + i - first[i] + 1);
        }
        let mut slot_of_entry = Vec::with_capacity(row_idx.len());
        for j in 0..n {
            for &i in &row_idx[col_ptr[j]..col_ptr[j + 1]] {
                let (r, c) = (position[i], position[j]);
                slot_of_entry.push(if r >= c {
                    start[r] + c - first[r]
                } else {
                    UPPER
                });
            }
        }
        Self {
            order,
            first,
            start,
            slot_of_entry,
        }
    }

    /// The ordering: `order()[new] = old`.
    pub fn order(&self) -> &[usize] {
        &self.order
    }

    /// Number of rows.
    pub fn dim(&self) -> usize {
        self.order.len()
    }

    /// Stored entries (lower triangle with fill, diagonal included).
    pub fn len(&self) -> usize {
        self.start[self.dim()]
    }

    /// Whether the matrix is empty.
    pub fn is_empty(&self) -> bool {
        self.dim() == 0
    }

    /// Largest distance of a stored entry from the diagonal (the half-bandwidth).
    pub fn half_bandwidth(&self) -> usize {
        (0..self.dim())
            .map(|i| i - self.first[i])
            .max()
            .unwrap_or(0)
    }

    /// Envelope values of a matrix given on the pattern (compressed-column `values`, both
    /// triangles; the upper one is ignored).
    pub fn gather(&self, values: &[f64], out: &mut [f64]) {
        out.fill(0.0);
        for (&slot, &v) in self.slot_of_entry.iter().zip(values) {
            if slot != UPPER {
                out[slot] += v;
            }
        }
    }

    fn row<'v>(&self, values: &'v [f64], i: usize) -> &'v [f64] {
        &values[self.start[i]..self.start[i + 1]]
    }

    /// Reorders `x` (original numbering) into `w`.
    pub fn permute(&self, x: &[f64], w: &mut [f64]) {
        for (w, &old) in w.iter_mut().zip(&self.order) {
            *w = x[old];
        }
    }

    /// Writes `w` (envelope numbering) back into `x`.
    pub fn unpermute(&self, w: &[f64], x: &mut [f64]) {
        for (w, &old) in w.iter().zip(&self.order) {
            x[old] = *w;
        }
    }

    /// $z = A w$ for a symmetric matrix stored on this envelope (envelope numbering).
    pub fn multiply(&self, a: &[f64], w: &[f64], z: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2 (checked just above).
            unsafe { self.multiply_avx2(a, w, z) };
            return;
        }
        self.multiply_portable(a, w, z);
    }

    /// [`Self::multiply`] compiled for AVX2 (same operations, identical results).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn multiply_avx2(&self, a: &[f64], w: &[f64], z: &mut [f64]) {
        self.multiply_portable(a, w, z);
    }

    #[inline(always)]
    fn multiply_portable(&self, a: &[f64], w: &[f64], z: &mut [f64]) {
        z.fill(0.0);
        for i in 0..self.dim() {
            let f = self.first[i];
            let r = self.row(a, i);
            let m = r.len() - 1;
            let x = w[i];
            let s = row_dot_axpy(&r[..m], &w[f..i], &mut z[f..i], x);
            z[i] += s + r[m] * x;
        }
    }

    /// $z_1 = A_1 w_1$, $z_2 = A_2 w_2$ in one pass for two symmetric matrices stored on
    /// this envelope (all vectors in envelope numbering).
    pub fn multiply_pair(
        &self,
        first: (&[f64], &[f64], &mut [f64]),
        second: (&[f64], &[f64], &mut [f64]),
    ) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2 (checked just above).
            unsafe { self.multiply_pair_avx2(first, second) };
            return;
        }
        self.multiply_pair_portable(first, second);
    }

    /// [`Self::multiply_pair`] compiled for AVX2: the same operations in the same order
    /// (no fused multiply-add), so the results are identical, on wider vectors.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn multiply_pair_avx2(
        &self,
        first: (&[f64], &[f64], &mut [f64]),
        second: (&[f64], &[f64], &mut [f64]),
    ) {
        self.multiply_pair_portable(first, second);
    }

    #[inline(always)]
    fn multiply_pair_portable(
        &self,
        (a1, w1, z1): (&[f64], &[f64], &mut [f64]),
        (a2, w2, z2): (&[f64], &[f64], &mut [f64]),
    ) {
        z1.fill(0.0);
        z2.fill(0.0);
        for i in 0..self.dim() {
            let f = self.first[i];
            let (r1, r2) = (self.row(a1, i), self.row(a2, i));
            let m = r1.len() - 1;
            let (x1, x2) = (w1[i], w2[i]);
            // One pass over the row: the row times w (lower part of row i) and the row
            // scaled by x_i into z (its transpose, the upper part of column i), four lanes.
            let (s1, s2) = pair_row(
                (&r1[..m], &w1[f..i], &mut z1[f..i], x1),
                (&r2[..m], &w2[f..i], &mut z2[f..i], x2),
            );
            z1[i] += s1 + r1[m] * x1;
            z2[i] += s2 + r2[m] * x2;
        }
    }
}

/// Returns $r\cdot u$ and does $y \mathrel{+}= x r$, in four lanes.
#[inline(always)]
fn row_dot_axpy(r: &[f64], u: &[f64], y: &mut [f64], x: f64) -> f64 {
    let m = r.len();
    let (u, y) = (&u[..m], &mut y[..m]);
    let mut s = [0.0; 4];
    let full = m - m % 4;
    for c in (0..full).step_by(4) {
        for l in 0..4 {
            s[l] += r[c + l] * u[c + l];
            y[c + l] += x * r[c + l];
        }
    }
    let mut t = 0.0;
    for k in full..m {
        t += r[k] * u[k];
        y[k] += x * r[k];
    }
    (s[0] + s[2]) + (s[1] + s[3]) + t
}

/// For two rows `r` with vectors `u`, `y` and scalars `x`: returns $r\cdot u$ and does
/// $y \mathrel{+}= x r$, in four lanes.
#[inline(always)]
fn pair_row(
    (r1, u1, y1, x1): (&[f64], &[f64], &mut [f64], f64),
    (r2, u2, y2, x2): (&[f64], &[f64], &mut [f64], f64),
) -> (f64, f64) {
    let m = r1.len();
    let (r2, u1, u2) = (&r2[..m], &u1[..m], &u2[..m]);
    let (y1, y2) = (&mut y1[..m], &mut y2[..m]);
    let (mut s1, mut s2) = ([0.0; 4], [0.0; 4]);
    let full = m - m % 4;
    for c in (0..full).step_by(4) {
        for l in 0..4 {
            s1[l] += r1[c + l] * u1[c + l];
            s2[l] += r2[c + l] * u2[c + l];
            y1[c + l] += x1 * r1[c + l];
            y2[c + l] += x2 * r2[c + l];
        }
    }
    let (mut t1, mut t2) = (0.0, 0.0);
    for k in full..m {
        t1 += r1[k] * u1[k];
        t2 += r2[k] * u2[k];
        y1[k] += x1 * r1[k];
        y2[k] += x2 * r2[k];
    }
    (
        (s1[0] + s1[2]) + (s1[1] + s1[3]) + t1,
        (s2[0] + s2[2]) + (s2[1] + s2[3]) + t2,
    )
}

/// Envelope Cholesky factor (numeric values on an [`EnvelopeLayout`]).
#[derive(Debug, Clone)]
pub struct EnvelopeCholesky {
    layout: EnvelopeLayout,
    factor: Vec<f64>,
    inverse_diagonal: Vec<f64>,
    work: Vec<f64>,
    /// The half-bandwidth (at least 1): the rows a row of the factor reaches back.
    window: usize,
}

/// A pivot was not positive: the matrix is not positive definite.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("non-positive pivot at unknown {index}")]
pub struct NotPositiveDefinite {
    /// The unknown (original numbering) whose pivot failed.
    pub index: usize,
}

impl EnvelopeCholesky {
    /// Layout for `pattern` and storage for its factor (no numeric factorisation yet).
    pub fn new(pattern: SymbolicSparseColMatRef<'_, usize>) -> Self {
        let layout = EnvelopeLayout::new(pattern);
        Self {
            factor: vec![0.0; layout.len()],
            inverse_diagonal: vec![0.0; layout.dim()],
            work: vec![0.0; layout.dim()],
            window: layout.half_bandwidth().max(1),
            layout,
        }
    }

    /// The layout.
    pub fn layout(&self) -> &EnvelopeLayout {
        &self.layout
    }

    /// Factorises the matrix of compressed-column `values` on the pattern.
    ///
    /// # Errors
    /// [`NotPositiveDefinite`] at the first non-positive pivot.
    pub fn factorize(&mut self, values: &[f64]) -> Result<(), NotPositiveDefinite> {
        self.layout.gather(values, &mut self.factor);
        self.factorize_gathered()
    }

    /// Factorises the matrix whose envelope values are already in the factor storage.
    fn factorize_gathered(&mut self) -> Result<(), NotPositiveDefinite> {
        let layout = &self.layout;
        for i in 0..layout.dim() {
            let fi = layout.first[i];
            let (done, rest) = self.factor.split_at_mut(layout.start[i]);
            let row_i = &mut rest[..i - fi + 1];
            for j in fi..i {
                let fj = layout.first[j];
                let k0 = fi.max(fj);
                let row_j = &done[layout.start[j]..layout.start[j + 1]];
                let s = dot(&row_i[k0 - fi..j - fi], &row_j[k0 - fj..j - fj]);
                row_i[j - fi] = (row_i[j - fi] - s) * self.inverse_diagonal[j];
            }
            let m = i - fi;
            let pivot = row_i[m] - dot(&row_i[..m], &row_i[..m]);
            if !(pivot > 0.0 && pivot.is_finite()) {
                return Err(NotPositiveDefinite {
                    index: layout.order[i],
                });
            }
            let d = pivot.sqrt();
            row_i[m] = d;
            self.inverse_diagonal[i] = 1.0 / d;
        }
        Ok(())
    }

    /// Solves $A x = b$ in place (`rhs` holds $b$ on entry, $x$ on exit; original numbering).
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2 (checked just above).
            unsafe { self.solve_avx2(rhs) };
            return;
        }
        self.solve_portable(rhs);
    }

    /// [`Self::solve_in_place`] compiled for AVX2 (same operations, identical results).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn solve_avx2(&mut self, rhs: &mut [f64]) {
        self.solve_portable(rhs);
    }

    #[inline(always)]
    fn solve_portable(&mut self, rhs: &mut [f64]) {
        let layout = &self.layout;
        let w = &mut self.work;
        layout.permute(rhs, w);
        for i in 0..layout.dim() {
            forward_row(layout, &self.factor, &self.inverse_diagonal, w, i);
        }
        for i in (0..layout.dim()).rev() {
            backward_row(layout, &self.factor, &self.inverse_diagonal, w, i);
        }
        layout.unpermute(w, rhs);
    }

    /// Solves $A x = b$ in place for a `rhs` that is zero outside a few clustered rows, over
    /// the rows where the solution matters (original numbering, as
    /// [`Self::solve_in_place`]).
    ///
    /// As [`Self::inverse_column`] for a block of columns: the forward substitution starts at
    /// the first non-zero row of $b$ (factor numbering) and stops, after the last one, once a
    /// half-bandwidth of consecutive entries is below `negligible` times the largest; the
    /// backward one stops the same way below the first non-zero row. Entries outside are set
    /// to zero. Returns the rows computed (a zero `rhs` computes none).
    pub fn solve_local_in_place(&mut self, rhs: &mut [f64], negligible: f64) -> usize {
        self.layout.permute(rhs, &mut self.work);
        let Some(lo) = self.work.iter().position(|x| *x != 0.0) else {
            rhs.fill(0.0);
            return 0;
        };
        let hi = self
            .work
            .iter()
            .rposition(|x| *x != 0.0)
            .expect("a non-zero row");
        let (begin, end) = self.substitute_where_it_matters(lo, hi, negligible);
        // Rows outside hold nothing (after) or partial sums of the backward pass (before):
        // the solution there is negligible.
        self.work[end..].fill(0.0);
        self.work[..begin].fill(0.0);
        self.layout.unpermute(&self.work, rhs);
        end - begin
    }

    /// Forward and backward substitution in place in the work vector, whose non-zero rows are
    /// `lo..=hi` (factor numbering): forward from `lo`, stopped after `hi` once a
    /// half-bandwidth of consecutive entries is below `negligible` times the largest so far;
    /// backward from there, stopped the same way below `lo`. Returns the rows solved
    /// (`begin..end`).
    fn substitute_where_it_matters(
        &mut self,
        lo: usize,
        hi: usize,
        negligible: f64,
    ) -> (usize, usize) {
        let layout = &self.layout;
        let n = layout.dim();
        let window = self.window;
        let w = &mut self.work;
        let mut end = n;
        let (mut largest, mut quiet) = (0.0f64, 0);
        for i in lo..n {
            forward_row(layout, &self.factor, &self.inverse_diagonal, w, i);
            largest = largest.max(w[i].abs());
            if i > hi && w[i].abs() < negligible * largest {
                quiet += 1;
                if quiet >= window {
                    end = i + 1;
                    break;
                }
            } else {
                quiet = 0;
            }
        }
        let mut begin = 0;
        let (mut largest, mut quiet) = (0.0f64, 0);
        for i in (0..end).rev() {
            let x = backward_row(layout, &self.factor, &self.inverse_diagonal, w, i);
            largest = largest.max(x.abs());
            if i < lo && x.abs() < negligible * largest {
                quiet += 1;
                if quiet >= window {
                    begin = i;
                    break;
                }
            } else {
                quiet = 0;
            }
        }
        (begin, end)
    }

    /// Column `k` (factor numbering) of $A^{-1}$ over the segment where it matters: returns
    /// the segment's first position and its values (factor numbering).
    ///
    /// The forward substitution of $e_k$ starts at row `k` (the rows before are zero) and
    /// stops after a full half-bandwidth of consecutive entries below `negligible` times the
    /// largest so far (the rows after depend on that window alone, so the rest is of that
    /// size); the backward one stops the same way below row `k`. The entries computed are
    /// those of [`Self::solve_in_place`] of $e_k$ but for the dropped tail of the forward
    /// pass (relative size `negligible`); the result is a function of the factor, `k` and
    /// `negligible` alone.
    pub fn inverse_column(&mut self, k: usize, negligible: f64) -> (usize, &[f64]) {
        self.work.fill(0.0);
        self.work[k] = 1.0;
        let (begin, end) = self.substitute_where_it_matters(k, k, negligible);
        (begin, &self.work[begin..end])
    }
}

/// Row `i` of the forward substitution $L y = b$ in place (`w` holds $b$, rows `..i` of $y$).
#[inline(always)]
fn forward_row(
    layout: &EnvelopeLayout,
    factor: &[f64],
    inverse_diagonal: &[f64],
    w: &mut [f64],
    i: usize,
) {
    let fi = layout.first[i];
    let row = layout.row(factor, i);
    let m = row.len() - 1;
    w[i] = (w[i] - dot(&row[..m], &w[fi..i])) * inverse_diagonal[i];
}

/// Row `i` of the backward substitution $L^\top x = y$ in place (rows `i + 1..` of $x$ done,
/// their contributions already subtracted); returns $x_i$.
#[inline(always)]
fn backward_row(
    layout: &EnvelopeLayout,
    factor: &[f64],
    inverse_diagonal: &[f64],
    w: &mut [f64],
    i: usize,
) -> f64 {
    let fi = layout.first[i];
    let row = layout.row(factor, i);
    let m = row.len() - 1;
    let x = w[i] * inverse_diagonal[i];
    w[i] = x;
    axpy(-x, &row[..m], &mut w[fi..i]);
    x
}

/// $\sum a_k b_k$ with four partial sums (vectorisable).
#[inline(always)]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = ca
        .remainder()
        .iter()
        .zip(cb.remainder())
        .map(|(x, y)| x * y)
        .sum();
    let mut s = [0.0; 4];
    for (x, y) in ca.zip(cb) {
        s[0] += x[0] * y[0];
        s[1] += x[1] * y[1];
        s[2] += x[2] * y[2];
        s[3] += x[3] * y[3];
    }
    (s[0] + s[2]) + (s[1] + s[3]) + tail
}

/// $y \mathrel{+}= \alpha x$.
#[inline(always)]
fn axpy(alpha: f64, x: &[f64], y: &mut [f64]) {
    for (y, x) in y.iter_mut().zip(x) {
        *y += alpha * x;
    }
}

/// Reverse Cuthill–McKee ordering of the graph of a symmetric pattern (`order[new] = old`),
/// component by component, each started from a pseudo-peripheral vertex (George–Liu).
fn reverse_cuthill_mckee(n: usize, col_ptr: &[usize], row_idx: &[usize]) -> Vec<usize> {
    let neighbours = |j: usize| {
        row_idx[col_ptr[j]..col_ptr[j + 1]]
            .iter()
            .copied()
            .filter(move |&i| i != j)
    };
    let degree: Vec<usize> = (0..n).map(|j| neighbours(j).count()).collect();
    let mut level = vec![usize::MAX; n];
    let mut order = Vec::with_capacity(n);
    let mut visited = vec![false; n];
    let mut queue = Vec::with_capacity(n);
    // Breadth-first levels from `root` inside its component: (last level, eccentricity).
    let bfs_levels = |root: usize, level: &mut Vec<usize>, touched: &mut Vec<usize>| {
        for &t in touched.iter() {
            level[t] = usize::MAX;
        }
        touched.clear();
        level[root] = 0;
        touched.push(root);
        let mut head = 0;
        while head < touched.len() {
            let j = touched[head];
            head += 1;
            for i in neighbours(j) {
                if level[i] == usize::MAX {
                    level[i] = level[j] + 1;
                    touched.push(i);
                }
            }
        }
        let depth = level[*touched.last().expect("root")];
        let last: Vec<usize> = touched
            .iter()
            .copied()
            .filter(|&t| level[t] == depth)
            .collect();
        (last, depth)
    };
    let mut touched = Vec::new();
    for seed in 0..n {
        if visited[seed] {
            continue;
        }
        // Pseudo-peripheral root: move to a minimum-degree vertex of the last level while
        // the eccentricity grows.
        let mut root = seed;
        let (mut last, mut depth) = bfs_levels(root, &mut level, &mut touched);
        for _ in 0..8 {
            let candidate = *last
                .iter()
                .min_by_key(|&&v| degree[v])
                .expect("non-empty level");
            let (next_last, next_depth) = bfs_levels(candidate, &mut level, &mut touched);
            if next_depth <= depth {
                break;
            }
            root = candidate;
            last = next_last;
            depth = next_depth;
        }
        // Cuthill–McKee from the root: neighbours by increasing degree.
        queue.clear();
        queue.push(root);
        visited[root] = true;
        let mut head = 0;
        let mut fresh = Vec::new();
        while head < queue.len() {
            let j = queue[head];
            head += 1;
            fresh.clear();
            fresh.extend(neighbours(j).filter(|&i| !visited[i]));
            fresh.sort_by_key(|&i| (degree[i], i));
            for &i in &fresh {
                visited[i] = true;
                queue.push(i);
            }
        }
        order.extend(queue.iter().rev());
    }
    order
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::sparse::{SparseColMat, Triplet};

    fn product(a: &SparseColMat<usize, f64>, x: &[f64], y: &mut [f64]) {
        y.fill(0.0);
        for (j, xj) in x.iter().enumerate() {
            for (i, v) in a.symbolic().row_idx_of_col(j).zip(a.val_of_col(j)) {
                y[i] += v * xj;
            }
        }
    }

    /// A random-looking SPD matrix with a band structure scrambled by a permutation.
    fn scrambled_band(n: usize, band: usize) -> SparseColMat<usize, f64> {
        let scramble = |i: usize| (i * 7919) % n;
        let mut triplets = Vec::new();
        for i in 0..n {
            let mut off_sum = 0.0;
            for j in i.saturating_sub(band)..i {
                let v = -(((i * 31 + j * 17) % 13) as f64 + 1.0) / 13.0;
                off_sum += v.abs();
                triplets.push(Triplet::new(scramble(i), scramble(j), v));
                triplets.push(Triplet::new(scramble(j), scramble(i), v));
            }
            triplets.push(Triplet::new(
                scramble(i),
                scramble(i),
                2.0 * band as f64 + off_sum,
            ));
        }
        SparseColMat::try_new_from_triplets(n, n, &triplets).unwrap()
    }

    #[test]
    fn rcm_recovers_a_scrambled_band_and_the_factor_solves() {
        let (n, band) = (211, 5);
        let a = scrambled_band(n, band);
        let mut llt = EnvelopeCholesky::new(a.symbolic());
        assert!(
            llt.layout().half_bandwidth() <= 2 * band,
            "half-bandwidth {}",
            llt.layout().half_bandwidth()
        );
        llt.factorize(a.val()).unwrap();
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
        let mut b = vec![0.0; n];
        product(&a, &x, &mut b);
        llt.solve_in_place(&mut b);
        let error = b
            .iter()
            .zip(&x)
            .map(|(u, v)| (u - v).abs())
            .fold(0.0, f64::max);
        assert!(error < 1e-12, "solve error {error}");
    }

    #[test]
    fn envelope_product_matches_the_pattern_product() {
        let n = 97;
        let a = scrambled_band(n, 4);
        let layout = EnvelopeLayout::new(a.symbolic());
        let mut env = vec![0.0; layout.len()];
        layout.gather(a.val(), &mut env);
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.11).cos()).collect();
        let mut expected = vec![0.0; n];
        product(&a, &x, &mut expected);
        let mut w = vec![0.0; n];
        layout.permute(&x, &mut w);
        let (mut z1, mut z2) = (vec![0.0; n], vec![0.0; n]);
        layout.multiply_pair((&env, &w, &mut z1), (&env, &w, &mut z2));
        let mut y = vec![0.0; n];
        layout.unpermute(&z1, &mut y);
        for (u, v) in y.iter().zip(&expected) {
            assert!((u - v).abs() < 1e-12 * v.abs().max(1.0));
        }
        assert_eq!(z1, z2);
        let mut z = vec![0.0; n];
        layout.multiply(&env, &w, &mut z);
        assert_eq!(z, z1);
    }

    #[test]
    fn a_column_of_the_inverse_is_the_solve_of_the_unit_vector() {
        let (n, band) = (211, 5);
        let a = scrambled_band(n, band);
        let mut llt = EnvelopeCholesky::new(a.symbolic());
        llt.factorize(a.val()).unwrap();
        let order = llt.layout().order().to_vec();
        for k in [0, 7, 105, n - 1] {
            let mut full = vec![0.0; n];
            full[order[k]] = 1.0;
            llt.solve_in_place(&mut full);
            // Nothing negligible: the whole column, bit for bit the full solve's.
            let (begin, values) = llt.inverse_column(k, 0.0);
            assert_eq!((begin, values.len()), (0, n));
            for (p, v) in values.iter().enumerate() {
                assert_eq!(v.to_bits(), full[order[p]].to_bits());
            }
            // Stopped where negligible: the kept entries are the solve's to that size.
            let largest = full.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let (begin, values) = llt.inverse_column(k, 1e-12);
            assert!(begin <= k && k < begin + values.len());
            for p in 0..n {
                let x = full[order[p]];
                let kept = p
                    .checked_sub(begin)
                    .and_then(|i| values.get(i))
                    .copied()
                    .unwrap_or(0.0);
                assert!((kept - x).abs() <= 1e-11 * largest, "entry {p}");
            }
        }
    }

    #[test]
    fn a_local_solve_is_the_full_solve_where_it_matters() {
        let n = 400;
        let a = scrambled_band(n, 3);
        let mut llt = EnvelopeCholesky::new(a.symbolic());
        llt.factorize(a.val()).unwrap();
        let order = llt.layout().order().to_vec();
        // A load on a few clustered rows (factor numbering 150..160) and one more at 190.
        let mut b = vec![0.0; n];
        for (k, p) in (150..160).chain([190]).enumerate() {
            b[order[p]] = 1.0 + k as f64;
        }
        let mut full = b.clone();
        llt.solve_in_place(&mut full);
        let largest = full.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        // Nothing negligible: bit for bit the full solve.
        let mut x = b.clone();
        assert_eq!(llt.solve_local_in_place(&mut x, 0.0), n);
        assert!(x.iter().zip(&full).all(|(a, b)| a.to_bits() == b.to_bits()));
        // Stopped where negligible: fewer rows, the solve's values to that size.
        let mut x = b.clone();
        let rows = llt.solve_local_in_place(&mut x, 1e-12);
        assert!(rows < n && rows >= 41, "{rows} rows");
        for (p, (kept, exact)) in x.iter().zip(&full).enumerate() {
            assert!((kept - exact).abs() <= 1e-11 * largest, "entry {p}");
        }
        // A zero load computes nothing.
        let mut zero = vec![0.0; n];
        assert_eq!(llt.solve_local_in_place(&mut zero, 1e-12), 0);
        assert!(zero.iter().all(|x| *x == 0.0));
    }

    #[test]
    fn an_indefinite_matrix_is_rejected_with_its_unknown() {
        let mut a = scrambled_band(20, 2);
        let diagonal = a.symbolic().row_idx_of_col(3).position(|r| r == 3).unwrap()
            + a.symbolic().col_ptr()[3];
        a.val_mut()[diagonal] = -1.0;
        let mut llt = EnvelopeCholesky::new(a.symbolic());
        let error = llt.factorize(a.val()).unwrap_err();
        assert_eq!(error.index, 3);
    }
}
