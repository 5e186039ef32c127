//! Saint-Venant torsion of a composite, multiply connected cross-section by finite elements
//! (ours; the section analysis otherwise uses the thin-wall estimates: Bredt–Batho
//! γ = 4A_m²t/∮ds for the shell in [`super::thin_wall`], Saint-Venant's γ ≈ A⁴/(4π²J_p) for
//! the core in [`super::geometry`]).
//!
//! # Formulation (warping function)
//!
//! A prismatic bar twisted at the rate θ′ about the z axis has the in-plane displacements
//! u_x = −θ′z y, u_y = θ′z x and the axial displacement u_z = θ′ ω(x, y), ω the warping
//! function. The only strains are γ_xz = θ′(ω_x − y), γ_yz = θ′(ω_y + x), so the strain
//! energy per unit length is ½θ′² D(ω) with
//!
//! ```text
//!   D(ω) = ∫_A G [(ω_x − y)² + (ω_y + x)²] dA ,
//! ```
//!
//! G(x, y) the (piecewise constant) shear modulus. The torsional stiffness is its minimum,
//! D_t = min_ω D(ω) (the warping the section chooses minimises the energy). Its
//! Euler–Lagrange (weak) form is
//!
//! ```text
//!   ∫_A G ∇ω·∇v dA = ∫_A G (y v_x − x v_y) dA    for all v ,
//! ```
//!
//! which contains the traction-free condition on every boundary (outer contour and holes)
//! and the continuity of shear flow across bonded material interfaces as natural
//! conditions. Unlike Prandtl's stress function, no unknown constant per hole is needed, so
//! the same code handles solid, multiply connected and composite sections.
//!
//! # Discretisation
//!
//! Linear (P1) triangles: with the vertex coordinates (x_i, y_i) of a triangle of area A,
//! b_i = y_j − y_k, c_i = x_k − x_j (i, j, k cyclic), ∇φ_i = (b_i, c_i)/(2A), the element
//! matrix, load and polar moment are
//!
//! ```text
//!   K_ij = G (b_i b_j + c_i c_j) / (4A),     f_i = G (ȳ b_i − x̄ c_i) / 2,
//!   J0   = G A/12 · [Σx_i² + (Σx_i)² + Σy_i² + (Σy_i)²]     (= G ∫ (x² + y²) dA, exact),
//! ```
//!
//! (x̄, ȳ) the triangle centroid. ω is defined up to a constant per connected body, so it is
//! fixed at one node of each; then K ω = f is symmetric positive definite and
//!
//! ```text
//!   D_t ≈ D(ω_h) = J0 − 2 ωᵀf + ωᵀKω   (= J0 − ωᵀKω at the solution).
//! ```
//!
//! The energy form is used because it is stationary: an iterative-solver error δω changes the
//! value by δωᵀKδω only, and it is an upper bound for any ω. Since the FE space is a subspace
//! of the admissible warping functions, the FE value converges *from above*, with an error
//! O(h²) for a smooth solution. D_t does not depend on the origin (a change of origin adds a
//! linear function to ω, which P1 represents exactly); the G-weighted centroid is taken as
//! origin to limit cancellation in J0 − ωᵀKω.
//!
//! # Mesh
//!
//! The region contours (closed polygons, either orientation) are split into pieces no longer
//! than the element size h and inserted as constraint edges of a constrained Delaunay
//! triangulation (`spade`), which is then refined (Ruppert/Chew) to a minimum angle of 28°
//! and a maximum triangle area √3/4 · h² (an equilateral triangle of side h), keeping the
//! constraint edges. Each triangle belongs to the innermost polygon containing it: the
//! triangles are grouped into the pieces the constraint edges separate (flood fill), and each
//! piece is classified once by the point-in-polygon test of one of its triangle centroids. A
//! triangle in no polygon, or in a region of zero shear modulus, is a hole and skipped. When
//! the material regions are exactly those of odd nesting depth (e.g. a solid with holes), the
//! other pieces are excluded from refinement.
//!
//! # Solver
//!
//! K is assembled in compressed-row form after a reverse Cuthill–McKee ordering. Its
//! Cholesky factor fills only the envelope of that ordering, which for elongated sections
//! (an airfoil: the levels sweep along the chord) is narrow, so K is factorised directly in
//! the envelope when that is cheap (always for the Bo 105 section); otherwise it is solved
//! by conjugate gradients preconditioned with the incomplete Cholesky factorisation IC(0)
//! (with a diagonal shift if a pivot breaks down), to a relative residual of 1e-12.
//!
//! # Accuracy
//!
//! Measured against closed forms in the tests: the solid ellipse converges as O(h²) (0.1 %
//! at h = b/10, b the semi-minor axis); a rectangle a × b needs h = b/20 for about 0.1 %.
//! Where the material has a re-entrant corner the warping is singular and convergence
//! slower: for the Bo 105 shell alone that is the sharp trailing edge of the core cavity
//! (a nearly 360° corner of the shell), where the shell γ converges only as about h^0.8;
//! its value at h = 1 mm is still within about 0.06 % of the extrapolated limit.

use super::geometry::AirfoilSection;
use super::polygon::{contains_point, signed_area};
use crate::numeric::dot;
use spade::{
    AngleLimit, ConstrainedDelaunayTriangulation, Point2, RefinementParameters, Triangulation,
};
use std::collections::VecDeque;

/// Largest mesh (number of vertices) the solver accepts.
pub const MAX_NODES: usize = 200_000;

/// Element size recommended for the Bo 105 section in [`airfoil_torsion`], m: a quarter of
/// the 2 mm shell thickness. γ_shell, γ_core and the composite D_t are then within about
/// 0.03 % of their extrapolated mesh limits (0.06 % at 1 mm), in about 0.3 s (release).
pub const BO105_ELEMENT_SIZE: f64 = 0.5e-3;

/// Minimum angle of the refined triangles, degrees.
const ANGLE_LIMIT_DEG: f64 = 28.0;

/// Relative residual ‖f − Kω‖/‖f‖ at which conjugate gradients stop.
const CG_TOLERANCE: f64 = 1e-12;

/// A material region of the section: a closed polygon (closed implicitly, either
/// orientation) and the shear modulus inside it. Nested polygons are allowed; a point belongs
/// to the innermost polygon containing it. `shear_modulus = 0` makes the region a hole.
#[derive(Debug, Clone, Copy)]
pub struct Region<'a> {
    /// Vertices of the contour, m.
    pub polygon: &'a [[f64; 2]],
    /// G, Pa (or 1 for a pure torsion constant in m⁴).
    pub shear_modulus: f64,
}

/// Result of [`torsional_stiffness`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Torsion {
    /// D_t = ∫G[(ω_x − y)² + (ω_y + x)²] dA at the FE warping, N m² (m⁴ for G = 1).
    pub stiffness: f64,
    /// Mesh vertices carrying material.
    pub nodes: usize,
    /// Material triangles.
    pub triangles: usize,
    /// Conjugate-gradient iterations (0 when K was factorised directly).
    pub iterations: usize,
}

/// Torsion constants of an [`AirfoilSection`] by finite elements.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionTorsion {
    /// γ_shell: the shell alone (core a hole), G = 1, m⁴.
    pub gamma_shell: f64,
    /// γ_core: the core alone, G = 1, m⁴.
    pub gamma_core: f64,
    /// D_t of the bonded section, G_shell in the shell and G_core in the core, N m².
    pub composite: f64,
    /// Vertices of the (shared) mesh of shell and core.
    pub nodes: usize,
    /// Triangles of that mesh.
    pub triangles: usize,
}

/// FE torsional stiffness D_t of the section made of `regions`, meshed with elements of size
/// `element_size` (m; the contours are split to at most this length, and triangles are no
/// larger than the equilateral triangle of this side).
///
/// Errors (naming the argument and its value): no regions, a polygon with fewer than three
/// distinct vertices, zero area or non-finite coordinates, a negative or non-finite shear
/// modulus, no region with G > 0, crossing contours, `element_size` not positive and finite,
/// or so small that the mesh would exceed [`MAX_NODES`] vertices.
pub fn torsional_stiffness(regions: &[Region], element_size: f64) -> Result<Torsion, String> {
    if regions.is_empty() {
        return Err("regions: empty (need at least one polygon)".into());
    }
    let mut g = Vec::with_capacity(regions.len());
    for (i, r) in regions.iter().enumerate() {
        let s = r.shear_modulus;
        if !s.is_finite() || s < 0.0 {
            return Err(format!(
                "regions[{i}].shear_modulus = {s}: must be finite and non-negative"
            ));
        }
        g.push(s);
    }
    if g.iter().all(|&s| s == 0.0) {
        return Err("regions: every shear_modulus is 0 (no material)".into());
    }
    let polygons: Vec<&[[f64; 2]]> = regions.iter().map(|r| r.polygon).collect();
    let mesh = Mesh::build(&polygons, "regions", element_size, Some(&g))?;
    mesh.stiffness(&g)
}

/// γ_shell (core a hole), γ_core (core alone), both for G = 1, and the D_t of the bonded
/// section (G_shell = `g_shell` in the shell, G_core = `g_core` in the core) of `sec`: the
/// shell is the region between `sec.outer` and `sec.inner`, the core the region inside
/// `sec.inner`. All three use one mesh of size `element_size` (m;
/// [`BO105_ELEMENT_SIZE`] for the Bo 105); the shell thickness should span at least 2–3
/// elements.
pub fn airfoil_torsion(
    sec: &AirfoilSection,
    g_shell: f64,
    g_core: f64,
    element_size: f64,
) -> Result<SectionTorsion, String> {
    if !g_shell.is_finite() || g_shell <= 0.0 {
        return Err(format!("g_shell = {g_shell}: must be positive and finite"));
    }
    if !g_core.is_finite() || g_core < 0.0 {
        return Err(format!(
            "g_core = {g_core}: must be finite and non-negative"
        ));
    }
    let outer = sec.outer.polygon();
    let inner = sec.inner.polygon();
    let polygons: [&[[f64; 2]]; 2] = [&outer, &inner];
    let mesh = Mesh::build(&polygons, "section", element_size, None)?;
    let shell = mesh.stiffness(&[1.0, 0.0])?;
    let core = mesh.stiffness(&[0.0, 1.0])?;
    let composite = if g_core > 0.0 {
        mesh.stiffness(&[g_shell, g_core])?.stiffness
    } else {
        g_shell * shell.stiffness
    };
    Ok(SectionTorsion {
        gamma_shell: shell.stiffness,
        gamma_core: core.stiffness,
        composite,
        nodes: mesh.nodes.len(),
        triangles: mesh.triangles.len(),
    })
}

/// Triangulated regions: vertex coordinates (m, relative to the contours' vertex mean) and
/// the triangles that lie in some polygon, with the index of the innermost one.
struct Mesh {
    nodes: Vec<[f64; 2]>,
    triangles: Vec<([usize; 3], usize)>,
}

type Cdt = ConstrainedDelaunayTriangulation<Point2<f64>>;

/// A polygon checked and cleaned: repeated consecutive (and closing) vertices removed.
fn clean_polygon(name: &str, points: &[[f64; 2]]) -> Result<Vec<[f64; 2]>, String> {
    for (k, p) in points.iter().enumerate() {
        if !p[0].is_finite() || !p[1].is_finite() {
            return Err(format!(
                "{name}[{k}] = [{}, {}]: coordinates must be finite",
                p[0], p[1]
            ));
        }
    }
    let mut v: Vec<[f64; 2]> = Vec::with_capacity(points.len());
    for p in points {
        if v.last() != Some(p) {
            v.push(*p);
        }
    }
    while v.len() > 1 && v.first() == v.last() {
        v.pop();
    }
    if v.len() < 3 {
        return Err(format!(
            "{name}: {} distinct vertices (need at least 3)",
            v.len()
        ));
    }
    let a = signed_area(&v);
    if a == 0.0 || !a.is_finite() {
        return Err(format!("{name}: zero or non-finite area"));
    }
    Ok(v)
}

/// Innermost polygon (smallest |area|) containing `p`.
fn innermost(polygons: &[Vec<[f64; 2]>], areas: &[f64], p: [f64; 2]) -> Option<usize> {
    let mut best: Option<usize> = None;
    for (i, poly) in polygons.iter().enumerate() {
        if contains_point(poly, p) && best.is_none_or(|b| areas[i] < areas[b]) {
            best = Some(i);
        }
    }
    best
}

/// A set of triangles not separated by constraint edges.
struct Piece {
    /// Centroid of its largest triangle, or None if the piece reaches the convex hull
    /// through an edge that is not a constraint, i.e. lies outside every polygon. (Deciding
    /// that by the topology rather than by a centroid matters for the flat hull triangles
    /// between almost collinear contour points, whose centroid lies on the contour.)
    rep: Option<[f64; 2]>,
    /// Total area.
    area: f64,
}

/// For every face index of `cdt` (the outer face 0 included), the piece it belongs to, and
/// the pieces.
fn pieces(cdt: &Cdt) -> (Vec<usize>, Vec<Piece>) {
    const NONE: usize = usize::MAX;
    let mut piece = vec![NONE; cdt.num_all_faces()];
    let mut list = Vec::new();
    let mut queue = VecDeque::new();
    for start in cdt.inner_faces() {
        if piece[start.fix().index()] != NONE {
            continue;
        }
        let id = list.len();
        piece[start.fix().index()] = id;
        queue.push_back(start);
        let (mut best_area, mut best, mut total) = (-1.0, [0.0, 0.0], 0.0);
        let mut outside = false;
        while let Some(face) = queue.pop_front() {
            let area = face.area();
            total += area;
            if area > best_area {
                best_area = area;
                let c = face.center();
                best = [c.x, c.y];
            }
            for e in face.adjacent_edges() {
                if e.is_constraint_edge() {
                    continue;
                }
                match e.rev().face().as_inner() {
                    Some(nb) => {
                        let k = nb.fix().index();
                        if piece[k] == NONE {
                            piece[k] = id;
                            queue.push_back(nb);
                        }
                    }
                    None => outside = true,
                }
            }
        }
        list.push(Piece {
            rep: (!outside).then_some(best),
            area: total,
        });
    }
    (piece, list)
}

impl Mesh {
    /// Mesh `polygons` (named `name[i]` in errors). With `material` (shear modulus per
    /// polygon), pieces without material are excluded from refinement where spade's
    /// odd-winding rule identifies them exactly.
    fn build(
        polygons: &[&[[f64; 2]]],
        name: &str,
        element_size: f64,
        material: Option<&[f64]>,
    ) -> Result<Mesh, String> {
        if !element_size.is_finite() || element_size <= 0.0 {
            return Err(format!(
                "element_size = {element_size}: must be positive and finite"
            ));
        }
        let field = |i: usize| {
            if material.is_some() {
                format!("{name}[{i}].polygon")
            } else {
                format!("{name} polygon {i}")
            }
        };
        let mut polys = Vec::with_capacity(polygons.len());
        for (i, p) in polygons.iter().enumerate() {
            polys.push(clean_polygon(&field(i), p)?);
        }
        // Mesh in coordinates relative to the vertex mean and scaled to unit size: spade's
        // predicates are exact, but the circumcentres of the refinement are not, and
        // coordinates must stay clear of the exponent range its predicates cannot handle.
        let count: usize = polys.iter().map(Vec::len).sum();
        let mut origin = [0.0, 0.0];
        for p in polys.iter().flatten() {
            origin[0] += p[0] / count as f64;
            origin[1] += p[1] / count as f64;
        }
        let scale = polys
            .iter()
            .flatten()
            .map(|p| (p[0] - origin[0]).abs().max((p[1] - origin[1]).abs()))
            .fold(0.0, f64::max);
        let snap = |x: f64| if x.abs() < 1e-30 { 0.0 } else { x };
        for p in polys.iter_mut().flatten() {
            *p = [
                snap((p[0] - origin[0]) / scale),
                snap((p[1] - origin[1]) / scale),
            ];
        }
        let h = element_size / scale;
        let areas: Vec<f64> = polys.iter().map(|p| signed_area(p).abs()).collect();
        // Size checks: the contour vertices now, the refined interior (about 0.8 vertices per
        // equilateral triangle of side h) once the pieces to refine are known.
        let max_area = 3f64.sqrt() / 4.0 * h * h;
        let too_small = |estimate: f64| {
            format!(
                "element_size = {element_size}: too small for this section, the mesh would need about {estimate:.3e} nodes (limit {MAX_NODES})"
            )
        };
        let boundary: f64 = polys
            .iter()
            .map(|p| {
                (0..p.len())
                    .map(|k| {
                        let (a, b) = (p[k], p[(k + 1) % p.len()]);
                        ((b[0] - a[0]).hypot(b[1] - a[1]) / h).ceil()
                    })
                    .sum::<f64>()
            })
            .sum();
        if !boundary.is_finite() || boundary > MAX_NODES as f64 {
            return Err(too_small(boundary));
        }
        // Contours split into pieces of at most h, as constraint edges.
        let mut vertices = Vec::new();
        let mut edges = Vec::new();
        for p in &polys {
            let first = vertices.len();
            for k in 0..p.len() {
                let (a, b) = (p[k], p[(k + 1) % p.len()]);
                let parts = ((b[0] - a[0]).hypot(b[1] - a[1]) / h).ceil().max(1.0) as usize;
                for s in 0..parts {
                    let t = s as f64 / parts as f64;
                    let v = vertices.len();
                    vertices.push(Point2::new(
                        snap(a[0] + t * (b[0] - a[0])),
                        snap(a[1] + t * (b[1] - a[1])),
                    ));
                    edges.push([v, v + 1]);
                }
            }
            if let Some(last) = edges.last_mut() {
                last[1] = first;
            }
        }
        let mut conflict = None;
        let mut cdt = Cdt::try_bulk_load_cdt(vertices, edges, |e| {
            conflict.get_or_insert(e);
        })
        .map_err(|e| format!("{name}: cannot triangulate the contours ({e:?})"))?;
        if conflict.is_some() {
            return Err(format!(
                "{name}: contours cross or overlap (polygons must be simple and nested or disjoint)"
            ));
        }
        // Nested or disjoint polygons only: each polygon encloses exactly its own area (a
        // contour crossing itself at a vertex encloses more), and of two polygons one contains
        // the other or they do not overlap.
        let (_, initial) = pieces(&cdt);
        let inside: Vec<Vec<bool>> = initial
            .iter()
            .map(|p| match p.rep {
                Some(c) => polys.iter().map(|q| contains_point(q, c)).collect(),
                None => vec![false; polys.len()],
            })
            .collect();
        for i in 0..polys.len() {
            let enclosed: f64 = initial
                .iter()
                .zip(&inside)
                .filter(|(_, ins)| ins[i])
                .map(|(p, _)| p.area)
                .sum();
            if (enclosed - areas[i]).abs() > 1e-9 * areas[i] {
                return Err(format!(
                    "{}: contour crosses itself (encloses {:.6e} against a signed area of {:.6e})",
                    field(i),
                    enclosed * scale * scale,
                    areas[i] * scale * scale
                ));
            }
            for j in i + 1..polys.len() {
                let (mut both, mut only_i, mut only_j) = (false, false, false);
                for ins in &inside {
                    both |= ins[i] && ins[j];
                    only_i |= ins[i] && !ins[j];
                    only_j |= ins[j] && !ins[i];
                }
                if both && only_i && only_j {
                    return Err(format!(
                        "{} and {}: contours cross (polygons must be nested or disjoint)",
                        field(i),
                        field(j)
                    ));
                }
            }
        }
        // Exclude the non-material pieces from refinement when spade's rule (odd winding
        // number = inside) gives exactly the material ones.
        let exclude = material.is_some_and(|g| {
            initial.iter().zip(&inside).all(|(p, ins)| match p.rep {
                Some(c) => {
                    let material = innermost(&polys, &areas, c).is_some_and(|r| g[r] > 0.0);
                    material == (ins.iter().filter(|&&b| b).count() % 2 == 1)
                }
                None => true,
            })
        });
        let refined: f64 = initial
            .iter()
            .zip(&inside)
            .filter(|(p, ins)| !exclude || p.rep.is_some() && ins.iter().any(|&b| b))
            .map(|(p, _)| p.area)
            .sum();
        let estimate = cdt.num_vertices() as f64 + 0.8 * refined / max_area;
        if !estimate.is_finite() || estimate > MAX_NODES as f64 {
            return Err(too_small(estimate));
        }
        let params = RefinementParameters::<f64>::new()
            .with_angle_limit(AngleLimit::from_deg(ANGLE_LIMIT_DEG))
            .with_max_allowed_area(max_area)
            // Ignore the numerically flat triangles that almost collinear contour points form
            // on the convex hull (their circumcentres are useless, and spade's point location
            // can fail on them).
            .with_min_required_area(1e-10 * max_area)
            .keep_constraint_edges()
            .exclude_outer_faces(exclude)
            .with_max_additional_vertices(MAX_NODES.saturating_sub(cdt.num_vertices()));
        let result = cdt.refine(params);
        if !result.refinement_complete {
            return Err(format!(
                "element_size = {element_size}: too small for this section, the mesh reached the limit of {MAX_NODES} nodes"
            ));
        }
        let nodes: Vec<[f64; 2]> = cdt
            .vertices()
            .map(|v| {
                let p = v.position();
                [scale * p.x, scale * p.y]
            })
            .collect();
        let (piece, list) = pieces(&cdt);
        let region: Vec<Option<usize>> = list
            .iter()
            .map(|p| p.rep.and_then(|c| innermost(&polys, &areas, c)))
            .collect();
        // Degenerate (numerically flat) triangles carry no area and would make K singular.
        let triangles = cdt
            .inner_faces()
            .filter_map(|f| {
                let r = region[piece[f.fix().index()]]?;
                let v = f.vertices().map(|v| v.fix().index());
                let longest = (0..3)
                    .map(|k| {
                        let (a, b) = (nodes[v[k]], nodes[v[(k + 1) % 3]]);
                        (b[0] - a[0]).hypot(b[1] - a[1])
                    })
                    .fold(0.0, f64::max);
                (tri_area(&nodes, v) > 1e-12 * longest * longest).then_some((v, r))
            })
            .collect();
        Ok(Mesh { nodes, triangles })
    }

    /// D_t with shear modulus `g[r]` in region r (triangles of regions with g = 0 skipped).
    fn stiffness(&self, g: &[f64]) -> Result<Torsion, String> {
        let sys = self.system(g)?;
        let (omega, iterations) = solve(&sys.k, &sys.f)?;
        Ok(Torsion {
            stiffness: sys.energy(&omega),
            nodes: sys.nodes,
            triangles: sys.triangles,
            iterations,
        })
    }

    /// The FE system K ω = f and J0 for the shear moduli `g` (see [`Mesh::stiffness`]).
    fn system(&self, g: &[f64]) -> Result<System, String> {
        // Material triangles, numbered nodes.
        const NONE: usize = usize::MAX;
        let mut local = vec![NONE; self.nodes.len()];
        let mut xy: Vec<[f64; 2]> = Vec::new();
        let mut tris: Vec<([usize; 3], f64)> = Vec::new();
        for &(v, r) in &self.triangles {
            let gr = g[r];
            if gr <= 0.0 {
                continue;
            }
            let mut t = [0; 3];
            for (ti, &vi) in t.iter_mut().zip(&v) {
                if local[vi] == NONE {
                    local[vi] = xy.len();
                    xy.push(self.nodes[vi]);
                }
                *ti = local[vi];
            }
            tris.push((t, gr));
        }
        if tris.is_empty() {
            return Err("no material triangles (every region has shear_modulus 0)".into());
        }
        let n = xy.len();
        // G-weighted centroid as origin.
        let (mut ga, mut gx, mut gy) = (0.0, 0.0, 0.0);
        for &(t, gr) in &tris {
            let a = tri_area(&xy, t);
            let c = tri_centroid(&xy, t);
            ga += gr * a;
            gx += gr * a * c[0];
            gy += gr * a * c[1];
        }
        let (cx, cy) = (gx / ga, gy / ga);
        for p in &mut xy {
            *p = [p[0] - cx, p[1] - cy];
        }
        // One pinned node per connected body (ω is defined up to a constant on each).
        let mut dsu = Dsu::new(n);
        for &(t, _) in &tris {
            dsu.union(t[0], t[1]);
            dsu.union(t[0], t[2]);
        }
        let mut pinned = vec![false; n];
        let mut seen_root = vec![false; n];
        for (i, pin) in pinned.iter_mut().enumerate() {
            let r = dsu.find(i);
            if !seen_root[r] {
                seen_root[r] = true;
                *pin = true;
            }
        }
        // Graph of the free nodes, reverse Cuthill–McKee order.
        let mut adj: Vec<Vec<usize>> = vec![Vec::new(); n];
        for &(t, _) in &tris {
            for a in 0..3 {
                for b in 0..3 {
                    if a != b && !pinned[t[a]] && !pinned[t[b]] {
                        adj[t[a]].push(t[b]);
                    }
                }
            }
        }
        for row in &mut adj {
            row.sort_unstable();
            row.dedup();
        }
        let free: Vec<usize> = (0..n).filter(|&i| !pinned[i]).collect();
        let order = reverse_cuthill_mckee(&adj, &free);
        let mut index = vec![NONE; n];
        for (k, &i) in order.iter().enumerate() {
            index[i] = k;
        }
        let m = order.len();
        // CSR pattern (full symmetric, columns sorted, diagonal included).
        let mut ptr = Vec::with_capacity(m + 1);
        let mut col = Vec::new();
        ptr.push(0);
        for &i in &order {
            let start = col.len();
            col.push(index[i]);
            col.extend(adj[i].iter().map(|&j| index[j]));
            col[start..].sort_unstable();
            ptr.push(col.len());
        }
        drop(adj);
        let mut k = Csr {
            ptr,
            val: vec![0.0; col.len()],
            col,
        };
        let mut f = vec![0.0; m];
        let mut j0 = 0.0;
        for &(t, gr) in &tris {
            let p = t.map(|i| xy[i]);
            let a = tri_area(&xy, t);
            let c = tri_centroid(&xy, t);
            let b = [p[1][1] - p[2][1], p[2][1] - p[0][1], p[0][1] - p[1][1]];
            let cc = [p[2][0] - p[1][0], p[0][0] - p[2][0], p[1][0] - p[0][0]];
            let (sx, sy) = (p[0][0] + p[1][0] + p[2][0], p[0][1] + p[1][1] + p[2][1]);
            let sxx: f64 = p.iter().map(|q| q[0] * q[0] + q[1] * q[1]).sum();
            j0 += gr * a / 12.0 * (sxx + sx * sx + sy * sy);
            for r in 0..3 {
                let ir = index[t[r]];
                if ir == NONE {
                    continue;
                }
                f[ir] += 0.5 * gr * (c[1] * b[r] - c[0] * cc[r]);
                for s in 0..3 {
                    let is = index[t[s]];
                    if is == NONE {
                        continue;
                    }
                    let kij = gr * (b[r] * b[s] + cc[r] * cc[s]) / (4.0 * a);
                    k.add(ir, is, kij);
                }
            }
        }
        Ok(System {
            k,
            f,
            j0,
            nodes: n,
            triangles: tris.len(),
        })
    }
}

/// The assembled FE problem: K (free nodes, reverse Cuthill–McKee order), f, J0.
struct System {
    k: Csr,
    f: Vec<f64>,
    j0: f64,
    nodes: usize,
    triangles: usize,
}

impl System {
    /// D(ω) = J0 − 2ωᵀf + ωᵀKω (stationary at the solution, an upper bound for any ω).
    fn energy(&self, omega: &[f64]) -> f64 {
        let kw = self.k.mul(omega);
        let wf: f64 = omega.iter().zip(&self.f).map(|(w, f)| w * f).sum();
        let wkw: f64 = omega.iter().zip(&kw).map(|(w, k)| w * k).sum();
        self.j0 - 2.0 * wf + wkw
    }
}

fn tri_area(xy: &[[f64; 2]], t: [usize; 3]) -> f64 {
    let (a, b, c) = (xy[t[0]], xy[t[1]], xy[t[2]]);
    0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]))
}

fn tri_centroid(xy: &[[f64; 2]], t: [usize; 3]) -> [f64; 2] {
    let (a, b, c) = (xy[t[0]], xy[t[1]], xy[t[2]]);
    [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0]
}

/// Disjoint-set forest (union by size, path halving).
struct Dsu {
    parent: Vec<usize>,
    size: Vec<usize>,
}

impl Dsu {
    fn new(n: usize) -> Dsu {
        Dsu {
            parent: (0..n).collect(),
            size: vec![1; n],
        }
    }

    fn find(&mut self, mut i: usize) -> usize {
        while self.parent[i] != i {
            self.parent[i] = self.parent[self.parent[i]];
            i = self.parent[i];
        }
        i
    }

    fn union(&mut self, a: usize, b: usize) {
        let (mut a, mut b) = (self.find(a), self.find(b));
        if a == b {
            return;
        }
        if self.size[a] < self.size[b] {
            std::mem::swap(&mut a, &mut b);
        }
        self.parent[b] = a;
        self.size[a] += self.size[b];
    }
}

/// Breadth-first search from `start` over the graph `adj` (each node's new neighbours
/// appended in increasing degree order, as Cuthill–McKee wants); fills `out` with the visit
/// order and returns the index in `out` where the last level begins and the number of
/// levels.
fn bfs(
    adj: &[Vec<usize>],
    start: usize,
    mark: &mut [usize],
    stamp: usize,
    out: &mut Vec<usize>,
) -> (usize, usize) {
    out.clear();
    out.push(start);
    mark[start] = stamp;
    let (mut level_start, mut head, mut last_level, mut count) = (0, 0, 0, 0);
    while level_start < out.len() {
        last_level = level_start;
        count += 1;
        let level_end = out.len();
        while head < level_end {
            let i = out[head];
            head += 1;
            let first = out.len();
            for &j in &adj[i] {
                if mark[j] != stamp {
                    mark[j] = stamp;
                    out.push(j);
                }
            }
            out[first..].sort_by_key(|&j| adj[j].len());
        }
        level_start = level_end;
    }
    (last_level, count)
}

/// Reverse Cuthill–McKee order of the nodes `nodes` of the graph `adj`, each connected
/// component started from a pseudo-peripheral node (George–Liu: repeat the search from a
/// minimum-degree node of the last level while the number of levels grows).
fn reverse_cuthill_mckee(adj: &[Vec<usize>], nodes: &[usize]) -> Vec<usize> {
    let n = adj.len();
    let mut done = vec![false; n];
    let mut mark = vec![usize::MAX; n];
    let mut stamp = 0;
    let mut order = Vec::with_capacity(nodes.len());
    let mut level = Vec::new();
    for &seed in nodes {
        if done[seed] {
            continue;
        }
        let mut start = seed;
        let mut depth = 0;
        for _ in 0..8 {
            stamp += 1;
            let (last, count) = bfs(adj, start, &mut mark, stamp, &mut level);
            if count <= depth {
                break;
            }
            depth = count;
            start = level[last..]
                .iter()
                .copied()
                .min_by_key(|&j| adj[j].len())
                .unwrap_or(start);
        }
        stamp += 1;
        bfs(adj, start, &mut mark, stamp, &mut level);
        for &j in &level {
            done[j] = true;
        }
        order.extend(level.iter().rev());
    }
    order
}

/// Symmetric matrix in compressed-row form (both triangles stored, columns sorted).
struct Csr {
    ptr: Vec<usize>,
    col: Vec<usize>,
    val: Vec<f64>,
}

impl Csr {
    fn add(&mut self, i: usize, j: usize, v: f64) {
        let row = &self.col[self.ptr[i]..self.ptr[i + 1]];
        if let Ok(k) = row.binary_search(&j) {
            self.val[self.ptr[i] + k] += v;
        }
    }

    fn mul(&self, x: &[f64]) -> Vec<f64> {
        let mut y = vec![0.0; self.ptr.len() - 1];
        self.mul_into(x, &mut y);
        y
    }

    fn mul_into(&self, x: &[f64], y: &mut [f64]) {
        for (i, yi) in y.iter_mut().enumerate() {
            *yi = (self.ptr[i]..self.ptr[i + 1])
                .map(|k| self.val[k] * x[self.col[k]])
                .sum();
        }
    }
}

/// Incomplete Cholesky factor L (pattern of the lower triangle of A, diagonal last in each
/// row), A ≈ L Lᵀ.
struct IncompleteCholesky {
    ptr: Vec<usize>,
    col: Vec<usize>,
    val: Vec<f64>,
}

impl IncompleteCholesky {
    /// IC(0) of A + shift·diag(A); None on a non-positive pivot.
    fn factor(a: &Csr, shift: f64) -> Option<IncompleteCholesky> {
        let n = a.ptr.len() - 1;
        let mut ptr = Vec::with_capacity(n + 1);
        let mut col = Vec::new();
        let mut val = Vec::new();
        ptr.push(0);
        for i in 0..n {
            for k in a.ptr[i]..a.ptr[i + 1] {
                let j = a.col[k];
                if j <= i {
                    col.push(j);
                    val.push(if j == i {
                        a.val[k] * (1.0 + shift)
                    } else {
                        a.val[k]
                    });
                }
            }
            ptr.push(col.len());
        }
        for i in 0..n {
            let (ri0, ri1) = (ptr[i], ptr[i + 1]);
            for k in ri0..ri1 {
                let j = col[k];
                // Σ_{m<j} L_im L_jm over the common pattern.
                let (mut p, mut q) = (ri0, ptr[j]);
                let qend = ptr[j + 1] - 1; // exclude the diagonal of row j
                let mut dot = 0.0;
                while p < k && q < qend {
                    match col[p].cmp(&col[q]) {
                        std::cmp::Ordering::Less => p += 1,
                        std::cmp::Ordering::Greater => q += 1,
                        std::cmp::Ordering::Equal => {
                            dot += val[p] * val[q];
                            p += 1;
                            q += 1;
                        }
                    }
                }
                if j < i {
                    val[k] = (val[k] - dot) / val[qend];
                } else {
                    let sq: f64 = val[ri0..k].iter().map(|v| v * v).sum();
                    let d = val[k] - sq;
                    if d.is_nan() || d <= 1e-12 * val[k] || d.is_infinite() {
                        return None;
                    }
                    val[k] = d.sqrt();
                }
            }
        }
        Some(IncompleteCholesky { ptr, col, val })
    }

    /// z = (L Lᵀ)⁻¹ r.
    fn solve(&self, r: &[f64], z: &mut [f64]) {
        let n = self.ptr.len() - 1;
        for i in 0..n {
            let d = self.ptr[i + 1] - 1;
            let mut s = r[i];
            for k in self.ptr[i]..d {
                s -= self.val[k] * z[self.col[k]];
            }
            z[i] = s / self.val[d];
        }
        for i in (0..n).rev() {
            let d = self.ptr[i + 1] - 1;
            z[i] /= self.val[d];
            let zi = z[i];
            for k in self.ptr[i]..d {
                z[self.col[k]] -= self.val[k] * zi;
            }
        }
    }
}

/// Envelope Cholesky factor L (A = L Lᵀ) of a symmetric matrix: row i holds the columns
/// `first[i]..=i` contiguously at `val[start[i]..start[i + 1]]` (the envelope of a profile
/// ordering such as reverse Cuthill–McKee, whose fill stays inside it).
struct Envelope {
    first: Vec<usize>,
    start: Vec<usize>,
    val: Vec<f64>,
}

impl Envelope {
    /// The envelope of the lower triangle of `a` and the factorisation work Σ(i − first_i)²/2.
    fn shape(a: &Csr) -> (Vec<usize>, f64) {
        let n = a.ptr.len() - 1;
        let first: Vec<usize> = (0..n)
            .map(|i| {
                let c = a.col[a.ptr[i]];
                c.min(i)
            })
            .collect();
        let work = first
            .iter()
            .enumerate()
            .map(|(i, &f)| 0.5 * ((i - f) as f64).powi(2))
            .sum();
        (first, work)
    }

    /// Cholesky factorisation within the envelope `first`; None on a non-positive pivot.
    fn factor(a: &Csr, first: Vec<usize>) -> Option<Envelope> {
        let n = first.len();
        let mut start = Vec::with_capacity(n + 1);
        start.push(0);
        for (i, &f) in first.iter().enumerate() {
            start.push(start[i] + i + 1 - f);
        }
        let mut val = vec![0.0; start[n]];
        for i in 0..n {
            for k in a.ptr[i]..a.ptr[i + 1] {
                let j = a.col[k];
                if j <= i {
                    val[start[i] + j - first[i]] = a.val[k];
                }
            }
        }
        for i in 0..n {
            let fi = first[i];
            let (done, rest) = val.split_at_mut(start[i]);
            let row = &mut rest[..i + 1 - fi];
            for j in fi..i {
                let fj = first[j];
                let m0 = fi.max(fj);
                let rj = &done[start[j]..start[j + 1]];
                let d = dot(&row[m0 - fi..j - fi], &rj[m0 - fj..j - fj]);
                row[j - fi] = (row[j - fi] - d) / rj[j - fj];
            }
            let d = row[i - fi] - dot(&row[..i - fi], &row[..i - fi]);
            if d.is_nan() || d <= 1e-14 * row[i - fi].abs() || d.is_infinite() {
                return None;
            }
            row[i - fi] = d.sqrt();
        }
        Some(Envelope { first, start, val })
    }

    /// Solve L Lᵀ x = b in place.
    fn solve(&self, x: &mut [f64]) {
        let n = self.first.len();
        for i in 0..n {
            let fi = self.first[i];
            let row = &self.val[self.start[i]..self.start[i + 1]];
            x[i] = (x[i] - dot(&row[..i - fi], &x[fi..i])) / row[i - fi];
        }
        for i in (0..n).rev() {
            let fi = self.first[i];
            let row = &self.val[self.start[i]..self.start[i + 1]];
            x[i] /= row[i - fi];
            let xi = x[i];
            for (xm, l) in x[fi..i].iter_mut().zip(&row[..i - fi]) {
                *xm -= l * xi;
            }
        }
    }
}

/// Work (multiply–adds) up to which K is factorised directly in its envelope rather than
/// solved iteratively (about 1.5 s at the ~2e9/s measured; the envelope then holds at most
/// √(2·n·work) values, 0.3 GB at the node limit). Elongated sections (an airfoil, a thin
/// shell) have narrow reverse Cuthill–McKee envelopes and stay far below it; they are also
/// the ones where IC(0)-PCG is slow (a thin closed shell, or the shell/core modulus contrast,
/// needs ~1000 iterations). Compact sections with many nodes (a fine disc) go to PCG.
const DIRECT_WORK_LIMIT: f64 = 3e9;

/// Solve K x = f: envelope Cholesky if cheap enough, else (or should it fail) IC(0)-PCG.
/// Returns x and the number of CG iterations (0 for the direct solution).
fn solve(k: &Csr, f: &[f64]) -> Result<(Vec<f64>, usize), String> {
    let (first, work) = Envelope::shape(k);
    if work <= DIRECT_WORK_LIMIT
        && let Some(l) = Envelope::factor(k, first)
    {
        let mut x = f.to_vec();
        l.solve(&mut x);
        return Ok((x, 0));
    }
    pcg(k, f)
}

/// Solve K x = f by IC(0)-preconditioned conjugate gradients to ‖f − Kx‖ ≤ 1e-12 ‖f‖;
/// returns x and the iteration count.
fn pcg(k: &Csr, f: &[f64]) -> Result<(Vec<f64>, usize), String> {
    let n = f.len();
    let mut x = vec![0.0; n];
    let norm_f = f.iter().map(|v| v * v).sum::<f64>().sqrt();
    if n == 0 || norm_f == 0.0 {
        return Ok((x, 0));
    }
    let mut shift = 0.0;
    let ic = loop {
        if let Some(ic) = IncompleteCholesky::factor(k, shift) {
            break ic;
        }
        shift = if shift == 0.0 { 1e-3 } else { shift * 10.0 };
        if shift > 10.0 {
            return Err(
                "torsion solver: incomplete Cholesky failed (matrix not positive definite)".into(),
            );
        }
    };
    let mut r = f.to_vec();
    let mut z = vec![0.0; n];
    ic.solve(&r, &mut z);
    let mut p = z.clone();
    let mut q = vec![0.0; n];
    let mut rz: f64 = r.iter().zip(&z).map(|(a, b)| a * b).sum();
    let max_iter = 10 * n + 100;
    for it in 1..=max_iter {
        k.mul_into(&p, &mut q);
        let pq = dot(&p, &q);
        if pq.is_nan() || pq <= 0.0 {
            return Err(format!(
                "torsion solver: conjugate gradients broke down at iteration {it} (pᵀKp = {pq})"
            ));
        }
        let alpha = rz / pq;
        for i in 0..n {
            x[i] += alpha * p[i];
            r[i] -= alpha * q[i];
        }
        let norm_r = dot(&r, &r).sqrt();
        if norm_r <= CG_TOLERANCE * norm_f {
            return Ok((x, it));
        }
        ic.solve(&r, &mut z);
        let rz_new = dot(&r, &z);
        let beta = rz_new / rz;
        rz = rz_new;
        for i in 0..n {
            p[i] = z[i] + beta * p[i];
        }
    }
    Err(format!(
        "torsion solver: conjugate gradients did not converge in {max_iter} iterations"
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn ellipse(a: f64, b: f64, n: usize) -> Vec<[f64; 2]> {
        (0..n)
            .map(|k| {
                let t = 2.0 * PI * k as f64 / n as f64;
                [a * t.cos(), b * t.sin()]
            })
            .collect()
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a / b - 1.0).abs()
    }

    fn solid(poly: &[[f64; 2]], h: f64) -> Torsion {
        torsional_stiffness(
            &[Region {
                polygon: poly,
                shear_modulus: 1.0,
            }],
            h,
        )
        .unwrap()
    }

    /// Solid ellipse: J = π a³b³/(a² + b²) (warping ω = −(a² − b²)/(a² + b²)·xy). The 400-gon
    /// is inscribed (relative area defect (2π/400)²/6 ≈ 4e-5), so within 0.1 % the error is
    /// the FE one, which decreases when the element size is halved (O(h²), from above).
    #[test]
    fn solid_ellipse() {
        let (a, b) = (0.1f64, 0.02f64);
        let exact = PI * a.powi(3) * b.powi(3) / (a * a + b * b);
        let poly = ellipse(a, b, 400);
        let coarse = solid(&poly, 0.002);
        let fine = solid(&poly, 0.001);
        let (e1, e2) = (rel(coarse.stiffness, exact), rel(fine.stiffness, exact));
        println!(
            "ellipse: exact {exact:.6e}, h=2mm {:.6e} ({e1:.2e}, {} nodes), h=1mm {:.6e} ({e2:.2e}, {} nodes)",
            coarse.stiffness, coarse.nodes, fine.stiffness, fine.nodes
        );
        assert!(e2 < 1e-3, "ellipse error {e2}");
        assert!(e2 < e1, "no convergence: {e1} then {e2}");
        assert!(
            fine.stiffness > exact * (1.0 - 1e-4),
            "FE below the exact value"
        );
    }

    /// Thick tube R = 1, r = 0.6 as 200-gons (the hole a region of G = 0): J = π/2 (R⁴ − r⁴).
    /// The inscribed regular n-gon has the polar moment π/2 (1 − α²/3 + …), α = 2π/n, a
    /// deficit of 3.3e-4 for n = 200; with the FE error 0.1 % in all.
    #[test]
    fn thick_tube() {
        let (ro, ri) = (1.0f64, 0.6f64);
        let outer = ellipse(ro, ro, 200);
        let inner = ellipse(ri, ri, 200);
        let t = torsional_stiffness(
            &[
                Region {
                    polygon: &outer,
                    shear_modulus: 1.0,
                },
                Region {
                    polygon: &inner,
                    shear_modulus: 0.0,
                },
            ],
            0.05,
        )
        .unwrap();
        let exact = PI / 2.0 * (ro.powi(4) - ri.powi(4));
        println!(
            "tube: exact {exact:.6e}, FE {:.6e} ({:.2e}), {} nodes",
            t.stiffness,
            rel(t.stiffness, exact),
            t.nodes
        );
        assert!(rel(t.stiffness, exact) < 1e-3);
    }

    /// Bonded concentric circles, inner disc G1, outer ring G2: the section stays
    /// axisymmetric, ω = 0, D = G1 π r⁴/2 + G2 π (R⁴ − r⁴)/2 exactly; a wrong composite
    /// assembly (region assignment or moduli) would be off by far more than the 200-gon's 0.1 %.
    #[test]
    fn bonded_circles() {
        let (ro, ri, g1, g2) = (1.0f64, 0.5f64, 3.0, 0.25);
        let outer = ellipse(ro, ro, 200);
        let inner = ellipse(ri, ri, 200);
        let t = torsional_stiffness(
            &[
                Region {
                    polygon: &outer,
                    shear_modulus: g2,
                },
                Region {
                    polygon: &inner,
                    shear_modulus: g1,
                },
            ],
            0.05,
        )
        .unwrap();
        let exact = g1 * PI * ri.powi(4) / 2.0 + g2 * PI * (ro.powi(4) - ri.powi(4)) / 2.0;
        println!(
            "bonded circles: exact {exact:.6e}, FE {:.6e} ({:.2e})",
            t.stiffness,
            rel(t.stiffness, exact)
        );
        assert!(rel(t.stiffness, exact) < 1e-3);
    }

    /// Rectangle a × b (a/b = 4 and 10): Timoshenko's series
    /// J = a b³ [1/3 − (64/π⁵)(b/a) Σ_{n odd} tanh(nπa/2b)/n⁵]. The polygon is exact; the
    /// warping is smooth enough (convex corners) for O(h²): h = b/10 gives 0.48 %, h = b/20
    /// about 0.12 %.
    #[test]
    fn rectangles() {
        for ratio in [4.0, 10.0] {
            let b = 0.01;
            let a = ratio * b;
            let series: f64 = (0..50)
                .map(|k| {
                    let n = (2 * k + 1) as f64;
                    (n * PI * a / (2.0 * b)).tanh() / n.powi(5)
                })
                .sum();
            let exact = a * b.powi(3) * (1.0 / 3.0 - 64.0 / PI.powi(5) * (b / a) * series);
            let poly = [[0.0, 0.0], [a, 0.0], [a, b], [0.0, b]];
            let t = solid(&poly, b / 20.0);
            println!(
                "rectangle {ratio}:1: exact {exact:.6e}, FE {:.6e} ({:.2e})",
                t.stiffness,
                rel(t.stiffness, exact)
            );
            assert!(rel(t.stiffness, exact) < 5e-3);
            assert!(t.stiffness > exact, "FE below the exact value");
        }
    }

    /// Two disjoint rectangles: each body warps on its own (one pinned node each), so D is the
    /// sum of the two values computed separately (to the solver tolerance; both meshes see
    /// the same contour splits but not the same interior points, hence 1e-3).
    #[test]
    fn disjoint_bodies_add() {
        let a = [[0.0, 0.0], [0.04, 0.0], [0.04, 0.01], [0.0, 0.01]];
        let b = [[0.06, 0.0], [0.08, 0.0], [0.08, 0.02], [0.06, 0.02]];
        let h = 0.0005;
        let both = torsional_stiffness(
            &[
                Region {
                    polygon: &a,
                    shear_modulus: 1.0,
                },
                Region {
                    polygon: &b,
                    shear_modulus: 2.0,
                },
            ],
            h,
        )
        .unwrap();
        let sum = solid(&a, h).stiffness + 2.0 * solid(&b, h).stiffness;
        assert!(
            rel(both.stiffness, sum) < 1e-3,
            "{} vs {sum}",
            both.stiffness
        );
    }

    /// The envelope Cholesky and IC(0)-PCG solve the same system to the same energy.
    #[test]
    fn direct_and_iterative_solvers_agree() {
        let poly = ellipse(1.0, 0.5, 200);
        let mesh = Mesh::build(&[&poly], "test", 0.03, None).unwrap();
        let sys = mesh.system(&[1.0]).unwrap();
        let (first, work) = Envelope::shape(&sys.k);
        assert!(work < DIRECT_WORK_LIMIT);
        let mut x = sys.f.clone();
        Envelope::factor(&sys.k, first).unwrap().solve(&mut x);
        let (y, it) = pcg(&sys.k, &sys.f).unwrap();
        assert!(it > 0);
        let (d, p) = (sys.energy(&x), sys.energy(&y));
        assert!(rel(p, d) < 1e-10, "direct {d}, pcg {p}");
        // The ellipse's closed form, within the mesh's discretisation error.
        let exact = PI / (1.0 + 0.25) * 0.125;
        assert!(rel(d, exact) < 1e-2, "{d} vs {exact}");
    }

    /// A sweep of element sizes and rotations for regular polygons (solid, and as a tube
    /// whose hole is a G = 0 region): every mesh succeeds (no panic in the mesher, whose
    /// point location once failed on the flat hull triangles of collinear contour points)
    /// and is close to the circle's closed form.
    #[test]
    fn size_sweep_is_robust() {
        for n in [50, 100, 200] {
            for k in 0..10 {
                let h = 0.04 * 1.25f64.powi(k);
                for rot in [0.0, 0.1] {
                    let outer: Vec<[f64; 2]> = (0..n)
                        .map(|i| {
                            let t = 2.0 * PI * i as f64 / n as f64 + rot;
                            [t.cos(), t.sin()]
                        })
                        .collect();
                    let inner: Vec<[f64; 2]> =
                        outer.iter().map(|p| [0.5 * p[0], 0.5 * p[1]]).collect();
                    let disc = solid(&outer, h).stiffness;
                    assert!(rel(disc, PI / 2.0) < 0.02, "n {n} h {h}: {disc}");
                    let tube = torsional_stiffness(
                        &[
                            Region {
                                polygon: &outer,
                                shear_modulus: 1.0,
                            },
                            Region {
                                polygon: &inner,
                                shear_modulus: 0.0,
                            },
                        ],
                        h,
                    )
                    .unwrap()
                    .stiffness;
                    let exact = PI / 2.0 * (1.0 - 0.0625);
                    assert!(rel(tube, exact) < 0.02, "n {n} h {h}: tube {tube}");
                }
            }
        }
    }

    /// Bo 105 section: Bredt–Batho within 4 % of the FE shell γ (thin-wall theory neglects
    /// terms O(t/c) and the thick trailing-edge wedge), Saint-Venant's estimate within 10 % of
    /// the FE core γ; bonding can only stiffen (the joint minimum is over a smaller set of
    /// warping functions than the two separate ones). Mesh convergence: halving the element
    /// size from 1 mm to 0.5 mm changes each value by less than 0.1 %.
    #[test]
    fn bo105_section() {
        let sec = AirfoilSection::new("NACA23012", 0.27, 0.002, 0.1812, 200).unwrap();
        let (g_shell, g_core) = (1.0, 0.004);
        let run = |h: f64| {
            let start = std::time::Instant::now();
            let t = airfoil_torsion(&sec, g_shell, g_core, h).unwrap();
            println!(
                "Bo 105, h = {h:e} m: γ_shell {:.5e}, γ_core {:.5e}, composite {:.5e} G_shell, {} nodes, {} triangles, {:.3} s",
                t.gamma_shell,
                t.gamma_core,
                t.composite,
                t.nodes,
                t.triangles,
                start.elapsed().as_secs_f64()
            );
            t
        };
        let coarse = run(1e-3);
        let t = run(BO105_ELEMENT_SIZE);
        println!(
            "Bredt–Batho {:.5e} ({:+.2} %), Saint-Venant core {:.5e} ({:+.2} %), G_s γ_s + G_c γ_c {:.5e}",
            sec.cell.torsion_constant,
            100.0 * (sec.cell.torsion_constant / t.gamma_shell - 1.0),
            sec.gamma_core,
            100.0 * (sec.gamma_core / t.gamma_core - 1.0),
            g_shell * t.gamma_shell + g_core * t.gamma_core
        );
        assert!(rel(coarse.gamma_shell, t.gamma_shell) < 1e-3);
        assert!(rel(coarse.gamma_core, t.gamma_core) < 1e-3);
        assert!(rel(coarse.composite, t.composite) < 1e-3);
        assert!(rel(sec.cell.torsion_constant, t.gamma_shell) < 0.04);
        assert!(rel(sec.gamma_core, t.gamma_core) < 0.10);
        assert!(t.composite >= g_shell * t.gamma_shell + g_core * t.gamma_core);
    }

    /// Bad input gives an error naming the argument and its value, never a panic.
    #[test]
    fn bad_inputs_are_named() {
        fn reg(polygon: &[[f64; 2]], shear_modulus: f64) -> Region<'_> {
            Region {
                polygon,
                shear_modulus,
            }
        }
        let err = |r: &[Region], h: f64| torsional_stiffness(r, h).unwrap_err();
        let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let sq = &square[..];
        assert!(err(&[], 0.1).starts_with("regions: empty"));
        assert!(err(&[reg(&[], 1.0)], 0.1).starts_with("regions[0].polygon: 0 distinct"));
        assert!(err(&[reg(sq, 1.0)], 0.0).starts_with("element_size = 0:"));
        assert!(err(&[reg(sq, 1.0)], f64::NAN).starts_with("element_size = NaN"));
        let e = err(&[reg(sq, 1.0)], 1e-4);
        assert!(e.starts_with("element_size = 0.0001: too small"), "{e}");
        assert!(err(&[reg(sq, -2.0)], 0.1).starts_with("regions[0].shear_modulus = -2"));
        assert!(err(&[reg(sq, f64::NAN)], 0.1).starts_with("regions[0].shear_modulus = NaN"));
        assert!(err(&[reg(sq, 0.0)], 0.1).contains("no material"));
        let nan = [[0.0, 0.0], [f64::NAN, 0.0], [1.0, 1.0]];
        let e = err(&[reg(sq, 1.0), reg(&nan, 1.0)], 0.1);
        assert!(e.starts_with("regions[1].polygon[1] = [NaN, 0]"), "{e}");
        let line = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]];
        assert!(err(&[reg(&line, 1.0)], 0.1).contains("zero or non-finite area"));
        let twice = [[0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [0.0, 0.0]];
        assert!(err(&[reg(&twice, 1.0)], 0.1).contains("2 distinct"));
        // A self-intersecting polygon (bow tie) and two crossing ones.
        let bow = [[0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 1.0]];
        assert!(err(&[reg(&bow, 1.0)], 0.1).contains("cross"));
        let shifted = [[0.5, 0.5], [1.5, 0.5], [1.5, 1.5], [0.5, 1.5]];
        let e = err(&[reg(sq, 1.0), reg(&shifted, 1.0)], 0.1);
        assert!(
            e.starts_with("regions[0].polygon and regions[1].polygon: contours cross"),
            "{e}"
        );
        // Crossing itself at a vertex (no crossing edges for the triangulation to report).
        let eight = [
            [0.0, 0.0],
            [1.0, 1.0],
            [2.0, 2.0],
            [2.0, 0.0],
            [1.0, 1.0],
            [0.0, 3.0],
        ];
        let e = err(&[reg(&eight, 1.0)], 0.1);
        assert!(
            e.starts_with("regions[0].polygon: contour crosses itself"),
            "{e}"
        );
        let sec = AirfoilSection::new("NACA23012", 0.27, 0.002, 0.1812, 200).unwrap();
        let e = airfoil_torsion(&sec, 0.0, 1.0, 1e-3).unwrap_err();
        assert!(e.starts_with("g_shell = 0"), "{e}");
        let e = airfoil_torsion(&sec, 1.0, f64::INFINITY, 1e-3).unwrap_err();
        assert!(e.starts_with("g_core = inf"), "{e}");
        let e = airfoil_torsion(&sec, 1.0, 1.0, -1.0).unwrap_err();
        assert!(e.starts_with("element_size = -1"), "{e}");
        let e = airfoil_torsion(&sec, 1.0, 1.0, 1e-5).unwrap_err();
        assert!(e.contains("too small"), "{e}");
    }
}
