//! Linear operators of the network for one set of locked friction elements and one step length.
//!
//! With the permanent constraints and the locked elements stacked as G·ω = 0, the admissible
//! speeds are ω = N·q (N spans the null space of G). For applied torques f, the accelerations of
//! the (linearly implicit) step are a = P·f with P = N (Nᵀ M̃ N)⁻¹ Nᵀ, where M̃ = M + h·C + h²·K
//! adds the damping and stiffness of the couplings; the constraint reactions are λ = R·f with
//! R = (G Gᵀ)⁺ G (M̃ P − I) (minimum-norm when constraints are redundant). Q projects speeds onto
//! the constraint set conserving momentum (used when an element locks).

use super::network::{Network, Node};
use nalgebra::{DMatrix, SymmetricEigen};

#[derive(Debug, Clone)]
pub struct Operators {
    /// n × n: accelerations from applied torques.
    pub p: DMatrix<f64>,
    /// rows × n: reaction of each constraint row from applied torques.
    pub r: DMatrix<f64>,
    /// n × n: momentum-conserving projection of speeds onto the constraint set.
    pub q: DMatrix<f64>,
}

/// y = M·x for a column-major matrix `m` (y.len() rows, x.len() columns), summed over the
/// columns in order from −0.0, so every y[i] gets the bits of the row's in-order dot product
/// (`Iterator::sum` of f64 starts from −0.0 too). Column by column, the inner loop runs over
/// independent rows and vectorizes; the row-by-row dot product cannot (its additions are one
/// dependent chain). A zero x[j] is skipped: its terms are ±0, which leave every sum's value
/// as it is (only an exactly zero result may differ in its sign).
pub fn product(m: &[f64], x: &[f64], y: &mut [f64]) {
    let rows = y.len();
    y.fill(-0.0);
    if rows == 0 {
        return;
    }
    for (column, &xj) in m.chunks_exact(rows).zip(x) {
        if xj == 0.0 {
            continue;
        }
        for (yi, &mij) in y.iter_mut().zip(column) {
            *yi += mij * xj;
        }
    }
}

fn add_node(row: &mut [f64], node: Node, c: f64) {
    if let Node::Body(i) = node {
        row[i] += c;
    }
}

/// The modified mass matrix M + h·C + h²·K.
pub fn modified_mass(net: &Network, h: f64) -> DMatrix<f64> {
    let n = net.body_count();
    let mut m = DMatrix::from_diagonal(&nalgebra::DVector::from_column_slice(&net.inertias));
    for c in &net.couplings {
        let g = h * c.damping + h * h * c.stiffness;
        if g == 0.0 {
            continue;
        }
        let mut e = vec![0.0; n];
        add_node(&mut e, c.a, 1.0);
        add_node(&mut e, c.b, -1.0);
        for i in 0..n {
            for j in 0..n {
                m[(i, j)] += g * e[i] * e[j];
            }
        }
    }
    m
}

/// Rows of G: the permanent constraints, then the locked friction elements in order.
fn constraint_matrix(net: &Network, locked: &[bool]) -> DMatrix<f64> {
    let n = net.body_count();
    let mut rows: Vec<Vec<f64>> = Vec::new();
    for c in &net.constraints {
        let mut row = vec![0.0; n];
        for &(i, v) in c {
            row[i] += v;
        }
        rows.push(row);
    }
    // Locked elements follow the permanent constraints, in element order.
    for (k, f) in net.frictions.iter().enumerate() {
        if locked[k] {
            let mut row = vec![0.0; n];
            add_node(&mut row, f.a, 1.0);
            add_node(&mut row, f.b, -1.0);
            rows.push(row);
        }
    }
    DMatrix::from_fn(rows.len(), n, |i, j| rows[i][j])
}

/// Degrees of freedom of the bodies with the given elements locked (couplings ignored).
pub fn degrees_of_freedom(net: &Network, locked: &[bool]) -> usize {
    let g = constraint_matrix(net, locked);
    if g.nrows() == 0 {
        return net.body_count();
    }
    net.body_count() - g.rank(1e-9)
}

/// Speeds that satisfy the constraints with the given elements locked, take exactly the
/// guessed value on the `pinned` bodies (if the constraints allow), and otherwise come closest
/// to `guess` in the weighted least-squares sense (weights ≥ 0).
pub fn consistent_speeds(
    net: &Network,
    locked: &[bool],
    guess: &[f64],
    weights: &[f64],
    pinned: &[usize],
) -> Vec<f64> {
    let n = net.body_count();
    let g = constraint_matrix(net, locked);
    let nullspace = null_space(&g, n);
    let k = nullspace.ncols();
    if k == 0 {
        return vec![0.0; n];
    }
    // minimise ½ qᵀ A q − bᵀ q subject to N_p q = g_p, through its KKT system.
    let w = DMatrix::from_diagonal(&nalgebra::DVector::from_column_slice(weights));
    let x = nalgebra::DVector::from_column_slice(guess);
    let a = nullspace.transpose() * &w * &nullspace;
    let b = nullspace.transpose() * &w * x;
    let m = pinned.len();
    let mut kkt = DMatrix::zeros(k + m, k + m);
    let mut rhs = nalgebra::DVector::zeros(k + m);
    kkt.view_mut((0, 0), (k, k)).copy_from(&a);
    rhs.rows_mut(0, k).copy_from(&b);
    for (r, &body) in pinned.iter().enumerate() {
        for c in 0..k {
            kkt[(k + r, c)] = nullspace[(body, c)];
            kkt[(c, k + r)] = nullspace[(body, c)];
        }
        rhs[k + r] = guess[body];
    }
    let solution = kkt.pseudo_inverse(1e-12).expect("pseudo-inverse") * rhs;
    (nullspace * solution.rows(0, k)).as_slice().to_vec()
}

fn null_space(g: &DMatrix<f64>, n: usize) -> DMatrix<f64> {
    if g.nrows() == 0 {
        return DMatrix::identity(n, n);
    }
    let gtg = g.transpose() * g;
    let eig = SymmetricEigen::new(gtg);
    let scale = eig.eigenvalues.iter().fold(1.0f64, |a, &b| a.max(b.abs()));
    let cols: Vec<usize> = (0..n)
        .filter(|&i| eig.eigenvalues[i].abs() <= 1e-10 * scale)
        .collect();
    DMatrix::from_fn(n, cols.len(), |i, j| eig.eigenvectors[(i, cols[j])])
}

pub fn compute(net: &Network, locked: &[bool], h: f64) -> Operators {
    let n = net.body_count();
    let g = constraint_matrix(net, locked);
    let m_rows = g.nrows();
    let mt = modified_mass(net, h);
    let minv = DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(
        n,
        net.inertias.iter().map(|j| 1.0 / j),
    ));

    let nullspace = null_space(&g, n);
    let dof = nullspace.ncols();
    let p = if dof == 0 {
        DMatrix::zeros(n, n)
    } else {
        let reduced = nullspace.transpose() * &mt * &nullspace;
        let inv = reduced
            .clone()
            .cholesky()
            .map(|c| c.inverse())
            .unwrap_or_else(|| reduced.pseudo_inverse(1e-14).expect("pseudo-inverse"));
        &nullspace * inv * nullspace.transpose()
    };
    let (r, q) = if m_rows == 0 {
        (DMatrix::zeros(0, n), DMatrix::identity(n, n))
    } else {
        let ggt = &g * g.transpose();
        let ggt_pinv = ggt.pseudo_inverse(1e-12).expect("pseudo-inverse");
        let r = &ggt_pinv * &g * (&mt * &p - DMatrix::identity(n, n));
        let gmg = &g * &minv * g.transpose();
        let gmg_pinv = gmg.pseudo_inverse(1e-12).expect("pseudo-inverse");
        let q = DMatrix::identity(n, n) - &minv * g.transpose() * gmg_pinv * &g;
        (r, q)
    };
    Operators { p, r, q }
}
