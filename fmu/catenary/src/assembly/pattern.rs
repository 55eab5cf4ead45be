//! The sparse pattern of $K$ and $M$: one triplet per (element, free pair), summed into a
//! compressed-column structure built once (faer `try_new_from_indices` + `new_from_argsort`).

use super::AssemblyError;
use crate::mesh::{CoordId, Mesh};
use faer::sparse::{Argsort, Pair, SparseColMat, SymbolicSparseColMat};

/// Triplet layout and symbolic structure.
#[derive(Debug, Clone)]
pub struct Pattern {
    /// Per element (beams, droppers, steady arms in order): start of its entries.
    element_start: Vec<usize>,
    /// (local row, local column) of every element entry; its index is its value slot.
    local: Vec<(u8, u8)>,
    truss_start: usize,
    spring_slots: Vec<usize>,
    point_mass_slots: Vec<[Option<usize>; 3]>,
    symbolic: SymbolicSparseColMat<usize>,
    argsort: Argsort<usize>,
    value_count: usize,
}

impl Pattern {
    /// Builds the pattern of a mesh.
    ///
    /// # Errors
    /// [`AssemblyError::Pattern`] if faer rejects it (out of memory).
    pub fn try_new(mesh: &Mesh) -> Result<Self, AssemblyError> {
        let mut pairs: Vec<Pair<usize, usize>> = Vec::new();
        let mut local = Vec::new();
        let mut element_start = Vec::new();
        let mut add =
            |ids: &[CoordId], pairs: &mut Vec<Pair<usize, usize>>, local: &mut Vec<(u8, u8)>| {
                element_start.push(local.len());
                for (a, ca) in ids.iter().enumerate() {
                    let Some(da) = mesh.dof(*ca) else { continue };
                    for (b, cb) in ids.iter().enumerate() {
                        let Some(db) = mesh.dof(*cb) else { continue };
                        pairs.push(Pair {
                            row: da.0,
                            col: db.0,
                        });
                        local.push((a as u8, b as u8));
                    }
                }
            };
        for b in &mesh.beams {
            add(&mesh.ancf_coordinates(b.nodes), &mut pairs, &mut local);
        }
        for d in &mesh.droppers {
            add(&mesh.ancf_coordinates(d.nodes), &mut pairs, &mut local);
        }
        let truss_start = mesh.beams.len() + mesh.droppers.len();
        for s in &mesh.steady_arms {
            add(&mesh.truss_coordinates(s.nodes), &mut pairs, &mut local);
        }
        element_start.push(local.len());
        let diagonal = |c: CoordId, pairs: &mut Vec<Pair<usize, usize>>| {
            mesh.dof(c).map(|d| {
                pairs.push(Pair { row: d.0, col: d.0 });
                pairs.len() - 1
            })
        };
        let spring_slots = mesh
            .springs
            .iter()
            .map(|s| diagonal(s.coordinate, &mut pairs).unwrap_or(usize::MAX))
            .collect();
        let point_mass_slots = mesh
            .point_masses
            .iter()
            .map(|(n, _)| {
                let p = mesh.nodes[n.0].position;
                [
                    diagonal(p[0], &mut pairs),
                    diagonal(p[1], &mut pairs),
                    diagonal(p[2], &mut pairs),
                ]
            })
            .collect();
        // Every unknown gets a diagonal entry so the structure is never singular.
        for d in 0..mesh.dof_count {
            pairs.push(Pair { row: d, col: d });
        }
        let n = mesh.dof_count;
        let (symbolic, argsort) = SymbolicSparseColMat::try_new_from_indices(n, n, &pairs)
            .map_err(|e| AssemblyError::Pattern(format!("{e:?}")))?;
        Ok(Self {
            element_start,
            local,
            truss_start,
            spring_slots,
            point_mass_slots,
            symbolic,
            argsort,
            value_count: pairs.len(),
        })
    }

    /// Entries of element `slot` (beams, then droppers, then steady arms):
    /// (local row, local column, value slot).
    pub fn element_slots(&self, slot: usize) -> impl Iterator<Item = (usize, usize, usize)> + '_ {
        let (a, b) = (self.element_start[slot], self.element_start[slot + 1]);
        self.local[a..b]
            .iter()
            .enumerate()
            .map(move |(i, &(r, c))| (r as usize, c as usize, a + i))
    }

    /// First element slot of the steady arms.
    pub fn truss_slot_start(&self) -> usize {
        self.truss_start
    }

    /// Value slot of ground spring `i` (its unknown's diagonal).
    pub fn spring_slot(&self, i: usize) -> usize {
        self.spring_slots[i]
    }

    /// Value slot of point mass `i`, axis `axis`, if that coordinate is free.
    pub fn point_mass_slot(&self, i: usize, axis: usize) -> Option<usize> {
        self.point_mass_slots[i][axis]
    }

    /// Number of values (triplets).
    pub fn value_count(&self) -> usize {
        self.value_count
    }

    /// Symbolic structure of the summed matrix.
    pub fn symbolic(&self) -> &SymbolicSparseColMat<usize> {
        &self.symbolic
    }

    /// The matrix of `values` (pattern order; duplicates summed).
    pub fn matrix(&self, values: &[f64]) -> SparseColMat<usize, f64> {
        SparseColMat::new_from_argsort(self.symbolic.clone(), &self.argsort, values)
            .expect("values match the pattern")
    }
}
