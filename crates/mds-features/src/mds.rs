//! Stage 2: landmark multidimensional scaling (de Silva & Tenenbaum 2004) of the geodesic
//! distances.

use meshseg_mesh_core::DVec3;
use nalgebra::{DMatrix, SymmetricEigen};

use crate::fields::{ComponentFields, LandmarkFields};

/// The embedding of one component.
#[derive(Clone, Debug)]
pub struct ComponentEmbedding {
    /// The component's index (as in [`ComponentFields::component`]).
    pub component: usize,
    /// Embedded position of each vertex, by local index (third coordinate 0 for a 2D
    /// embedding, and for every coordinate whose eigenvalue is not positive).
    pub points: Vec<DVec3>,
    /// The eigenvalues used, largest first (at most `mds_dimension`; all positive).
    pub eigenvalues: Vec<f64>,
}

/// Stage 2's result: one [`ComponentEmbedding`] per entry of [`LandmarkFields::components`].
#[derive(Clone, Debug)]
pub struct Embedding {
    /// Per component, parallel to the fields' components.
    pub components: Vec<ComponentEmbedding>,
}

/// Landmark MDS of one component into `dim` dimensions.
///
/// With `D` the landmarks' squared distance matrix (symmetrised), `B = -1/2 J D J` (`J` the
/// centring matrix) is eigendecomposed; the `k` largest positive eigenpairs `(λ_i, v_i)` give
/// the landmark coordinates, and every vertex `x` with squared landmark distances `δ_x` is
/// placed at `y_i = -1/2 v_i · (δ_x - δ_μ) / sqrt(λ_i)`, `δ_μ` the mean column of `D`
/// (de Silva & Tenenbaum, "Sparse multidimensional scaling using landmark points", 2004).
pub fn embed_component(fields: &ComponentFields, dim: usize) -> ComponentEmbedding {
    let l = fields.landmarks.len();
    let n = fields.vertices.len();
    let mut out = ComponentEmbedding {
        component: fields.component,
        points: vec![DVec3::ZERO; n],
        eigenvalues: Vec::new(),
    };
    if l < 2 {
        return out;
    }
    let local: Vec<usize> = fields
        .landmarks
        .iter()
        .map(|&v| fields.local(v).unwrap_or(0))
        .collect();
    // Squared distances, symmetrised (fast marching is not exactly symmetric).
    let d = DMatrix::from_fn(l, l, |i, j| {
        let a = fields.fields[i][local[j]];
        let b = fields.fields[j][local[i]];
        0.5 * (a * a + b * b)
    });
    let col_mean: Vec<f64> = (0..l).map(|j| d.column(j).mean()).collect();
    let all_mean = col_mean.iter().sum::<f64>() / l as f64;
    let row_mean: Vec<f64> = (0..l).map(|i| d.row(i).mean()).collect();
    let b = DMatrix::from_fn(l, l, |i, j| {
        -0.5 * (d[(i, j)] - row_mean[i] - col_mean[j] + all_mean)
    });
    let eig = SymmetricEigen::new(b);
    let mut order: Vec<usize> = (0..l).collect();
    order.sort_by(|&i, &j| {
        eig.eigenvalues[j]
            .total_cmp(&eig.eigenvalues[i])
            .then(i.cmp(&j))
    });
    let top = eig.eigenvalues[order[0]];
    // Rows of the pseudo-inverse transpose of the landmark coordinates: v_i / sqrt(λ_i).
    let mut rows: Vec<Vec<f64>> = Vec::new();
    for &k in order.iter().take(dim) {
        let lambda = eig.eigenvalues[k];
        if lambda.is_nan() || lambda <= 1e-12 * top.abs() || lambda <= 0.0 {
            break;
        }
        let s = lambda.sqrt();
        rows.push(eig.eigenvectors.column(k).iter().map(|x| x / s).collect());
        out.eigenvalues.push(lambda);
    }
    // Fixed sign per axis (the eigen solver's sign is arbitrary): the largest-magnitude
    // component of each eigenvector is made positive. The hull does not depend on it, but it
    // keeps the embedding comparable across runs and solvers.
    for r in &mut rows {
        let mut big = 0;
        for (j, x) in r.iter().enumerate() {
            if x.abs() > r[big].abs() {
                big = j;
            }
        }
        if r[big] < 0.0 {
            r.iter_mut().for_each(|x| *x = -*x);
        }
    }
    match rows.len() {
        0 => {}
        1 => place::<1>(&mut out.points, &fields.fields, &col_mean, &rows),
        2 => place::<2>(&mut out.points, &fields.fields, &col_mean, &rows),
        _ => place::<3>(&mut out.points, &fields.fields, &col_mean, &rows),
    }
    out
}

/// The landmark triangulation of every vertex: `p[c] += rows[c][j] * t_j(p)` over the
/// landmarks `j` in order, for the first `K` coordinates (at most 3). Landmark-major: each
/// field is read once, sequentially; the row values are hoisted out of the vertex loop.
fn place<const K: usize>(
    points: &mut [DVec3],
    fields: &[Vec<f64>],
    col_mean: &[f64],
    rows: &[Vec<f64>],
) {
    for (j, f) in fields.iter().enumerate() {
        let m = col_mean[j];
        let r: [f64; K] = std::array::from_fn(|c| rows[c][j]);
        for (p, &dx) in points.iter_mut().zip(f) {
            let t = -0.5 * (dx * dx - m);
            for c in 0..K {
                p[c] += r[c] * t;
            }
        }
    }
}

/// Stage 2 for every component.
pub fn embed(fields: &LandmarkFields, dim: usize) -> Embedding {
    Embedding {
        components: fields
            .components
            .iter()
            .map(|c| embed_component(c, dim))
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use meshseg_mesh_core::VertexId;

    /// Landmark MDS of exact Euclidean distances reproduces the point set up to a rigid motion.
    #[test]
    fn recovers_euclidean_points() {
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let pts: Vec<DVec3> = (0..40)
            .map(|_| DVec3::new(3.0 * rnd(), 2.0 * rnd(), rnd()))
            .collect();
        let landmarks: Vec<usize> = (0..12).collect();
        let fields = ComponentFields {
            component: 0,
            vertices: (0..pts.len()).map(VertexId::new).collect(),
            area: 1.0,
            landmarks: landmarks.iter().map(|&i| VertexId::new(i)).collect(),
            fields: landmarks
                .iter()
                .map(|&l| pts.iter().map(|p| (*p - pts[l]).length()).collect())
                .collect(),
            weights: vec![1.0 / 12.0; 12],
            mean_distance: vec![0.0; pts.len()],
        };
        let e = embed_component(&fields, 3);
        assert_eq!(e.eigenvalues.len(), 3);
        for i in 0..pts.len() {
            for j in 0..pts.len() {
                let a = (pts[i] - pts[j]).length();
                let b = (e.points[i] - e.points[j]).length();
                assert!((a - b).abs() < 1e-9, "{i}-{j}: {a} vs {b}");
            }
        }
    }
}
