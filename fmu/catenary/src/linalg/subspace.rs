//! Lowest eigenpairs of the sparse generalised problem $K\varphi = \omega^2 M\varphi$ by
//! subspace iteration: $X \leftarrow K^{-1} M X$ with one sparse factorisation of $K$, then
//! Rayleigh–Ritz on span$(X)$ ([`generalized_eigen`] on the small projected pair). Memory
//! O(n · block), for long lines where the dense problem is out of reach.

use super::{Eigen, LinalgError, SparseFactor, generalized_eigen};
use faer::Mat;
use faer::sparse::SparseColMat;

fn product(a: &SparseColMat<usize, f64>, v: &[f64], out: &mut [f64]) {
    out.iter_mut().for_each(|o| *o = 0.0);
    let (cp, ri, val) = (a.symbolic().col_ptr(), a.symbolic().row_idx(), a.val());
    for (j, &vj) in v.iter().enumerate() {
        for p in cp[j]..cp[j + 1] {
            out[ri[p]] += val[p] * vj;
        }
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(p, q)| p * q).sum()
}

/// The `block` lowest eigenpairs reachable from the start vectors `start` (`block` columns
/// of length n, column major) after `rounds` rounds: values ascending ($\omega^2$), vectors
/// mass-normalised, one column per value. Eigenvalue $i$ converges as
/// $(\lambda_i/\lambda_{block+1})^{rounds}$: ask for a few more than needed.
///
/// # Errors
/// [`LinalgError`] if $K$ cannot be factorised or the projected mass is singular (start
/// vectors linearly dependent).
pub fn subspace_iteration(
    k: &SparseColMat<usize, f64>,
    m: &SparseColMat<usize, f64>,
    start: Vec<f64>,
    rounds: usize,
) -> Result<Eigen, LinalgError> {
    let n = k.ncols();
    let block = start.len() / n;
    let mut factor = SparseFactor::try_new(
        &k.symbolic()
            .to_owned()
            .map_err(|e| LinalgError::Symbolic(format!("{e:?}")))?,
    )?;
    let f = factor.factorize(k)?;
    let mut x = start;
    let mut kx = vec![0.0; n * block];
    let mut mx = vec![0.0; n * block];
    let mut ritz = Eigen {
        values: vec![0.0; block],
        vectors: Mat::zeros(block, block),
    };
    for _ in 0..rounds.max(1) {
        for j in 0..block {
            product(m, &x[j * n..(j + 1) * n], &mut mx[j * n..(j + 1) * n]);
        }
        x.copy_from_slice(&mx);
        f.solve_in_place(&mut x, n);
        for j in 0..block {
            product(k, &x[j * n..(j + 1) * n], &mut kx[j * n..(j + 1) * n]);
            product(m, &x[j * n..(j + 1) * n], &mut mx[j * n..(j + 1) * n]);
        }
        let kr = Mat::from_fn(block, block, |a, b| {
            dot(&x[a * n..(a + 1) * n], &kx[b * n..(b + 1) * n])
        });
        let mr = Mat::from_fn(block, block, |a, b| {
            dot(&x[a * n..(a + 1) * n], &mx[b * n..(b + 1) * n])
        });
        ritz = generalized_eigen(&kr, &mr)?;
        let mut next = vec![0.0; n * block];
        for j in 0..block {
            let out = &mut next[j * n..(j + 1) * n];
            for a in 0..block {
                let c = ritz.vectors[(a, j)];
                out.iter_mut()
                    .zip(&x[a * n..(a + 1) * n])
                    .for_each(|(o, v)| *o += c * v);
            }
        }
        x = next;
    }
    Ok(Eigen {
        values: ritz.values,
        vectors: Mat::from_fn(n, block, |i, j| x[j * n + i]),
    })
}
