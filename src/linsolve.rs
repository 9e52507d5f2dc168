//! Global linear solve of the Newton iteration.
//!
//! The beam tangent is square, non-symmetric and block-banded (6 dofs per
//! node; an element of order `P` couples `6(P+1)` dofs). Its sparsity pattern
//! is fixed for a run while its values change at every Newton iteration, so
//! [`LinearSolver`] does all structural work (pattern analysis, fill-reducing
//! ordering, buffer sizing) once in [`LinearSolver::new`] and only the numeric
//! factorisation in [`LinearSolver::factor`].
//!
//! Three back-ends sit behind the one type, selected by [`LinearSolverKind`]:
//!
//! * [`LinearSolverKind::SparseLu`]: faer's simplicial sparse LU with partial
//!   pivoting and a COLAMD column ordering;
//! * [`LinearSolverKind::Banded`]: a LAPACK `dgbtrf`/`dgbtrs`-style banded LU
//!   with partial pivoting, written here;
//! * [`LinearSolverKind::BlockBanded`]: a block LU on the 6x6 node blocks
//!   (partial pivoting inside the diagonal blocks only), checked per call with
//!   a counted fallback to the scalar banded LU.
//!
//! Typical use:
//!
//! ```
//! use quatbeam::linsolve::{LinearSolver, LinearSolverKind, SparsityPattern};
//! # fn main() -> Result<(), quatbeam::linsolve::LinearSolveError> {
//! let pattern = SparsityPattern::from_entries(2, [(0, 0), (0, 1), (1, 0), (1, 1)])?;
//! let mut solver = LinearSolver::new(pattern, LinearSolverKind::Auto)?;
//! // every Newton iteration:
//! solver.zero_values();
//! for (row, col, v) in [(0, 0, 4.0), (0, 1, 1.0), (1, 0, 2.0), (1, 1, 3.0)] {
//!     let k = solver.pattern().index_of(row, col).expect("entry is in the pattern");
//!     solver.values_mut()[k] += v;
//! }
//! solver.factor()?;
//! let mut rhs = [1.0, 2.0];
//! solver.solve_in_place(&mut rhs)?;
//! assert!((4.0 * rhs[0] + rhs[1] - 1.0).abs() < 1e-14);
//! # Ok(())
//! # }
//! ```
//!
//! Everything is single-threaded (`Par::Seq`) and there is no global state.

use crate::math::larger;
use std::fmt;

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::perm::PermRef;
use faer::sparse::linalg::lu::{self as faer_lu, simplicial};
use faer::sparse::linalg::{LuError, SupernodalThreshold};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par};

/// Relative pivot tolerance, per dof: a pivot `u_jj` is rejected as singular
/// when `|u_jj| <= n * PIVOT_RTOL_PER_DOF * max_i |a_ij|` (column `j` of the
/// matrix as assembled). `n * eps` is the rounding level of the LU backward
/// error bound (`|dA| <= ~n eps |L||U|`), so a pivot below it cannot be
/// told apart from an exact zero in double precision.
const PIVOT_RTOL_PER_DOF: f64 = f64::EPSILON;

/// Bytes of band storage above which [`LinearSolverKind::Auto`] never picks
/// the banded solver (a pattern with a long-range coupling, e.g. a closed
/// ring, would otherwise need an almost dense `n x 3n` band).
const AUTO_MAX_BAND_BYTES: usize = 256 << 20;

/// Minimum fraction of the band `n * (kl + ku + 1)` that the pattern must fill
/// for [`LinearSolverKind::Auto`] to pick the banded solver.
const AUTO_MIN_BAND_DENSITY: f64 = 0.2;

// ---------------------------------------------------------------------------
// Errors
// ---------------------------------------------------------------------------

/// Errors of pattern construction, analysis, factorisation and solve.
#[derive(Debug, Clone, PartialEq)]
pub enum LinearSolveError {
    /// An entry `(row, col)` lies outside the `n x n` matrix.
    BadPattern {
        /// row of the offending entry
        row: usize,
        /// column of the offending entry
        col: usize,
        /// matrix dimension
        n: usize,
    },
    /// The matrix dimension is zero.
    EmptySystem,
    /// The symbolic analysis (ordering, storage sizing) failed.
    Symbolic(String),
    /// The numeric factorisation failed for a reason other than singularity
    /// (out of memory, index overflow).
    Numeric(String),
    /// A matrix value is NaN or infinite.
    NonFinite {
        /// position in the CSC values array
        index: usize,
        /// row of the value
        row: usize,
        /// column of the value
        col: usize,
    },
    /// The matrix is singular to working precision: the pivot of `column`
    /// (an original, unpermuted column index) is zero, not finite, or tiny
    /// relative to the largest entry of that column.
    Singular {
        /// column at which elimination broke down
        column: usize,
    },
    /// `solve_in_place` was called without a valid factorisation.
    NotFactored,
    /// The right-hand side does not have `n` entries.
    DimensionMismatch {
        /// expected length (`n`)
        expected: usize,
        /// length that was passed
        found: usize,
    },
}

impl fmt::Display for LinearSolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::BadPattern { row, col, n } => {
                write!(f, "sparsity pattern entry ({row}, {col}) is outside the {n} x {n} matrix")
            }
            Self::EmptySystem => write!(f, "the linear system has no unknowns (n = 0)"),
            Self::Symbolic(msg) => write!(f, "symbolic analysis of the tangent failed: {msg}"),
            Self::Numeric(msg) => write!(f, "numeric LU factorisation failed: {msg}"),
            Self::NonFinite { index, row, col } => write!(
                f,
                "tangent value at ({row}, {col}) (values[{index}]) is NaN or infinite; \
                 check the assembly of that dof pair"
            ),
            Self::Singular { column } => write!(
                f,
                "tangent matrix is singular to working precision at column {column} \
                 (node {}, local dof {}): check boundary conditions / constraints on that dof",
                column / 6,
                column % 6
            ),
            Self::NotFactored => write!(f, "solve requested before a successful factor(); call factor() first"),
            Self::DimensionMismatch { expected, found } => {
                write!(f, "right-hand side has {found} entries but the system has {expected} unknowns")
            }
        }
    }
}

impl std::error::Error for LinearSolveError {}

// ---------------------------------------------------------------------------
// Sparsity pattern
// ---------------------------------------------------------------------------

/// Sparsity pattern of a square `n x n` matrix in compressed sparse column
/// (CSC) form: row indices sorted and unique within each column.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SparsityPattern {
    n: usize,
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
}

impl SparsityPattern {
    /// Builds the pattern of an `n x n` matrix from `(row, col)` pairs.
    /// Duplicates are allowed and merged; order does not matter.
    ///
    /// # Errors
    /// [`LinearSolveError::EmptySystem`] if `n == 0`,
    /// [`LinearSolveError::BadPattern`] for the first entry outside the matrix.
    pub fn from_entries(n: usize, entries: impl IntoIterator<Item = (usize, usize)>) -> Result<Self, LinearSolveError> {
        if n == 0 {
            return Err(LinearSolveError::EmptySystem);
        }
        let entries: Vec<(usize, usize)> = entries.into_iter().collect();
        let mut counts = vec![0usize; n + 1];
        for &(row, col) in &entries {
            if row >= n || col >= n {
                return Err(LinearSolveError::BadPattern { row, col, n });
            }
            counts[col + 1] += 1;
        }
        for j in 0..n {
            counts[j + 1] += counts[j];
        }
        // Bucket by column (counting sort), then sort + dedup each column.
        let mut next = counts.clone();
        let mut rows = vec![0usize; entries.len()];
        for &(row, col) in &entries {
            rows[next[col]] = row;
            next[col] += 1;
        }
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::with_capacity(entries.len());
        col_ptr.push(0);
        for j in 0..n {
            let column = &mut rows[counts[j]..counts[j + 1]];
            column.sort_unstable();
            let start = row_idx.len();
            for &r in column.iter() {
                if row_idx.len() == start || row_idx.last() != Some(&r) {
                    row_idx.push(r);
                }
            }
            col_ptr.push(row_idx.len());
        }
        row_idx.shrink_to_fit();
        Ok(Self { n, col_ptr, row_idx })
    }

    /// Matrix dimension `n`.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Number of stored entries (after merging duplicates).
    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }

    /// Position of `(row, col)` in the values array (CSC order), `None` if the
    /// entry is not in the pattern or out of range.
    pub fn index_of(&self, row: usize, col: usize) -> Option<usize> {
        if col >= self.n {
            return None;
        }
        let start = self.col_ptr[col];
        let rows = &self.row_idx[start..self.col_ptr[col + 1]];
        rows.binary_search(&row).ok().map(|k| start + k)
    }

    /// Lower and upper bandwidth `(kl, ku)`: `kl = max(row - col)`,
    /// `ku = max(col - row)` over the entries (0 for a diagonal pattern).
    pub fn bandwidths(&self) -> (usize, usize) {
        let mut kl = 0;
        let mut ku = 0;
        for j in 0..self.n {
            let rows = self.col_rows(j);
            if let (Some(&first), Some(&last)) = (rows.first(), rows.last()) {
                ku = ku.max(j.saturating_sub(first));
                kl = kl.max(last.saturating_sub(j));
            }
        }
        (kl, ku)
    }

    /// CSC column pointers (`n + 1` entries).
    pub fn col_ptr(&self) -> &[usize] {
        &self.col_ptr
    }

    /// CSC row indices (`nnz` entries, sorted within each column).
    pub fn row_idx(&self) -> &[usize] {
        &self.row_idx
    }

    fn col_rows(&self, j: usize) -> &[usize] {
        &self.row_idx[self.col_ptr[j]..self.col_ptr[j + 1]]
    }
}

// ---------------------------------------------------------------------------
// Solver kind
// ---------------------------------------------------------------------------

/// Which factorisation back-end a [`LinearSolver`] uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LinearSolverKind {
    /// faer's simplicial sparse LU (COLAMD ordering, partial pivoting).
    /// Handles arbitrary patterns (loops, long-range constraints).
    SparseLu,
    /// Banded LU with partial pivoting (LAPACK `dgbtrf` layout, `kl` extra
    /// superdiagonals for fill). Storage `n * (2 kl + ku + 1)`.
    Banded,
    /// Node-block banded LU (`n` divisible by 6): LU on the 6x6 node blocks
    /// without pivoting between blocks (no fill outside the block band), with
    /// partial pivoting inside each diagonal block. Each `factor` checks every
    /// factorised diagonal block (smallest pivot `> 1e-10 *` the block's
    /// largest entry, and the scalar singularity test) and the growth
    /// `max|L| max|U| <= 1e4 max|A|`; if a check fails, that call is redone by
    /// the scalar [`Banded`](Self::Banded) LU (same result and errors as
    /// `Banded`), counted by [`LinearSolver::block_fallbacks`]. Storage: the
    /// block band `n * 6 (bl + bu + 1)` plus the fallback's band.
    BlockBanded,
    /// Choose by the pattern. Rule (resolved in [`LinearSolver::new`]):
    /// `BlockBanded` if `n` is divisible by 6, the pattern is a union of full
    /// 6x6 node blocks (as `Simulation::new` builds it), both bands fit in
    /// 256 MiB and the pattern fills at least 20 % of the block band
    /// (`nnz >= 0.2 * n * 6 (bl + bu + 1)`, `bl`, `bu` the block bandwidths);
    /// otherwise `Banded` if the band storage `n * (2 kl + ku + 1) * 8` bytes is at most
    /// 256 MiB **and** the pattern fills at least 20 % of the band
    /// (`nnz >= 0.2 * n * (kl + ku + 1)`); otherwise `SparseLu`.
    ///
    /// Measured by `cargo bench --bench linsolve` (release build, 2-core
    /// machine; median of 51 repeats of `factor` + `solve_in_place` after 3
    /// warm-ups, random non-symmetric values). Beam chains with 6 dofs/node,
    /// each node coupled to the nodes within `P`; "ring" closes the chain
    /// (first and last node coupled, so `kl = ku = n - 1`):
    ///
    /// ```text
    ///     n  P  ring  band fill  SparseLu [us]  Banded [us]  SparseLu/Banded
    ///    96  2  no        0.793           85.2         15.4     5.55
    ///   384  2  no        0.841          316.6         66.8     4.74
    ///  1536  2  no        0.853         1206.5        288.4     4.18
    ///    96  4  no        0.788          188.6         32.2     5.86
    ///   384  4  no        0.883          920.7        162.2     5.68
    ///  1536  4  no        0.907         4110.1        782.8     5.25
    ///   384  2  yes       0.039          620.3       1005.5     0.62
    /// ```
    ///
    /// Banded wins by 4-6x on every banded chain (band fill >= 0.79; element
    /// chains with interior nodes still fill about half the band), SparseLu
    /// wins once a long-range coupling leaves the band mostly empty (ring,
    /// fill 0.04). The 0.2 threshold sits between the two regimes; the memory
    /// cap keeps a huge, nearly empty band from being allocated. Both kinds
    /// made 0 heap allocations per `factor` + `solve` after warm-up.
    ///
    /// BlockBanded against Banded (docs/benchmarks.md, "Node-block LU"): on the
    /// S3 tangents, factorisation 2.2-2.4x faster (8 el. P2: 19.4 -> 8.5 us,
    /// 8 el. P4: 73.3 -> 30.2 us, 32 el. P2: 81.7 -> 36.8 us), solve 1.6-1.9x;
    /// on the synthetic chains above (no zero blocks) 1.3-1.6x, except random
    /// matrices that fail the growth check (n = 1536, P = 4: every call falls
    /// back, 0.8x). 0 heap allocations per `factor` + `solve` after warm-up.
    Auto,
}

impl LinearSolverKind {
    /// Resolves `Auto` for `pattern` (see [`LinearSolverKind::Auto`]);
    /// other kinds are returned unchanged.
    pub fn resolve(self, pattern: &SparsityPattern) -> Self {
        match self {
            Self::Auto => {
                let n = pattern.n();
                if let Some((bl, bu, true)) = block_structure(pattern) {
                    let w = bl + bu + 1;
                    let band_entries = n as f64 * (NB * w) as f64;
                    // block band + the scalar fallback's band
                    let (kl, ku) = pattern.bandwidths();
                    let bytes = n.saturating_mul(NB * w + 2 * kl + ku + 1).saturating_mul(std::mem::size_of::<f64>());
                    if bytes <= AUTO_MAX_BAND_BYTES && pattern.nnz() as f64 >= AUTO_MIN_BAND_DENSITY * band_entries {
                        return Self::BlockBanded;
                    }
                }
                let (kl, ku) = pattern.bandwidths();
                let band_bytes = n.saturating_mul(2 * kl + ku + 1).saturating_mul(std::mem::size_of::<f64>());
                let band_entries = n as f64 * (kl + ku + 1) as f64;
                if band_bytes <= AUTO_MAX_BAND_BYTES && pattern.nnz() as f64 >= AUTO_MIN_BAND_DENSITY * band_entries {
                    Self::Banded
                } else {
                    Self::SparseLu
                }
            }
            other => other,
        }
    }
}

// ---------------------------------------------------------------------------
// Banded LU back-end
// ---------------------------------------------------------------------------

/// LAPACK-style band storage: `A(i, j)` lives at `ab[j * ldab + kv + i - j]`
/// with `kv = kl + ku`, `ldab = 2 kl + ku + 1`; rows `0..kl` of each column
/// hold the fill produced by row interchanges.
#[derive(Debug, Clone)]
struct BandedLu {
    n: usize,
    kl: usize,
    ku: usize,
    ldab: usize,
    /// band storage, `n * ldab` (empty until first use in a lazy clone)
    ab: Vec<f64>,
    /// pivot rows, `ipiv[j]` = row swapped with `j` at step `j`
    ipiv: Vec<usize>,
    /// CSC values position -> band storage position
    map: Vec<usize>,
}

impl BandedLu {
    fn new(pattern: &SparsityPattern) -> Result<Self, LinearSolveError> {
        let n = pattern.n();
        let (kl, ku) = pattern.bandwidths();
        let ldab = 2 * kl + ku + 1;
        let kv = kl + ku;
        let len = n.checked_mul(ldab).ok_or_else(|| LinearSolveError::Symbolic("band storage size overflows".into()))?;
        let mut map = Vec::with_capacity(pattern.nnz());
        for j in 0..n {
            for &i in pattern.col_rows(j) {
                // i - j in [-ku, kl] by definition of the bandwidths.
                map.push(j * ldab + kv + i - j);
            }
        }
        let mut this = Self { n, kl, ku, ldab, ab: Vec::new(), ipiv: Vec::new(), map };
        this.allocate(len)?;
        Ok(this)
    }

    fn allocate(&mut self, len: usize) -> Result<(), LinearSolveError> {
        let oom = |what: &str, count: usize| {
            LinearSolveError::Symbolic(format!("cannot allocate {what} ({count} entries) for the banded solver"))
        };
        self.ab.try_reserve_exact(len).map_err(|_| oom("band storage", len))?;
        self.ab.resize(len, 0.0);
        self.ipiv.try_reserve_exact(self.n).map_err(|_| oom("pivot array", self.n))?;
        self.ipiv.resize(self.n, 0);
        Ok(())
    }

    /// Structure-only copy (no numeric buffers), for lazy clones.
    fn clone_structure(&self) -> Self {
        Self { n: self.n, kl: self.kl, ku: self.ku, ldab: self.ldab, ab: Vec::new(), ipiv: Vec::new(), map: self.map.clone() }
    }

    /// Unblocked `dgbtf2`. `col_scale[j]` is `max_i |a_ij|`.
    fn factor(&mut self, values: &[f64], col_scale: &[f64]) -> Result<(), LinearSolveError> {
        let (n, kl, ku, ldab) = (self.n, self.kl, self.ku, self.ldab);
        let kv = kl + ku;
        if self.ab.len() != n * ldab {
            // only in a clone made without numeric buffers
            self.allocate(n * ldab)?;
        }
        let ab = &mut self.ab[..];
        ab.fill(0.0);
        for (&pos, &v) in self.map.iter().zip(values) {
            ab[pos] = v;
        }
        let tol = n as f64 * PIVOT_RTOL_PER_DOF;
        // ju: last column touched by the row interchanges so far
        let mut ju = 0usize;
        for (j, &scale) in col_scale.iter().enumerate().take(n) {
            let km = kl.min(n - 1 - j);
            let cj = j * ldab + kv; // position of A(j, j)
            let mut jp = 0usize;
            let mut best = ab[cj].abs();
            for t in 1..=km {
                let v = ab[cj + t].abs();
                if v > best {
                    best = v;
                    jp = t;
                }
            }
            self.ipiv[j] = j + jp;
            let piv = ab[cj + jp];
            if !(piv.is_finite() && piv.abs() > tol * scale) {
                return Err(LinearSolveError::Singular { column: j });
            }
            ju = ju.max((j + ku + jp).min(n - 1));
            if jp != 0 {
                for c in j..=ju {
                    let base = c * ldab + kv - (c - j); // A(j, c)
                    ab.swap(base, base + jp);
                }
            }
            if km > 0 {
                let inv = 1.0 / piv;
                for l in &mut ab[cj + 1..=cj + km] {
                    *l *= inv;
                }
                if ju > j {
                    let (left, right) = ab.split_at_mut((j + 1) * ldab);
                    let lcol = &left[cj + 1..=cj + km];
                    for c in j + 1..=ju {
                        // A(j, c) inside `right`; c - j <= kv so no underflow
                        let u_pos = (c - j - 1) * ldab + kv - (c - j);
                        let u = right[u_pos];
                        if u != 0.0 {
                            let dst = &mut right[u_pos + 1..=u_pos + km];
                            for (d, &l) in dst.iter_mut().zip(lcol) {
                                *d -= l * u;
                            }
                        }
                    }
                }
            }
        }
        Ok(())
    }

    /// `dgbtrs` (no transpose) with the factors of the last `factor`.
    fn solve(&self, b: &mut [f64]) {
        let (n, kl, ldab) = (self.n, self.kl, self.ldab);
        let kv = kl + self.ku;
        let ab = &self.ab[..];
        if kl > 0 {
            for j in 0..n.saturating_sub(1) {
                let lm = kl.min(n - 1 - j);
                let p = self.ipiv[j];
                if p != j {
                    b.swap(p, j);
                }
                let bj = b[j];
                if bj != 0.0 {
                    let cj = j * ldab + kv;
                    for (bi, &l) in b[j + 1..=j + lm].iter_mut().zip(&ab[cj + 1..=cj + lm]) {
                        *bi -= l * bj;
                    }
                }
            }
        }
        for j in (0..n).rev() {
            let cj = j * ldab + kv;
            let bj = b[j] / ab[cj];
            b[j] = bj;
            if bj != 0.0 {
                let cnt = j.min(kv);
                for (bi, &u) in b[j - cnt..j].iter_mut().zip(&ab[cj - cnt..cj]) {
                    *bi -= u * bj;
                }
            }
        }
    }
}

// ---------------------------------------------------------------------------
// Node-block banded LU back-end
// ---------------------------------------------------------------------------

/// Block size of [`LinearSolverKind::BlockBanded`]: the 6 dofs of a node.
const NB: usize = 6;

/// A dense `6 x 6` block, column-major: entry `(r, c)` at `c * 6 + r`.
type Block = [f64; NB * NB];

/// Smallest accepted `|u_cc| / max |D|` of a factorised diagonal block `D`
/// (after the Schur-complement updates). Below it the block is numerically
/// close to singular, its inverse factors would be large and inaccurate, and
/// the scalar banded LU (pivoting across blocks) takes over.
const BLOCK_PIVOT_RTOL: f64 = 1e-10;

/// Largest accepted growth `max|L| * max|U| / max|A|` of the block LU (over
/// all computed factor blocks; `max|L| >= 1` because the diagonal blocks are
/// unit lower triangular). The LU backward error is bounded by
/// `~ c w eps |L| |U|` (`w` = blocks per block row), so the growth multiplies
/// the relative backward error of the solve: with the bound `1e4` it stays
/// below `~ 1e4 * 30 * eps ~ 1e-10` in the worst case. The tangents of S1, S2
/// and S3 in `tests/block_lu.rs` pass it without fallback and solve to
/// relative residuals <= 1e-12 with forward errors at the `n eps kappa` level,
/// like the scalar LU with partial pivoting. Beyond the bound the call falls
/// back to the scalar banded LU.
const BLOCK_GROWTH_MAX: f64 = 1e4;

/// Block structure of a pattern: `(block lower bandwidth, block upper
/// bandwidth, whether every touched 6x6 block is full)`, `None` if `n` is not
/// a multiple of 6.
fn block_structure(pattern: &SparsityPattern) -> Option<(usize, usize, bool)> {
    let n = pattern.n();
    if !n.is_multiple_of(NB) {
        return None;
    }
    let (mut bl, mut bu) = (0usize, 0usize);
    let mut full = true;
    for bj in 0..n / NB {
        // rows of the 6 columns of block column bj must be the same union of
        // full row blocks
        let first = pattern.col_rows(NB * bj);
        for c in 0..NB {
            let rows = pattern.col_rows(NB * bj + c);
            if rows != first {
                full = false;
            }
            for &i in rows {
                let bi = i / NB;
                bl = bl.max(bi.saturating_sub(bj));
                bu = bu.max(bj.saturating_sub(bi));
            }
        }
        if !first.len().is_multiple_of(NB) {
            full = false;
        } else {
            for chunk in first.chunks_exact(NB) {
                if chunk[0] % NB != 0 || chunk[NB - 1] != chunk[0] + NB - 1 {
                    full = false;
                }
            }
        }
    }
    Some((bl, bu, full))
}

// The 6x6 kernels below run their triangular loops over the full 0..6 range with the
// triangle as a condition (`if r > c`): the trip counts are then constants, so the compiler
// unrolls the loops completely, folds the conditions and keeps the lanes in registers, with
// no loop counters or bounds checks left. Each entry sees the same operations in the same
// order as in the plain triangular loops, so the factors are bit for bit those of LAPACK's
// unblocked order (`dgetf2`, `dtrsm`, `dgemm` on 6x6 blocks).

/// LU with partial pivoting of a 6x6 block in place (`L` unit lower, `U`
/// upper, LAPACK `ipiv` convention: row `c` was swapped with `piv[c] >= c`).
/// Returns the smallest `|u_cc|`, or `None` at a zero / non-finite pivot.
#[inline(always)]
fn lu6(d: &mut Block, piv: &mut [u8; NB]) -> Option<f64> {
    // one column at a time with the column as a constant (the loop over the columns is not
    // unrolled otherwise, and then neither are the loops whose range depends on it)
    let mut min_piv = f64::INFINITY;
    lu6_column::<0>(d, piv, &mut min_piv)?;
    lu6_column::<1>(d, piv, &mut min_piv)?;
    lu6_column::<2>(d, piv, &mut min_piv)?;
    lu6_column::<3>(d, piv, &mut min_piv)?;
    lu6_column::<4>(d, piv, &mut min_piv)?;
    lu6_column::<5>(d, piv, &mut min_piv)?;
    Some(min_piv)
}

/// Column `C` of [`lu6`]: the pivot search and row swap, the multipliers and the update of
/// the columns right of it; `None` at a zero / non-finite pivot.
#[inline(always)]
fn lu6_column<const C: usize>(d: &mut Block, piv: &mut [u8; NB], min_piv: &mut f64) -> Option<()> {
    let c = C;
    let mut p = c;
    let mut best = d[c * NB + c].abs();
    for r in 0..NB {
        if r > c {
            let v = d[c * NB + r].abs();
            if v > best {
                best = v;
                p = r;
            }
        }
    }
    piv[c] = p as u8;
    if p != c {
        for cc in 0..NB {
            d.swap(cc * NB + c, cc * NB + p);
        }
    }
    let pivot = d[c * NB + c];
    // finite and nonzero, as two comparisons of |pivot| (false for a NaN)
    let a = pivot.abs();
    if !(a > 0.0 && a < f64::INFINITY) {
        return None;
    }
    // neither is NaN: the plain comparison is `f64::min`
    *min_piv = if a < *min_piv { a } else { *min_piv };
    let inv = 1.0 / pivot;
    for r in 0..NB {
        if r > c {
            d[c * NB + r] *= inv;
        }
    }
    for cc in 0..NB {
        if cc > c {
            let u = d[cc * NB + c];
            for r in 0..NB {
                if r > c {
                    d[cc * NB + r] -= d[c * NB + r] * u;
                }
            }
        }
    }
    Some(())
}

/// `x <- L^{-1} P x` for `K` columns side by side (`x[r][j]`: row `r` of column `j`), with the
/// unit lower factor and row pivots of a factorised diagonal block: per entry the same
/// operations in the same order for every `K` (two columns are one 2-lane update per row).
#[inline(always)]
fn lower_solve_columns<const K: usize>(lu: &Block, piv: &[u8; NB], x: &mut [[f64; K]; NB]) {
    for (c, &p) in piv.iter().enumerate() {
        if p as usize != c {
            x.swap(c, p as usize);
        }
    }
    for m in 0..NB {
        let xm = x[m];
        for r in 0..NB {
            if r > m {
                let l = lu[m * NB + r];
                for j in 0..K {
                    x[r][j] -= l * xm[j];
                }
            }
        }
    }
}

/// The row pivots of a diagonal block that swap no row.
const NO_SWAP: [u8; NB] = [0, 1, 2, 3, 4, 5];

/// `x <- L^{-1} P x` for one 6-vector: per entry the operations of [`lower_solve_columns`] in
/// its order (the row swaps, then `x_r -= l_rm x_m` for `m` ascending), the pivots tested in one
/// comparison (a block whose factorisation swapped no row is the common case).
#[inline(always)]
fn lower_solve6(lu: &Block, piv: &[u8; NB], x: &mut [f64; NB]) {
    if *piv != NO_SWAP {
        for (c, &p) in piv.iter().enumerate() {
            if p as usize != c {
                x.swap(c, p as usize);
            }
        }
    }
    let mut y = *x;
    for m in 0..NB {
        let ym = y[m];
        for r in 0..NB {
            if r > m {
                y[r] -= lu[m * NB + r] * ym;
            }
        }
    }
    *x = y;
}

/// `b <- L^{-1} P b` for the six columns of a block (`U_kj = L_k^{-1} P_k A_kj` of the block
/// LU), two columns at a time ([`lower_solve_columns`] with two: six vector registers per pair).
#[inline(always)]
fn lower_solve6_block(lu: &Block, piv: &[u8; NB], b: &mut Block) {
    for c in (0..NB).step_by(2) {
        let mut x: [[f64; 2]; NB] = std::array::from_fn(|r| [b[c * NB + r], b[(c + 1) * NB + r]]);
        lower_solve_columns(lu, piv, &mut x);
        for (r, x) in x.iter().enumerate() {
            b[c * NB + r] = x[0];
            b[(c + 1) * NB + r] = x[1];
        }
    }
}

/// `l <- l U^{-1}` for a block `l` (`L_ik = A_ik U_k^{-1}` of the block LU), with the upper
/// factor of a factorised diagonal block, column by column, two rows at a time (a row pair of
/// all six columns is six vector registers); per entry the same operations in the same order.
#[inline(always)]
fn upper_solve6_right(u: &Block, l: &mut Block) {
    let inv: [f64; NB] = std::array::from_fn(|c| 1.0 / u[c * NB + c]);
    for r in (0..NB).step_by(2) {
        let mut x: [[f64; 2]; NB] = std::array::from_fn(|c| [l[c * NB + r], l[c * NB + r + 1]]);
        for c in 0..NB {
            for m in 0..NB {
                if m < c {
                    let umc = u[c * NB + m];
                    let xm = x[m];
                    for j in 0..2 {
                        x[c][j] -= xm[j] * umc;
                    }
                }
            }
            for v in &mut x[c] {
                *v *= inv[c];
            }
        }
        for (c, x) in x.iter().enumerate() {
            l[c * NB + r] = x[0];
            l[c * NB + r + 1] = x[1];
        }
    }
}

/// `x <- U^{-1} x` for one 6-vector: `x_m /= u_mm`, then `x_r -= u_rm x_m` for the rows above,
/// for `m` descending.
#[inline(always)]
fn upper_solve6(lu: &Block, x: &mut [f64; NB]) {
    for m in (0..NB).rev() {
        let xm = x[m] / lu[m * NB + m];
        x[m] = xm;
        for r in 0..NB {
            if r < m {
                x[r] -= lu[m * NB + r] * xm;
            }
        }
    }
}

/// A 6-vector as three row pairs (one vector register each).
#[inline(always)]
fn pairs6(x: &[f64; NB]) -> [[f64; 2]; NB / 2] {
    std::array::from_fn(|i| [x[2 * i], x[2 * i + 1]])
}

/// The 6-vector of three row pairs.
#[inline(always)]
fn unpairs6(q: &[[f64; 2]; NB / 2]) -> [f64; NB] {
    std::array::from_fn(|r| q[r / 2][r % 2])
}

/// `x -= a y` for a 6x6 block `a` and 6-vectors, `x` as three row pairs (the off-diagonal blocks
/// of the substitutions): `x_r -= a_rm y_m` for `m` ascending.
#[inline(always)]
fn gemv6_sub(x: &mut [[f64; 2]; NB / 2], a: &Block, y: &[f64; NB]) {
    for m in 0..NB {
        for (i, x) in x.iter_mut().enumerate() {
            for (j, v) in x.iter_mut().enumerate() {
                *v -= a[m * NB + 2 * i + j] * y[m];
            }
        }
    }
}

/// [`gemv6_sub`] on a 6-vector in memory.
#[inline(always)]
fn gemv6_sub_mem(x: &mut [f64; NB], a: &Block, y: &[f64; NB]) {
    let mut r = pairs6(x);
    gemv6_sub(&mut r, a, y);
    *x = unpairs6(&r);
}

/// `c -= a * b` for 6x6 column-major blocks.
#[inline(always)]
fn gemm6_sub(c: &mut Block, a: &Block, b: &Block) {
    for j in 0..NB {
        for m in 0..NB {
            let bmj = b[j * NB + m];
            for r in 0..NB {
                c[j * NB + r] -= a[m * NB + r] * bmj;
            }
        }
    }
}

/// Largest `|b_ij|` of a block (NaN entries ignored, as by the `a > m` comparison), in
/// six lanes (one per row) so that the compiler keeps them in vector registers.
#[inline(always)]
fn amax6(b: &Block) -> f64 {
    // lanes of row pairs (the compiler keeps each pair in one vector register); a maximum is
    // exact, so the order in which the lanes are combined does not matter
    let mut lane = [[0.0f64; 2]; NB / 2];
    for c in 0..NB {
        for (p, l) in lane.iter_mut().enumerate() {
            for (j, l) in l.iter_mut().enumerate() {
                let a = b[c * NB + 2 * p + j].abs();
                *l = if a > *l { a } else { *l };
            }
        }
    }
    let mut m = lane[0];
    for l in &lane[1..] {
        for j in 0..2 {
            m[j] = if l[j] > m[j] { l[j] } else { m[j] };
        }
    }
    if m[1] > m[0] {
        m[1]
    } else {
        m[0]
    }
}

/// Block LU on the 6x6 node blocks of a block-banded matrix: no pivoting
/// between blocks (so no fill outside the block band), partial pivoting inside
/// each diagonal block. Checked per call (pivots of the diagonal blocks,
/// growth of the factors); a call that fails a check is redone by the scalar
/// [`BandedLu`] with partial pivoting, counted in `fallbacks`.
#[derive(Debug, Clone)]
struct BlockBandedLu {
    nb: usize,
    bl: usize,
    bu: usize,
    /// blocks per block row, `bl + bu + 1`
    w: usize,
    /// block `(I, J)` at `I * w + J + bl - I` (empty in a lazy clone)
    blocks: Vec<Block>,
    /// the matrix itself in the same block layout when the caller assembles into blocks
    /// ([`LinearSolver::blocks_mut`]; empty until then): its pattern blocks are the input of
    /// `factor`, the others stay zero
    mat: Vec<Block>,
    /// per band block: a block of the pattern (touched by the matrix)
    pat: Vec<bool>,
    /// row pivots of diagonal block `I`
    piv: Vec<[u8; NB]>,
    /// CSC values position -> flat position `block * 36 + c * 6 + r`
    map: Vec<usize>,
    /// per band block: structurally nonzero in the factors (pattern plus the
    /// fill of the block elimination); the others stay exactly zero and are
    /// skipped
    nz: Vec<bool>,
    /// the nonzero off-diagonal blocks of the substitutions (boxed: the enum of the back-ends
    /// stays small)
    subst: Box<Substitutions>,
    scalar: BandedLu,
    /// whether the last successful `factor` used `scalar`
    use_scalar: bool,
    /// number of `factor` calls that fell back to `scalar`
    fallbacks: u64,
}

/// The nonzero off-diagonal blocks (`nz`) of [`BlockBandedLu::solve`]: forward per block
/// column `k` the blocks `L_ik` as `(block, i)`, `i` ascending, at
/// `fwd[fwd_ptr[k]..fwd_ptr[k + 1]]`; backward per block row `k` the blocks `U_kj` as
/// `(block, j)`, `j` ascending, at `bwd[bwd_ptr[k]..bwd_ptr[k + 1]]`.
#[derive(Debug, Clone)]
struct Substitutions {
    fwd: Vec<(usize, usize)>,
    fwd_ptr: Vec<usize>,
    bwd: Vec<(usize, usize)>,
    bwd_ptr: Vec<usize>,
}

impl BlockBandedLu {
    fn new(pattern: &SparsityPattern) -> Result<Self, LinearSolveError> {
        let n = pattern.n();
        let Some((bl, bu, _)) = block_structure(pattern) else {
            return Err(LinearSolveError::Symbolic(format!("BlockBanded needs n divisible by {NB}, got n = {n}")));
        };
        let nb = n / NB;
        let w = bl + bu + 1;
        let mut map = Vec::with_capacity(pattern.nnz());
        let mut nz = vec![false; nb * w];
        let mut pat = vec![false; nb * w];
        for j in 0..n {
            let (bj, c) = (j / NB, j % NB);
            for &i in pattern.col_rows(j) {
                let (bi, r) = (i / NB, i % NB);
                // bj + bl - bi >= 0 and < w by definition of bl, bu
                let blk = bi * w + bj + bl - bi;
                nz[blk] = true;
                pat[blk] = true;
                map.push(blk * NB * NB + c * NB + r);
            }
        }
        // symbolic block elimination: the fill of L_ik U_kj
        for k in 0..nb {
            for i in k + 1..=(k + bl).min(nb - 1) {
                if nz[i * w + k + bl - i] {
                    for j in k + 1..=(k + bu).min(nb - 1) {
                        if nz[k * w + j + bl - k] {
                            nz[i * w + j + bl - i] = true;
                        }
                    }
                }
            }
        }
        let (mut fwd, mut fwd_ptr, mut bwd, mut bwd_ptr) = (Vec::new(), vec![0], Vec::new(), vec![0]);
        for k in 0..nb {
            // column k of the block L: L_ik below the diagonal
            for i in k + 1..=(k + bl).min(nb - 1) {
                let slot = i * w + k + bl - i;
                if nz[slot] {
                    fwd.push((slot, i));
                }
            }
            fwd_ptr.push(fwd.len());
            for j in k + 1..=(k + bu).min(nb - 1) {
                let slot = k * w + j + bl - k;
                if nz[slot] {
                    bwd.push((slot, j));
                }
            }
            bwd_ptr.push(bwd.len());
        }
        let mut this = Self {
            nb,
            bl,
            bu,
            w,
            blocks: Vec::new(),
            mat: Vec::new(),
            pat,
            piv: Vec::new(),
            map,
            nz,
            subst: Box::new(Substitutions { fwd, fwd_ptr, bwd, bwd_ptr }),
            scalar: BandedLu::new(pattern)?,
            use_scalar: false,
            fallbacks: 0,
        };
        this.allocate()?;
        Ok(this)
    }

    fn allocate(&mut self) -> Result<(), LinearSolveError> {
        let len = self.nb.checked_mul(self.w).ok_or_else(|| LinearSolveError::Symbolic("block band size overflows".into()))?;
        self.blocks
            .try_reserve_exact(len)
            .map_err(|_| LinearSolveError::Symbolic(format!("cannot allocate block band storage ({len} blocks)")))?;
        self.blocks.resize(len, [0.0; NB * NB]);
        self.piv
            .try_reserve_exact(self.nb)
            .map_err(|_| LinearSolveError::Symbolic("cannot allocate block pivot array".into()))?;
        self.piv.resize(self.nb, [0; NB]);
        Ok(())
    }

    fn clone_structure(&self) -> Self {
        Self {
            nb: self.nb,
            bl: self.bl,
            bu: self.bu,
            w: self.w,
            blocks: Vec::new(),
            mat: self.mat.clone(),
            pat: self.pat.clone(),
            piv: Vec::new(),
            map: self.map.clone(),
            nz: self.nz.clone(),
            subst: self.subst.clone(),
            scalar: self.scalar.clone_structure(),
            use_scalar: false,
            fallbacks: self.fallbacks,
        }
    }

    fn factor(&mut self, values: &[f64], col_scale: &[f64]) -> Result<(), LinearSolveError> {
        if self.blocks.len() != self.nb * self.w {
            self.allocate()?;
        }
        self.load_csc(values);
        if self.factor_blocks(col_scale) {
            self.use_scalar = false;
            Ok(())
        } else {
            self.fallbacks += 1;
            self.use_scalar = true;
            self.scalar.factor(values, col_scale)
        }
    }

    /// The matrix storage of [`LinearSolver::blocks_mut`], allocated (zero) on first use.
    fn mat_mut(&mut self) -> Result<&mut [Block], LinearSolveError> {
        if self.mat.len() != self.nb * self.w {
            let len = self.nb * self.w;
            self.mat
                .try_reserve_exact(len)
                .map_err(|_| LinearSolveError::Symbolic(format!("cannot allocate block matrix storage ({len} blocks)")))?;
            self.mat.resize(len, [0.0; NB * NB]);
        }
        Ok(&mut self.mat)
    }

    /// Zeroes the pattern blocks of the block matrix.
    fn zero_mat(&mut self) -> Result<(), LinearSolveError> {
        self.mat_mut()?;
        for (b, _) in self.mat.iter_mut().zip(&self.pat).filter(|(_, &p)| p) {
            *b = [0.0; NB * NB];
        }
        Ok(())
    }

    /// The block matrix in CSC order (`values`, the pattern's `nnz` entries).
    fn mat_to_csc(&self, values: &mut [f64]) {
        let flat = self.mat.as_flattened();
        for (v, &pos) in values.iter_mut().zip(&self.map) {
            *v = flat[pos];
        }
    }

    /// The CSC values into the block matrix (its pattern blocks zeroed first).
    fn csc_to_mat(&mut self, values: &[f64]) -> Result<(), LinearSolveError> {
        self.zero_mat()?;
        let flat = self.mat.as_flattened_mut();
        for (&pos, &v) in self.map.iter().zip(values) {
            flat[pos] = v;
        }
        Ok(())
    }

    /// The block matrix into the factor storage, in one pass per block column: its pattern
    /// blocks copied, the fill blocks zeroed, the column maxima (docs of
    /// [`LinearSolver::factor`]) into `col_scale`; `false` if an entry is not finite.
    fn load_mat(&mut self, col_scale: &mut [f64]) -> bool {
        let (nb, bl, bu, w) = (self.nb, self.bl, self.bu, self.w);
        // sums of |a_ij| of the even and of the odd rows (two lanes): NaN and infinities stick in
        // a sum, so finite sums prove every entry finite (an overflow of finite entries is
        // rechecked below)
        let mut sum = [0.0f64; 2];
        for bj in 0..nb {
            // per column of the block column the largest |a_ij| of its even and of its odd rows
            // (two lanes, one vector register per column), reduced to the column maxima at the
            // end (a maximum is exact: the order does not matter)
            let mut lane = [[0.0f64; 2]; NB];
            for bi in bj.saturating_sub(bu)..=(bj + bl).min(nb - 1) {
                let k = bi * w + bj + bl - bi;
                if self.pat[k] {
                    let (src, dst) = (&self.mat[k], &mut self.blocks[k]);
                    // one row pair of one column at a time (one vector register)
                    for (c, lane) in lane.iter_mut().enumerate() {
                        for p in 0..NB / 2 {
                            let i = c * NB + 2 * p;
                            let v = [src[i], src[i + 1]];
                            dst[i..i + 2].copy_from_slice(&v);
                            for j in 0..2 {
                                let a = v[j].abs();
                                lane[j] = if a > lane[j] { a } else { lane[j] };
                                sum[j] += a;
                            }
                        }
                    }
                } else if self.nz[k] {
                    self.blocks[k] = [0.0; NB * NB];
                }
            }
            for (s, l) in col_scale[NB * bj..NB * bj + NB].iter_mut().zip(&lane) {
                *s = if l[1] > l[0] { l[1] } else { l[0] };
            }
        }
        sum.iter().all(|s| s.is_finite()) || self.mat.iter().zip(&self.pat).all(|(b, &p)| !p || b.iter().all(|v| v.is_finite()))
    }

    /// `factor` of the block matrix ([`LinearSolver::blocks_mut`]); `values` and `col_scale`
    /// are the solver's buffers (the CSC copy is made only for the scalar fallback).
    fn factor_mat(
        &mut self,
        values: &mut [f64],
        col_scale: &mut [f64],
        pattern: &SparsityPattern,
    ) -> Result<(), LinearSolveError> {
        if self.blocks.len() != self.nb * self.w {
            self.allocate()?;
        }
        if self.mat.len() != self.nb * self.w {
            self.mat_mut()?;
        }
        if !self.load_mat(col_scale) {
            self.mat_to_csc(values);
            return Err(first_non_finite(pattern, values));
        }
        if self.factor_blocks(col_scale) {
            self.use_scalar = false;
            Ok(())
        } else {
            self.fallbacks += 1;
            self.use_scalar = true;
            self.mat_to_csc(values);
            self.scalar.factor(values, col_scale)
        }
    }

    /// Zeroes the structurally nonzero blocks and scatters the CSC values into them.
    fn load_csc(&mut self, values: &[f64]) {
        let nz = &self.nz[..];
        let blocks = &mut self.blocks[..];
        // only the structurally nonzero blocks: the others were zeroed when allocated and are
        // never written
        for (b, _) in blocks.iter_mut().zip(nz).filter(|(_, &z)| z) {
            *b = [0.0; NB * NB];
        }
        let flat = blocks.as_flattened_mut();
        for (&pos, &v) in self.map.iter().zip(values) {
            flat[pos] = v;
        }
    }

    /// The block LU; `false` if a safety check failed (factors unusable).
    // the negated comparisons are deliberate: a NaN must fail every check
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    fn factor_blocks(&mut self, col_scale: &[f64]) -> bool {
        let (nb, bl, bu, w) = (self.nb, self.bl, self.bu, self.w);
        let nz = &self.nz[..];
        let blocks = &mut self.blocks[..];
        // the column maxima are never NaN: the plain comparison is `f64::max`
        let a_max = col_scale.iter().fold(0.0f64, |m, &v| if v > m { v } else { m });
        if !(a_max > 0.0) {
            return false;
        }
        let sing_tol = (NB * nb) as f64 * PIVOT_RTOL_PER_DOF;
        let mut l_max = 1.0f64;
        let mut u_max = 0.0f64;
        for k in 0..nb {
            let dk = k * w + bl;
            let d_max = amax6(&blocks[dk]);
            let Some(min_piv) = lu6(&mut blocks[dk], &mut self.piv[k]) else {
                return false;
            };
            if !(min_piv > BLOCK_PIVOT_RTOL * d_max) {
                return false;
            }
            // the singularity test of the scalar LU, per column of the block
            for c in 0..NB {
                if !(blocks[dk][c * NB + c].abs() > sing_tol * col_scale[NB * k + c]) {
                    return false;
                }
            }
            // amax6 is never NaN: `max_nn` is `f64::max`
            u_max = larger(u_max, amax6(&blocks[dk]));
            let diag = blocks[dk];
            let piv = self.piv[k];
            let jend = (k + bu).min(nb - 1);
            let iend = (k + bl).min(nb - 1);
            // U_kj = L_k^{-1} P_k A_kj
            for j in k + 1..=jend {
                if !nz[k * w + j + bl - k] {
                    continue;
                }
                let b = &mut blocks[k * w + j + bl - k];
                lower_solve6_block(&diag, &piv, b);
                u_max = larger(u_max, amax6(b));
            }
            if iend == k {
                continue;
            }
            let (top, bottom) = blocks.split_at_mut((k + 1) * w);
            for i in k + 1..=iend {
                if !nz[i * w + k + bl - i] {
                    continue;
                }
                let row = &mut bottom[(i - k - 1) * w..(i - k) * w];
                // L_ik = A_ik U_k^{-1}, column by column
                let lik = &mut row[k + bl - i];
                upper_solve6_right(&diag, lik);
                l_max = larger(l_max, amax6(lik));
                let lik = *lik;
                for j in k + 1..=jend {
                    if nz[k * w + j + bl - k] {
                        gemm6_sub(&mut row[j + bl - i], &lik, &top[k * w + j + bl - k]);
                    }
                }
            }
            if !(l_max * u_max <= BLOCK_GROWTH_MAX * a_max) {
                return false;
            }
        }
        true
    }

    fn solve(&self, b: &mut [f64]) {
        if self.use_scalar {
            self.scalar.solve(b);
            return;
        }
        let (bl, w) = (self.bl, self.w);
        let blocks = &self.blocks[..];
        let Substitutions { fwd, fwd_ptr, bwd, bwd_ptr } = &*self.subst;
        let (xs, _) = b.as_chunks_mut::<NB>();
        // forward: y_k = L_k^{-1} P_k (b_k - sum_{i<k} L_ki y_i), column by column: once y_k is
        // known, b_i -= L_ik y_k for the rows below (each b_i still sees its terms in the order
        // of the sum, k ascending, and y_k is loaded once for all of them)
        for (k, range) in fwd_ptr.windows(2).enumerate() {
            lower_solve6(&blocks[k * w + bl], &self.piv[k], &mut xs[k]);
            let y = xs[k];
            for &(slot, i) in &fwd[range[0]..range[1]] {
                gemv6_sub_mem(&mut xs[i], &blocks[slot], &y);
            }
        }
        // backward: x_k = U_k^{-1} (y_k - sum_{j>k} U_kj x_j), j ascending
        for (k, range) in bwd_ptr.windows(2).enumerate().rev() {
            let (head, tail) = xs.split_at_mut(k + 1);
            let [.., xk] = head else { return };
            for &(slot, j) in &bwd[range[0]..range[1]] {
                gemv6_sub_mem(xk, &blocks[slot], &tail[j - k - 1]);
            }
            upper_solve6(&blocks[k * w + bl], xk);
        }
    }
}

// ---------------------------------------------------------------------------
// Sparse LU back-end (faer)
// ---------------------------------------------------------------------------

/// faer simplicial LU. The symbolic analysis (COLAMD column ordering) is done
/// once; each `factor` runs only `factorize_simplicial_numeric_lu`.
///
/// The simplicial variant is forced (rather than faer's automatic
/// simplicial/supernodal choice) because (a) its `U` factor is accessible, so
/// the pivots can be checked against the column scale, and (b) its numeric
/// phase reuses its `L`/`U` vectors: they only grow (amortised), so after the
/// first factorisation on a pattern it allocates only if partial pivoting
/// produces more fill than any earlier factorisation did. faer's supernodal
/// numeric LU allocates per-supernode work vectors on every call, unavoidably.
/// (Measured on the beam chains of [`LinearSolverKind::Auto`], with diagonally
/// dominant values: faer's supernodal LU is 1.4x-3.8x faster than the
/// simplicial one, but still slower than [`LinearSolverKind::Banded`].)
/// All scratch comes from one `MemBuffer` sized in `new` for both the numeric
/// factorisation and the solve, so `solve_in_place` never allocates.
struct SparseLuBackend {
    symbolic: faer_lu::SymbolicLu<usize>,
    numeric: simplicial::SimplicialLu<usize, f64>,
    row_perm_fwd: Vec<usize>,
    row_perm_inv: Vec<usize>,
    scratch_req: StackReq,
    /// `None` only in a clone before its first use (MemBuffer is not Clone).
    scratch: Option<MemBuffer>,
}

impl SparseLuBackend {
    fn new(pattern: &SparsityPattern) -> Result<Self, LinearSolveError> {
        let n = pattern.n();
        let sym = SymbolicSparseColMatRef::new_checked(n, n, &pattern.col_ptr, None, &pattern.row_idx);
        let params = faer_lu::LuSymbolicParams {
            supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SIMPLICIAL,
            ..Default::default()
        };
        let symbolic = faer_lu::factorize_symbolic_lu(sym, params)
            .map_err(|e| LinearSolveError::Symbolic(format!("faer symbolic LU: {e}")))?;
        let scratch_req = StackReq::any_of(&[
            simplicial::factorize_simplicial_numeric_lu_scratch::<usize, f64>(n, n),
            simplicial::solve_in_place_scratch::<usize, f64>(n, 1, Par::Seq),
        ]);
        let scratch = Some(Self::alloc_scratch(scratch_req)?);
        Ok(Self {
            symbolic,
            numeric: simplicial::SimplicialLu::new(),
            row_perm_fwd: vec![0; n],
            row_perm_inv: vec![0; n],
            scratch_req,
            scratch,
        })
    }

    fn alloc_scratch(req: StackReq) -> Result<MemBuffer, LinearSolveError> {
        MemBuffer::try_new(req)
            .map_err(|_| LinearSolveError::Symbolic(format!("cannot allocate {} bytes of LU scratch memory", req.size_bytes())))
    }

    fn clone_structure(&self) -> Self {
        Self {
            symbolic: self.symbolic.clone(),
            numeric: simplicial::SimplicialLu::new(),
            row_perm_fwd: self.row_perm_fwd.clone(),
            row_perm_inv: self.row_perm_inv.clone(),
            scratch_req: self.scratch_req,
            scratch: None,
        }
    }

    fn clone_full(&self) -> Self {
        Self { numeric: self.numeric.clone(), ..self.clone_structure() }
    }

    fn factor(&mut self, pattern: &SparsityPattern, values: &[f64], col_scale: &[f64]) -> Result<(), LinearSolveError> {
        let n = pattern.n();
        if self.scratch.is_none() {
            self.scratch = Some(Self::alloc_scratch(self.scratch_req)?);
        }
        let Self { symbolic, numeric, row_perm_fwd, row_perm_inv, scratch, .. } = self;
        let Some(buf) = scratch.as_mut() else {
            // unreachable: allocated just above
            return Err(LinearSolveError::Numeric("LU scratch memory missing".into()));
        };
        let a =
            SparseColMatRef::new(SymbolicSparseColMatRef::new_checked(n, n, &pattern.col_ptr, None, &pattern.row_idx), values);
        let col_perm = symbolic.col_perm();
        let (col_fwd, _) = col_perm.arrays();
        simplicial::factorize_simplicial_numeric_lu(row_perm_fwd, row_perm_inv, numeric, a, col_perm, MemStack::new(buf))
            .map_err(|e| match e {
                LuError::SymbolicSingular { index } => LinearSolveError::Singular { column: col_fwd[index] },
                LuError::Generic(e) => LinearSolveError::Numeric(format!("faer numeric LU: {e}")),
            })?;
        // Pivot check: step j eliminated original column col_fwd[j]; the
        // pivot is the diagonal of column j of U (row index j).
        let tol = n as f64 * PIVOT_RTOL_PER_DOF;
        let u = numeric.u_factor_unsorted();
        for (j, &col) in col_fwd.iter().enumerate() {
            let piv =
                u.row_idx_of_col_raw(j).iter().zip(u.val_of_col(j)).find_map(|(&i, &v)| (i == j).then_some(v)).unwrap_or(0.0);
            if !(piv.is_finite() && piv.abs() > tol * col_scale[col]) {
                return Err(LinearSolveError::Singular { column: col });
            }
        }
        Ok(())
    }

    fn solve(&mut self, rhs: &mut [f64]) -> Result<(), LinearSolveError> {
        let n = rhs.len();
        if self.scratch.is_none() {
            self.scratch = Some(Self::alloc_scratch(self.scratch_req)?);
        }
        let Some(buf) = self.scratch.as_mut() else {
            // unreachable: allocated just above
            return Err(LinearSolveError::Numeric("LU scratch memory missing".into()));
        };
        let row_perm = PermRef::new_checked(&self.row_perm_fwd, &self.row_perm_inv, n);
        self.numeric.solve_in_place_with_conj(
            row_perm,
            self.symbolic.col_perm(),
            Conj::No,
            MatMut::from_column_major_slice_mut(rhs, n, 1),
            Par::Seq,
            MemStack::new(buf),
        );
        Ok(())
    }
}

// ---------------------------------------------------------------------------
// The solver
// ---------------------------------------------------------------------------

/// A 6 x 6 node block of [`LinearSolver::blocks_mut`], column-major: entry `(r, c)` at `6 c + r`.
pub type NodeBlock = [f64; 36];

/// [`LinearSolveError::NonFinite`] of the first non-finite value (CSC order); values all finite
/// give the error of index 0 (callers have found one).
fn first_non_finite(pattern: &SparsityPattern, values: &[f64]) -> LinearSolveError {
    let k = values.iter().position(|v| !v.is_finite()).unwrap_or(0);
    let col = pattern.col_ptr.partition_point(|&p| p <= k).saturating_sub(1);
    LinearSolveError::NonFinite { index: k, row: pattern.row_idx.get(k).copied().unwrap_or(0), col }
}

enum Backend {
    /// boxed: the faer state is much larger than the banded one
    Sparse(Box<SparseLuBackend>),
    Banded(BandedLu),
    BlockBanded(BlockBandedLu),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum FactorState {
    /// no usable factorisation
    Empty,
    /// factors match the values at the last successful `factor`
    Factored,
    /// clone of a factored solver whose values were unchanged since its
    /// factorisation: the factors were not copied and are recomputed (same
    /// values, same deterministic algorithm, bit-identical) on first solve
    Lazy,
}

/// Sparse/banded LU solver for the Newton tangent. Owns the matrix values
/// (CSC order of its [`SparsityPattern`]), the symbolic analysis (done once in
/// [`new`](Self::new)) and the numeric factors.
///
/// After the first `factor` + `solve_in_place`, neither allocates (see the
/// back-end notes on [`LinearSolverKind`]; the faer back-end may grow its
/// `L`/`U` storage if a new pivot sequence produces more fill).
///
/// # Cloning
/// `Clone` copies the pattern, values and symbolic analysis but, where
/// possible, not the numeric factors: if the source is factored and its values
/// were not touched since, the clone is *lazily re-factored* by its first
/// `solve_in_place` (or factored by an explicit `factor`), with identical
/// results. If the source's values were modified after its factorisation, the
/// factors are deep-copied so the clone solves exactly like the source. A
/// lazy clone whose values are modified (via `values_mut` / `zero_values`)
/// before it re-factors forgets the pending factorisation, and
/// `solve_in_place` then returns [`LinearSolveError::NotFactored`] until
/// `factor` is called. The first `factor` of a clone allocates its numeric
/// buffers.
pub struct LinearSolver {
    pattern: SparsityPattern,
    kind: LinearSolverKind,
    values: Vec<f64>,
    col_scale: Vec<f64>,
    backend: Backend,
    state: FactorState,
    /// values possibly modified since the last successful factorisation
    values_dirty: bool,
    /// the matrix is held in the node blocks of the block LU ([`LinearSolver::blocks_mut`]),
    /// not in `values`
    in_blocks: bool,
}

impl fmt::Debug for LinearSolver {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("LinearSolver")
            .field("n", &self.pattern.n())
            .field("nnz", &self.pattern.nnz())
            .field("kind", &self.kind)
            .field("bandwidths", &self.pattern.bandwidths())
            .field("state", &self.state)
            .finish_non_exhaustive()
    }
}

impl Clone for LinearSolver {
    fn clone(&self) -> Self {
        let (state, backend) = match (self.state, self.values_dirty) {
            (FactorState::Factored, true) => (
                FactorState::Factored,
                match &self.backend {
                    Backend::Sparse(s) => Backend::Sparse(Box::new(s.clone_full())),
                    Backend::Banded(b) => Backend::Banded(b.clone()),
                    Backend::BlockBanded(b) => Backend::BlockBanded(b.clone()),
                },
            ),
            (state, _) => (
                if state == FactorState::Empty { FactorState::Empty } else { FactorState::Lazy },
                match &self.backend {
                    Backend::Sparse(s) => Backend::Sparse(Box::new(s.clone_structure())),
                    Backend::Banded(b) => Backend::Banded(b.clone_structure()),
                    Backend::BlockBanded(b) => Backend::BlockBanded(b.clone_structure()),
                },
            ),
        };
        Self {
            pattern: self.pattern.clone(),
            kind: self.kind,
            values: self.values.clone(),
            col_scale: self.col_scale.clone(),
            backend,
            state,
            values_dirty: self.values_dirty,
            in_blocks: self.in_blocks,
        }
    }
}

impl LinearSolver {
    /// Creates the solver for `pattern`: resolves `kind` (see
    /// [`LinearSolverKind::Auto`]), runs the symbolic analysis and sizes all
    /// buffers. Values start at zero.
    ///
    /// # Errors
    /// [`LinearSolveError::Symbolic`] if the analysis or an allocation fails.
    pub fn new(pattern: SparsityPattern, kind: LinearSolverKind) -> Result<Self, LinearSolveError> {
        let kind = kind.resolve(&pattern);
        let backend = match kind {
            LinearSolverKind::Banded => Backend::Banded(BandedLu::new(&pattern)?),
            LinearSolverKind::BlockBanded => Backend::BlockBanded(BlockBandedLu::new(&pattern)?),
            _ => Backend::Sparse(Box::new(SparseLuBackend::new(&pattern)?)),
        };
        Ok(Self {
            values: vec![0.0; pattern.nnz()],
            col_scale: vec![0.0; pattern.n()],
            pattern,
            kind,
            backend,
            state: FactorState::Empty,
            values_dirty: true,
            in_blocks: false,
        })
    }

    /// The sparsity pattern.
    pub fn pattern(&self) -> &SparsityPattern {
        &self.pattern
    }

    /// The resolved kind (`SparseLu`, `Banded` or `BlockBanded`, never `Auto`).
    pub fn kind(&self) -> LinearSolverKind {
        self.kind
    }

    /// Matrix values in the CSC order of the pattern (`nnz` entries); use
    /// [`SparsityPattern::index_of`] to locate entries. The caller zeroes and
    /// accumulates; the last factorisation stays usable for `solve_in_place`
    /// until `factor` is called again.
    pub fn values_mut(&mut self) -> &mut [f64] {
        self.touch_values();
        if self.in_blocks {
            if let Backend::BlockBanded(b) = &self.backend {
                b.mat_to_csc(&mut self.values);
            }
            self.in_blocks = false;
        }
        &mut self.values
    }

    /// Matrix values (CSC order), also when they were assembled into node blocks (then
    /// gathered into a new vector).
    pub fn values(&self) -> std::borrow::Cow<'_, [f64]> {
        match &self.backend {
            Backend::BlockBanded(b) if self.in_blocks => {
                let mut v = vec![0.0; self.values.len()];
                b.mat_to_csc(&mut v);
                std::borrow::Cow::Owned(v)
            }
            _ => std::borrow::Cow::Borrowed(&self.values),
        }
    }

    /// Sets all values to zero.
    pub fn zero_values(&mut self) {
        self.touch_values();
        self.in_blocks = false;
        self.values.fill(0.0);
    }

    /// [`LinearSolverKind::BlockBanded`] only (`None` for the other kinds): the matrix as 6 x 6
    /// node blocks, for a caller that assembles block by block instead of through
    /// [`values_mut`](Self::values_mut). Block `(I, J)` (node-block row and column, 6 dofs
    /// each) is element [`block_slot`](Self::block_slot)`(I, J)`, column-major (entry `(r, c)`
    /// at `6 c + r`). Only the blocks of the pattern may be written (the others must stay
    /// zero); entries of a pattern block outside the pattern must stay zero too. The first
    /// call after the values were used in CSC order copies them into the blocks; `factor`
    /// then factorises the blocks (and [`values`](Self::values) gathers them) until the next
    /// `values_mut` or `zero_values`.
    ///
    /// # Errors
    /// [`LinearSolveError::Symbolic`] if the block storage cannot be allocated (first call).
    pub fn blocks_mut(&mut self) -> Result<Option<&mut [NodeBlock]>, LinearSolveError> {
        self.touch_values();
        let Backend::BlockBanded(b) = &mut self.backend else { return Ok(None) };
        if !self.in_blocks {
            b.csc_to_mat(&self.values)?;
            self.in_blocks = true;
        }
        Ok(Some(b.mat_mut()?))
    }

    /// [`LinearSolverKind::BlockBanded`] only: zeroes the matrix held in node blocks
    /// ([`blocks_mut`](Self::blocks_mut)) and holds it there from now on; `false` (nothing
    /// done) for the other kinds.
    ///
    /// # Errors
    /// [`LinearSolveError::Symbolic`] if the block storage cannot be allocated (first call).
    pub fn zero_blocks(&mut self) -> Result<bool, LinearSolveError> {
        self.touch_values();
        let Backend::BlockBanded(b) = &mut self.backend else { return Ok(false) };
        b.zero_mat()?;
        self.in_blocks = true;
        Ok(true)
    }

    /// [`LinearSolverKind::BlockBanded`] only: the index in [`blocks_mut`](Self::blocks_mut)
    /// of node block `(I, J)` (rows `6 I..6 I + 6`, columns `6 J..6 J + 6`), if it holds an
    /// entry of the pattern.
    pub fn block_slot(&self, bi: usize, bj: usize) -> Option<usize> {
        let Backend::BlockBanded(b) = &self.backend else { return None };
        if bi >= b.nb || bj >= b.nb || bj + b.bl < bi || bj > bi + b.bu {
            return None;
        }
        let k = bi * b.w + bj + b.bl - bi;
        b.pat[k].then_some(k)
    }

    fn touch_values(&mut self) {
        self.values_dirty = true;
        if self.state == FactorState::Lazy {
            self.state = FactorState::Empty;
        }
    }

    /// Numeric LU factorisation of the current values.
    ///
    /// # Errors
    /// [`LinearSolveError::NonFinite`] for the first NaN/infinite value;
    /// [`LinearSolveError::Singular`] if a pivot is zero, not finite or
    /// `<= n * eps * max_i |a_ij|` of its column `j`;
    /// [`LinearSolveError::Numeric`] if faer fails otherwise. After an error
    /// there is no usable factorisation until the next successful `factor`.
    pub fn factor(&mut self) -> Result<(), LinearSolveError> {
        self.state = FactorState::Empty;
        if self.in_blocks {
            if let Backend::BlockBanded(b) = &mut self.backend {
                b.factor_mat(&mut self.values, &mut self.col_scale, &self.pattern)?;
                self.state = FactorState::Factored;
                self.values_dirty = false;
                return Ok(());
            }
        }
        // column scales + finiteness, one pass
        let col_ptr = &self.pattern.col_ptr;
        for j in 0..self.pattern.n() {
            // branch-free pass (max of |v|, and whether all are finite); the first
            // non-finite value is located only on failure
            let col = &self.values[col_ptr[j]..col_ptr[j + 1]];
            let mut scale = 0.0f64;
            let mut finite = true;
            for &v in col {
                finite &= v.is_finite();
                let a = v.abs();
                scale = if a > scale { a } else { scale };
            }
            if !finite {
                return Err(first_non_finite(&self.pattern, &self.values));
            }
            self.col_scale[j] = scale;
        }
        match &mut self.backend {
            Backend::Sparse(s) => s.factor(&self.pattern, &self.values, &self.col_scale)?,
            Backend::Banded(b) => b.factor(&self.values, &self.col_scale)?,
            Backend::BlockBanded(b) => b.factor(&self.values, &self.col_scale)?,
        }
        self.state = FactorState::Factored;
        self.values_dirty = false;
        Ok(())
    }

    /// Solves `A x = b` in place (`rhs` holds `b` on entry, `x` on exit)
    /// with the last factorisation.
    ///
    /// # Errors
    /// [`LinearSolveError::DimensionMismatch`] if `rhs.len() != n`;
    /// [`LinearSolveError::NotFactored`] without a valid factorisation; a lazy
    /// clone (see [`LinearSolver`]) may return the errors of `factor`.
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) -> Result<(), LinearSolveError> {
        let n = self.pattern.n();
        if rhs.len() != n {
            return Err(LinearSolveError::DimensionMismatch { expected: n, found: rhs.len() });
        }
        match self.state {
            FactorState::Empty => return Err(LinearSolveError::NotFactored),
            FactorState::Lazy => self.factor()?,
            FactorState::Factored => {}
        }
        match &mut self.backend {
            Backend::Sparse(s) => s.solve(rhs),
            Backend::Banded(b) => {
                b.solve(rhs);
                Ok(())
            }
            Backend::BlockBanded(b) => {
                b.solve(rhs);
                Ok(())
            }
        }
    }

    /// [`LinearSolverKind::BlockBanded`] only: how many `factor` calls failed
    /// a safety check of the block LU and were redone by the scalar banded LU
    /// (0 for the other kinds). A clone starts with the count of its source.
    pub fn block_fallbacks(&self) -> u64 {
        match &self.backend {
            Backend::BlockBanded(b) => b.fallbacks,
            _ => 0,
        }
    }

    /// [`LinearSolverKind::BlockBanded`] only: whether the current
    /// factorisation is the scalar fallback (`false` for the other kinds).
    pub fn used_block_fallback(&self) -> bool {
        match &self.backend {
            Backend::BlockBanded(b) => b.use_scalar,
            _ => false,
        }
    }

    /// Whether a factorisation is available (possibly pending, for a lazy clone).
    pub fn is_factored(&self) -> bool {
        self.state != FactorState::Empty
    }
}

// ---------------------------------------------------------------------------
// The matrix out and back in, for a factorisation kept across steps (snapshots)
// ---------------------------------------------------------------------------

impl LinearSolver {
    /// Sets the matrix to `values` (CSC order, `nnz` entries) and factorises it the way a
    /// matrix assembled by the caller is factorised (a block solver in its node blocks), so
    /// that the factors are those of every other factorisation of the same values, bit for bit.
    ///
    /// # Errors
    /// Those of [`factor`](Self::factor); [`LinearSolveError::DimensionMismatch`] if
    /// `values.len()` is not `nnz`.
    pub fn refactor_from(&mut self, values: &[f64]) -> Result<(), LinearSolveError> {
        if values.len() != self.pattern.nnz() {
            return Err(LinearSolveError::DimensionMismatch { expected: self.pattern.nnz(), found: values.len() });
        }
        self.values_mut().copy_from_slice(values);
        self.blocks_mut()?;
        self.factor()
    }

    /// An empty [`MatrixCopy`] with room for this solver's matrix in either layout (a copy
    /// then allocates nothing).
    pub fn new_matrix_copy(&self) -> MatrixCopy {
        let blocks = match &self.backend {
            Backend::BlockBanded(b) => NB * NB * b.pat.iter().filter(|&&p| p).count(),
            _ => 0,
        };
        MatrixCopy { blocks: false, data: Vec::with_capacity(blocks.max(self.pattern.nnz())) }
    }

    /// Copies the matrix into `copy`, in the layout the solver holds it in: a block solver
    /// whose matrix was assembled in node blocks copies its pattern blocks one after the other
    /// (a contiguous copy each, no gather into CSC order); otherwise the CSC values.
    pub fn copy_matrix(&self, copy: &mut MatrixCopy) {
        copy.data.clear();
        match &self.backend {
            Backend::BlockBanded(b) if self.in_blocks => {
                copy.blocks = true;
                // the pattern blocks in runs of consecutive band blocks (in the band's interior
                // whole block rows follow one another), one contiguous copy per run
                let mut k = 0;
                while k < b.pat.len() {
                    let start = k + b.pat[k..].iter().take_while(|&&p| !p).count();
                    k = start + b.pat[start..].iter().take_while(|&&p| p).count();
                    copy.data.extend_from_slice(b.mat[start..k].as_flattened());
                }
            }
            _ => {
                copy.blocks = false;
                copy.data.extend_from_slice(&self.values);
            }
        }
    }

    /// [`refactor_from`](Self::refactor_from) for a [`MatrixCopy`] of this solver's matrix:
    /// the same factors, bit for bit, in either layout.
    ///
    /// # Errors
    /// Those of [`factor`](Self::factor); [`LinearSolveError::DimensionMismatch`] if the copy
    /// is not of this solver's pattern.
    pub fn refactor_from_copy(&mut self, copy: &MatrixCopy) -> Result<(), LinearSolveError> {
        if !copy.blocks {
            return self.refactor_from(&copy.data);
        }
        self.zero_blocks()?;
        let Backend::BlockBanded(b) = &mut self.backend else {
            return Err(LinearSolveError::DimensionMismatch { expected: self.pattern.nnz(), found: copy.data.len() });
        };
        let blocks = b.pat.iter().filter(|&&p| p).count();
        if copy.data.len() != NB * NB * blocks {
            return Err(LinearSolveError::DimensionMismatch { expected: NB * NB * blocks, found: copy.data.len() });
        }
        let pattern_blocks = b.mat.iter_mut().zip(&b.pat).filter(|(_, &p)| p).map(|(m, _)| m);
        for (m, src) in pattern_blocks.zip(copy.data.chunks_exact(NB * NB)) {
            m.copy_from_slice(src);
        }
        self.factor()
    }

    /// The matrix of `copy` (of this solver's pattern) in CSC order, `nnz` entries.
    pub fn copy_to_csc(&self, copy: &MatrixCopy) -> Vec<f64> {
        match &self.backend {
            Backend::BlockBanded(b) if copy.blocks => {
                // the copy's index of each pattern block, then the gather of mat_to_csc
                let mut at = vec![usize::MAX; b.pat.len()];
                for (j, k) in b.pat.iter().enumerate().filter(|(_, &p)| p).map(|(k, _)| k).enumerate() {
                    at[k] = j;
                }
                b.map.iter().map(|&pos| copy.data[at[pos / (NB * NB)] * NB * NB + pos % (NB * NB)]).collect()
            }
            _ => copy.data.clone(),
        }
    }
}

/// A copy of a [`LinearSolver`]'s matrix in the solver's own layout
/// ([`LinearSolver::copy_matrix`]), to factorise it again later
/// ([`LinearSolver::refactor_from_copy`]) or to write it out in CSC order
/// ([`LinearSolver::copy_to_csc`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MatrixCopy {
    /// The pattern's node blocks one after the other (else the CSC values).
    blocks: bool,
    data: Vec<f64>,
}

impl MatrixCopy {
    /// `values` (CSC order) as a copy (its allocation reused).
    pub fn set_csc(&mut self, values: &[f64]) {
        self.blocks = false;
        self.data.clear();
        self.data.extend_from_slice(values);
    }
}

impl LinearSolver {}

// ---------------------------------------------------------------------------
// Tests
// ---------------------------------------------------------------------------

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    /// splitmix64: tiny deterministic generator for test data.
    struct SplitMix(u64);
    impl SplitMix {
        fn next_u64(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        }
        /// uniform in [-1, 1)
        fn uniform(&mut self) -> f64 {
            (self.next_u64() >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        }
    }

    const KINDS: [LinearSolverKind; 2] = [LinearSolverKind::SparseLu, LinearSolverKind::Banded];
    /// for patterns with `n` divisible by 6
    const KINDS6: [LinearSolverKind; 3] = [LinearSolverKind::SparseLu, LinearSolverKind::Banded, LinearSolverKind::BlockBanded];

    /// Beam-chain pattern: `nodes` nodes with 6 dofs, node a coupled to node b
    /// when |a - b| <= p (full 6x6 blocks).
    fn chain_entries(nodes: usize, p: usize) -> Vec<(usize, usize)> {
        let mut e = Vec::new();
        for a in 0..nodes {
            for b in a.saturating_sub(p)..(a + p + 1).min(nodes) {
                for i in 0..6 {
                    for j in 0..6 {
                        e.push((6 * a + i, 6 * b + j));
                    }
                }
            }
        }
        e
    }

    fn fill_random(solver: &mut LinearSolver, rng: &mut SplitMix) {
        for v in solver.values_mut() {
            *v = rng.uniform();
        }
    }

    fn to_dense(solver: &LinearSolver) -> DMatrix<f64> {
        let p = solver.pattern();
        let mut a = DMatrix::zeros(p.n(), p.n());
        for j in 0..p.n() {
            for k in p.col_ptr()[j]..p.col_ptr()[j + 1] {
                a[(p.row_idx()[k], j)] += solver.values()[k];
            }
        }
        a
    }

    fn norm1(a: &DMatrix<f64>) -> f64 {
        a.column_iter().map(|c| c.iter().map(|x| x.abs()).sum::<f64>()).fold(0.0, f64::max)
    }

    /// Factors, solves for a random rhs, and compares with a dense LU solve.
    ///
    /// Tolerance: LU with partial pivoting is backward stable with backward
    /// error ~ n eps growth |A|, so each computed solution has relative
    /// forward error <= ~ kappa_1(A) n eps (growth is O(1) for these random
    /// matrices). Both solutions carry such an error, hence the comparison
    /// bound 2 * kappa * n * eps, times 10 as a safety margin for the growth
    /// factor and norm-equivalence constants. The residual check is
    /// independent of the conditioning: ||Ax - b|| <= c n eps ||A|| ||x||.
    fn check_against_dense(solver: &mut LinearSolver, rng: &mut SplitMix) {
        let n = solver.pattern().n();
        solver.factor().expect("factor");
        let a = to_dense(solver);
        let b: Vec<f64> = (0..n).map(|_| rng.uniform()).collect();
        let mut x = b.clone();
        solver.solve_in_place(&mut x).expect("solve");
        let lu = a.clone().lu();
        let x_ref = lu.solve(&DVector::from_column_slice(&b)).expect("dense solve");
        let a_inv = lu.try_inverse().expect("dense inverse");
        let kappa = norm1(&a) * norm1(&a_inv);
        let x = DVector::from_column_slice(&x);
        let eps = f64::EPSILON;
        let fwd = (&x - &x_ref).amax() / x_ref.amax();
        let tol = 20.0 * n as f64 * eps * kappa;
        assert!(fwd <= tol, "n={n} kind={:?}: forward error {fwd:e} > {tol:e} (kappa {kappa:e})", solver.kind());
        let res = (&a * &x - DVector::from_column_slice(&b)).amax();
        let res_tol = 10.0 * n as f64 * eps * norm1(&a) * x.amax();
        assert!(res <= res_tol, "n={n}: residual {res:e} > {res_tol:e}");
    }

    #[test]
    fn random_block_banded_matches_dense() {
        let mut rng = SplitMix(0x5EED);
        for &(nodes, p) in &[(2, 1), (3, 1), (8, 1), (8, 2), (20, 3), (12, 6), (40, 2)] {
            let pattern = SparsityPattern::from_entries(6 * nodes, chain_entries(nodes, p)).unwrap();
            assert_eq!(pattern.bandwidths(), ((6 * p + 5).min(6 * nodes - 1), (6 * p + 5).min(6 * nodes - 1)));
            for kind in KINDS6 {
                let mut s = LinearSolver::new(pattern.clone(), kind).unwrap();
                assert_eq!(s.kind(), kind);
                for _ in 0..3 {
                    fill_random(&mut s, &mut rng);
                    check_against_dense(&mut s, &mut rng);
                }
            }
        }
    }

    #[test]
    fn random_irregular_band_matches_dense() {
        // element-style pattern (elements of P+1 nodes sharing end nodes) plus
        // scattered entries, with kl != ku
        let mut rng = SplitMix(42);
        let n = 150;
        let mut e: Vec<(usize, usize)> = (0..n).map(|i| (i, i)).collect();
        for _ in 0..1500 {
            let i = (rng.next_u64() % n as u64) as usize;
            let off = (rng.next_u64() % 25) as isize - 8; // -8 ..= 16
            let j = i as isize + off;
            if (0..n as isize).contains(&j) {
                e.push((i, j as usize));
            }
        }
        let pattern = SparsityPattern::from_entries(n, e).unwrap();
        let (kl, ku) = pattern.bandwidths();
        assert!(kl != ku, "{kl} {ku}");
        for kind in KINDS6 {
            let mut s = LinearSolver::new(pattern.clone(), kind).unwrap();
            for _ in 0..3 {
                fill_random(&mut s, &mut rng);
                check_against_dense(&mut s, &mut rng);
            }
        }
    }

    #[test]
    fn zero_diagonal_needs_pivoting() {
        // tridiagonal with structurally zero diagonal (even n: det != 0)
        let n = 40;
        let e = (0..n - 1).flat_map(|i| [(i, i + 1), (i + 1, i)]);
        let pattern = SparsityPattern::from_entries(n, e).unwrap();
        let mut rng = SplitMix(7);
        for kind in KINDS {
            let mut s = LinearSolver::new(pattern.clone(), kind).unwrap();
            for v in s.values_mut() {
                *v = 0.5 + rng.uniform().abs();
            }
            check_against_dense(&mut s, &mut rng);
        }
        // block-banded with explicit zeros on the diagonal
        let pattern = SparsityPattern::from_entries(60, chain_entries(10, 1)).unwrap();
        for kind in KINDS6 {
            let mut s = LinearSolver::new(pattern.clone(), kind).unwrap();
            fill_random(&mut s, &mut rng);
            for i in 0..60 {
                let k = s.pattern().index_of(i, i).unwrap();
                s.values_mut()[k] = 0.0;
            }
            check_against_dense(&mut s, &mut rng);
        }
    }

    #[test]
    fn refactor_with_new_values() {
        let pattern = SparsityPattern::from_entries(48, chain_entries(8, 2)).unwrap();
        let mut rng = SplitMix(99);
        for kind in KINDS6 {
            let mut s = LinearSolver::new(pattern.clone(), kind).unwrap();
            fill_random(&mut s, &mut rng);
            s.factor().unwrap();
            let b = vec![1.0; 48];
            let mut x1 = b.clone();
            s.solve_in_place(&mut x1).unwrap();
            s.zero_values();
            fill_random(&mut s, &mut rng);
            // the old factorisation is still used until factor()
            let mut x_old = b.clone();
            s.solve_in_place(&mut x_old).unwrap();
            assert_eq!(x1, x_old);
            check_against_dense(&mut s, &mut rng);
            let mut x2 = b.clone();
            s.solve_in_place(&mut x2).unwrap();
            assert!(x1.iter().zip(&x2).any(|(a, b)| (a - b).abs() > 1e-6));
        }
    }

    #[test]
    fn singular_reports_column() {
        let pattern = SparsityPattern::from_entries(36, chain_entries(6, 1)).unwrap();
        let mut rng = SplitMix(3);
        for kind in KINDS6 {
            // a zero column
            let mut s = LinearSolver::new(pattern.clone(), kind).unwrap();
            fill_random(&mut s, &mut rng);
            let col = 17;
            let (c0, c1) = (s.pattern().col_ptr()[col], s.pattern().col_ptr()[col + 1]);
            s.values_mut()[c0..c1].fill(0.0);
            assert_eq!(s.factor(), Err(LinearSolveError::Singular { column: col }), "{kind:?}");
            let mut rhs = vec![1.0; 36];
            assert_eq!(s.solve_in_place(&mut rhs), Err(LinearSolveError::NotFactored));
            // two equal columns: singular at one of them (depends on ordering)
            fill_random(&mut s, &mut rng);
            for r in 0..36 {
                if let (Some(a), Some(b)) = (s.pattern().index_of(r, 20), s.pattern().index_of(r, 21)) {
                    s.values_mut()[b] = s.values()[a];
                }
            }
            match s.factor() {
                Err(LinearSolveError::Singular { column }) => {
                    assert!(column == 20 || column == 21, "{column}")
                }
                other => panic!("{kind:?}: expected Singular, got {other:?}"),
            }
        }
        // 2x2 of ones; an empty pattern column
        for kind in KINDS {
            let p = SparsityPattern::from_entries(2, [(0, 0), (0, 1), (1, 0), (1, 1)]).unwrap();
            let mut s = LinearSolver::new(p, kind).unwrap();
            s.values_mut().fill(1.0);
            assert!(matches!(s.factor(), Err(LinearSolveError::Singular { column: 0 | 1 })));
            let p = SparsityPattern::from_entries(3, [(0, 0), (1, 0), (2, 2), (1, 2)]).unwrap();
            let mut s = LinearSolver::new(p, kind).unwrap();
            s.values_mut().fill(1.0);
            assert_eq!(s.factor(), Err(LinearSolveError::Singular { column: 1 }), "{kind:?}");
        }
    }

    #[test]
    fn non_finite_values() {
        let pattern = SparsityPattern::from_entries(24, chain_entries(4, 1)).unwrap();
        let mut rng = SplitMix(11);
        for kind in KINDS6 {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut s = LinearSolver::new(pattern.clone(), kind).unwrap();
                fill_random(&mut s, &mut rng);
                let k = s.pattern().index_of(13, 7).unwrap();
                s.values_mut()[k] = bad;
                assert_eq!(s.factor(), Err(LinearSolveError::NonFinite { index: k, row: 13, col: 7 }));
                assert!(!s.is_factored());
            }
        }
    }

    #[test]
    fn pattern_basics_and_errors() {
        assert_eq!(
            SparsityPattern::from_entries(3, [(0, 0), (3, 1)]),
            Err(LinearSolveError::BadPattern { row: 3, col: 1, n: 3 })
        );
        assert_eq!(SparsityPattern::from_entries(3, [(0, 5)]), Err(LinearSolveError::BadPattern { row: 0, col: 5, n: 3 }));
        assert_eq!(SparsityPattern::from_entries(0, []), Err(LinearSolveError::EmptySystem));
        let p = SparsityPattern::from_entries(4, [(2, 0), (0, 0), (2, 0), (1, 3), (3, 3), (0, 0)]).unwrap();
        assert_eq!(p.n(), 4);
        assert_eq!(p.nnz(), 4);
        assert_eq!(p.col_ptr(), &[0, 2, 2, 2, 4]);
        assert_eq!(p.row_idx(), &[0, 2, 1, 3]);
        assert_eq!(p.index_of(2, 0), Some(1));
        assert_eq!(p.index_of(3, 3), Some(3));
        assert_eq!(p.index_of(1, 1), None);
        assert_eq!(p.index_of(0, 9), None);
        assert_eq!(p.bandwidths(), (2, 2));
        // wrong rhs length, solve before factor
        let mut s = LinearSolver::new(p, LinearSolverKind::Banded).unwrap();
        assert_eq!(s.solve_in_place(&mut [0.0; 3]), Err(LinearSolveError::DimensionMismatch { expected: 4, found: 3 }));
        assert_eq!(s.solve_in_place(&mut [0.0; 4]), Err(LinearSolveError::NotFactored));
        // 1 x 1 system, both kinds
        for kind in KINDS {
            let p1 = SparsityPattern::from_entries(1, [(0, 0)]).unwrap();
            let mut s1 = LinearSolver::new(p1, kind).unwrap();
            s1.values_mut()[0] = 4.0;
            s1.factor().unwrap();
            let mut x = [2.0];
            s1.solve_in_place(&mut x).unwrap();
            assert_eq!(x, [0.5]);
        }
        // messages are non-empty and carry the context
        let msg = LinearSolveError::Singular { column: 13 }.to_string();
        assert!(msg.contains("13") && msg.contains("node 2"), "{msg}");
    }

    #[test]
    fn auto_rule() {
        let chain = SparsityPattern::from_entries(96, chain_entries(16, 2)).unwrap();
        assert_eq!(LinearSolver::new(chain, LinearSolverKind::Auto).unwrap().kind(), LinearSolverKind::BlockBanded);
        // banded but not made of full 6x6 blocks (or n not divisible by 6): Banded
        let mut e = chain_entries(16, 2);
        e.retain(|&(i, j)| !(i == 0 && j == 7));
        let partial = SparsityPattern::from_entries(96, e).unwrap();
        assert_eq!(LinearSolverKind::Auto.resolve(&partial), LinearSolverKind::Banded);
        let odd = SparsityPattern::from_entries(95, (0..95).map(|i| (i, i))).unwrap();
        assert_eq!(LinearSolverKind::Auto.resolve(&odd), LinearSolverKind::Banded);
        assert!(LinearSolver::new(odd, LinearSolverKind::BlockBanded).is_err());
        // closed ring: first and last node coupled -> bandwidth n - 1, sparse
        let mut e = chain_entries(64, 1);
        for i in 0..6 {
            for j in 0..6 {
                e.push((i, 6 * 63 + j));
                e.push((6 * 63 + i, j));
            }
        }
        let ring = SparsityPattern::from_entries(384, e).unwrap();
        assert_eq!(LinearSolver::new(ring, LinearSolverKind::Auto).unwrap().kind(), LinearSolverKind::SparseLu);
    }

    #[test]
    fn clone_then_factor() {
        fn assert_send_clone<T: Send + Clone>() {}
        assert_send_clone::<LinearSolver>();
        let pattern = SparsityPattern::from_entries(60, chain_entries(10, 2)).unwrap();
        let mut rng = SplitMix(5);
        for kind in KINDS6 {
            let mut s = LinearSolver::new(pattern.clone(), kind).unwrap();
            fill_random(&mut s, &mut rng);
            s.factor().unwrap();
            let b: Vec<f64> = (0..60).map(|_| rng.uniform()).collect();
            let mut x = b.clone();
            s.solve_in_place(&mut x).unwrap();
            // lazy clone: re-factored on first solve, bit-identical
            let mut c = s.clone();
            let mut xc = b.clone();
            c.solve_in_place(&mut xc).unwrap();
            assert_eq!(x, xc);
            // dirty source: factors deep-copied, clone solves like the source
            fill_random(&mut s, &mut rng);
            let mut c2 = s.clone();
            let mut xc2 = b.clone();
            c2.solve_in_place(&mut xc2).unwrap();
            assert_eq!(x, xc2);
            // clone of a lazy clone whose values change: needs factor()
            let mut c3 = c2.clone();
            c3.factor().unwrap();
            let mut c4 = c3.clone();
            c4.values_mut()[0] += 1.0;
            assert_eq!(c4.solve_in_place(&mut xc2.clone()), Err(LinearSolveError::NotFactored));
            // clone, new values, factor: independent of the source
            let mut c5 = s.clone();
            fill_random(&mut c5, &mut rng);
            check_against_dense(&mut c5, &mut rng);
            check_against_dense(&mut s, &mut rng);
            // clone of a never-factored solver
            let mut e = LinearSolver::new(pattern.clone(), kind).unwrap().clone();
            fill_random(&mut e, &mut rng);
            check_against_dense(&mut e, &mut rng);
        }
    }

    /// Dense solve residual of `solver` for a random rhs: `||Ax - b||_inf /
    /// (||A||_inf ||x||_inf)`, and the solution.
    fn rel_residual(solver: &mut LinearSolver, b: &[f64]) -> (f64, Vec<f64>) {
        let a = to_dense(solver);
        let mut x = b.to_vec();
        solver.solve_in_place(&mut x).expect("solve");
        let xv = DVector::from_column_slice(&x);
        let r = (&a * &xv - DVector::from_column_slice(b)).amax();
        let anorm = a.row_iter().map(|r| r.iter().map(|v| v.abs()).sum::<f64>()).fold(0.0, f64::max);
        (r / (anorm * xv.amax()), x)
    }

    #[test]
    fn block_banded_matches_scalar_and_dense() {
        let mut rng = SplitMix(0xB10C);
        for &(nodes, p) in &[(1, 0), (2, 1), (5, 1), (16, 2), (16, 4), (33, 2), (12, 3)] {
            let pattern = SparsityPattern::from_entries(6 * nodes, chain_entries(nodes, p)).unwrap();
            let n = pattern.n();
            let mut blk = LinearSolver::new(pattern.clone(), LinearSolverKind::BlockBanded).unwrap();
            let mut sca = LinearSolver::new(pattern.clone(), LinearSolverKind::Banded).unwrap();
            for dominant in [false, true] {
                for _ in 0..3 {
                    fill_random(&mut blk, &mut rng);
                    if dominant {
                        for i in 0..n {
                            let k = pattern.index_of(i, i).unwrap();
                            blk.values_mut()[k] += 6.0 * (2 * p + 1) as f64;
                        }
                    }
                    sca.values_mut().copy_from_slice(&blk.values());
                    let before = blk.block_fallbacks();
                    check_against_dense(&mut blk, &mut rng);
                    if dominant {
                        // diagonally dominant: block LU never needs the fallback
                        assert_eq!(blk.block_fallbacks(), before);
                        assert!(!blk.used_block_fallback());
                    }
                    sca.factor().unwrap();
                    let b: Vec<f64> = (0..n).map(|_| rng.uniform()).collect();
                    let (rb, xb) = rel_residual(&mut blk, &b);
                    let (rs, xs) = rel_residual(&mut sca, &b);
                    assert!(rb <= 1e-14, "nodes {nodes} p {p}: block residual {rb:e}");
                    assert!(rs <= 1e-14, "scalar residual {rs:e}");
                    let xm = xs.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                    let d = xb.iter().zip(&xs).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
                    assert!(d <= 1e-8 * xm, "block vs scalar {d:e} (|x| {xm:e})");
                }
            }
        }
    }

    #[test]
    fn block_banded_fallback() {
        // block 0's diagonal block is singular although the matrix is not:
        // A = [[0, I], [I, 0]] per node pair (plus a nonzero off-diagonal
        // coupling): no block LU without pivoting between blocks exists
        let pattern = SparsityPattern::from_entries(36, chain_entries(6, 1)).unwrap();
        let mut rng = SplitMix(17);
        let mut blk = LinearSolver::new(pattern.clone(), LinearSolverKind::BlockBanded).unwrap();
        let mut sca = LinearSolver::new(pattern.clone(), LinearSolverKind::Banded).unwrap();
        fill_random(&mut blk, &mut rng);
        for i in 0..6 {
            for j in 0..6 {
                let k = pattern.index_of(i, j).unwrap();
                blk.values_mut()[k] = 0.0;
            }
        }
        assert_eq!(blk.block_fallbacks(), 0);
        sca.values_mut().copy_from_slice(&blk.values());
        check_against_dense(&mut blk, &mut rng);
        assert_eq!(blk.block_fallbacks(), 1);
        assert!(blk.used_block_fallback());
        sca.factor().unwrap();
        let b: Vec<f64> = (0..36).map(|_| rng.uniform()).collect();
        let (_, xb) = rel_residual(&mut blk, &b);
        let (_, xs) = rel_residual(&mut sca, &b);
        assert_eq!(xb, xs, "fallback = the scalar banded LU, bit for bit");
        // nearly singular diagonal block (rank 5 up to 1e-13): pivot check
        fill_random(&mut blk, &mut rng);
        for j in 0..6 {
            let k0 = pattern.index_of(0, j).unwrap();
            let k1 = pattern.index_of(1, j).unwrap();
            let v = blk.values()[k0];
            blk.values_mut()[k1] = v * (1.0 + 1e-13);
        }
        check_against_dense(&mut blk, &mut rng);
        assert_eq!(blk.block_fallbacks(), 2);
        // growth: a tiny (but well-conditioned) diagonal block with O(1)
        // couplings makes L U^{-1} huge
        fill_random(&mut blk, &mut rng);
        for i in 0..6 {
            for j in 0..6 {
                let k = pattern.index_of(i, j).unwrap();
                blk.values_mut()[k] = if i == j { 1e-6 } else { 0.0 };
            }
        }
        check_against_dense(&mut blk, &mut rng);
        assert_eq!(blk.block_fallbacks(), 3);
        // back to a benign matrix: block path again
        fill_random(&mut blk, &mut rng);
        for i in 0..36 {
            let k = pattern.index_of(i, i).unwrap();
            blk.values_mut()[k] += 20.0;
        }
        check_against_dense(&mut blk, &mut rng);
        assert_eq!(blk.block_fallbacks(), 3);
        assert!(!blk.used_block_fallback());
        // singular matrix: the fallback reports it exactly like Banded
        let col = 9;
        let (c0, c1) = (pattern.col_ptr()[col], pattern.col_ptr()[col + 1]);
        blk.values_mut()[c0..c1].fill(0.0);
        assert_eq!(blk.factor(), Err(LinearSolveError::Singular { column: col }));
        assert_eq!(blk.block_fallbacks(), 4);
    }

    /// Copies the CSC values of `src` into the node blocks of `dst` (same pattern).
    fn fill_blocks_from(dst: &mut LinearSolver, src: &LinearSolver) {
        let p = src.pattern();
        assert!(dst.zero_blocks().unwrap());
        let mut slots = Vec::new();
        for j in 0..p.n() {
            for k in p.col_ptr()[j]..p.col_ptr()[j + 1] {
                let i = p.row_idx()[k];
                slots.push((i, j, dst.block_slot(i / 6, j / 6).expect("pattern block"), src.values()[k]));
            }
        }
        let blocks = dst.blocks_mut().unwrap().expect("block LU");
        for (i, j, slot, v) in slots {
            blocks[slot][(j % 6) * 6 + i % 6] = v;
        }
    }

    #[test]
    fn block_input_matches_csc_input() {
        let mut rng = SplitMix(0xB1);
        for &(nodes, p) in &[(1, 0), (5, 1), (16, 2), (12, 3)] {
            let pattern = SparsityPattern::from_entries(6 * nodes, chain_entries(nodes, p)).unwrap();
            let n = pattern.n();
            let mut csc = LinearSolver::new(pattern.clone(), LinearSolverKind::BlockBanded).unwrap();
            let mut blk = LinearSolver::new(pattern.clone(), LinearSolverKind::BlockBanded).unwrap();
            fill_random(&mut csc, &mut rng);
            fill_blocks_from(&mut blk, &csc);
            assert_eq!(&blk.values()[..], &csc.values()[..], "gathered values");
            csc.factor().unwrap();
            blk.factor().unwrap();
            let b: Vec<f64> = (0..n).map(|_| rng.uniform()).collect();
            let (mut xc, mut xb) = (b.clone(), b.clone());
            csc.solve_in_place(&mut xc).unwrap();
            blk.solve_in_place(&mut xb).unwrap();
            assert_eq!(xc, xb, "block input = CSC input, bit for bit");
            // a lazy clone refactors from the blocks alike
            let mut cl = blk.clone();
            let mut xl = b.clone();
            cl.solve_in_place(&mut xl).unwrap();
            assert_eq!(xl, xb);
            // back to CSC input: values_mut holds the blocks' values
            let before = csc.values().to_vec();
            assert_eq!(blk.values_mut().to_vec(), before);
            // the other kinds have no blocks
            let mut sca = LinearSolver::new(pattern.clone(), LinearSolverKind::Banded).unwrap();
            assert!(!sca.zero_blocks().unwrap());
            assert!(sca.blocks_mut().unwrap().is_none());
            assert_eq!(sca.block_slot(0, 0), None);
        }
    }

    #[test]
    fn block_input_errors_and_fallback() {
        let pattern = SparsityPattern::from_entries(36, chain_entries(6, 1)).unwrap();
        let mut rng = SplitMix(29);
        let mut csc = LinearSolver::new(pattern.clone(), LinearSolverKind::BlockBanded).unwrap();
        let mut blk = LinearSolver::new(pattern.clone(), LinearSolverKind::BlockBanded).unwrap();
        // singular diagonal block 0: the scalar fallback, bit for bit as with CSC input
        fill_random(&mut csc, &mut rng);
        for i in 0..6 {
            for j in 0..6 {
                csc.values_mut()[pattern.index_of(i, j).unwrap()] = 0.0;
            }
        }
        fill_blocks_from(&mut blk, &csc);
        csc.factor().unwrap();
        blk.factor().unwrap();
        assert!(blk.used_block_fallback() && csc.used_block_fallback());
        assert_eq!(blk.block_fallbacks(), 1);
        let b: Vec<f64> = (0..36).map(|_| rng.uniform()).collect();
        let (mut xc, mut xb) = (b.clone(), b.clone());
        csc.solve_in_place(&mut xc).unwrap();
        blk.solve_in_place(&mut xb).unwrap();
        assert_eq!(xc, xb);
        // a non-finite value: the same error (first in CSC order) from either input
        for (i, j, v) in [(13, 7, f64::NAN), (35, 30, f64::INFINITY), (0, 0, f64::NEG_INFINITY)] {
            fill_random(&mut csc, &mut rng);
            let k = pattern.index_of(i, j).unwrap();
            csc.values_mut()[k] = v;
            fill_blocks_from(&mut blk, &csc);
            let e = csc.factor().unwrap_err();
            assert_eq!(e, LinearSolveError::NonFinite { index: k, row: i, col: j });
            assert_eq!(blk.factor().unwrap_err(), e);
            assert!(!blk.is_factored());
        }
        // finite entries whose sums overflow (the quick finiteness test of the block input is a
        // sum of |a_ij|): still factorised, with the same column scales as the CSC input
        fill_random(&mut csc, &mut rng);
        for i in 0..36 {
            csc.values_mut()[pattern.index_of(i, i).unwrap()] = 1.5e308;
        }
        fill_blocks_from(&mut blk, &csc);
        csc.factor().unwrap();
        blk.factor().unwrap();
        assert_eq!(csc.col_scale, blk.col_scale);
        let (mut xc, mut xb) = (b.clone(), b.clone());
        csc.solve_in_place(&mut xc).unwrap();
        blk.solve_in_place(&mut xb).unwrap();
        assert_eq!(xc, xb);
        assert!(xb.iter().zip(&b).all(|(x, b)| (x * 1.5e308 / b - 1.0).abs() < 1e-12));
        // block_slot: outside the band or the matrix
        assert_eq!(blk.block_slot(0, 2), None);
        assert_eq!(blk.block_slot(6, 0), None);
        assert!(blk.block_slot(3, 2).is_some());
    }
}
