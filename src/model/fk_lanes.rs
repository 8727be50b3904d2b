//! [`fk::solve`] for many joint points at once, four in the lanes of one vector register
//! ([`super::lanes`]): about twice the throughput of one point at a time on a CPU with AVX2.
//!
//! Each lane performs the scalar solver's operations in the same order, so every answer is bit
//! for bit [`fk::solve`]'s (the tests check this on a million joint points of every kind). The
//! common path runs in the lanes: the elimination, the cubic, its discriminant and roots
//! ([`super::cubic_lanes`]), each root's pair member and the check that it is at rounding level
//! already, in the arithmetic the scalar solver makes that pair in: real for a real solution,
//! real on `(eta, c, sigma)` for a pair of imaginary shape `(j eta, c, j sigma)` (from a real
//! root beyond `[-1, 1]`: three pairs in four at typical joint points), complex otherwise. The
//! angles are taken in the lanes too ([`super::atan2`], [`super::logarithm`]); the partners
//! and the canonical order are then made per lane by the scalar code itself. A lane that needs
//! one of the scalar solver's rarer paths is solved by [`fk::solve`] instead: next to a
//! quadruple point, a complex pair that rounding put on the real axis, or a start above
//! rounding level (where Newton's method would take a step).

use super::algebraic;
use super::atan2;
use super::cubic_lanes;
use super::design::{Design, Elimination as EliminationOf};
use super::fk::{self, ForwardKinematics, Solution};
use super::lanes::{Complex, Mask, Real, WIDTH};
use super::logarithm;
use super::quadruple;
use num_complex::Complex64;
use std::mem::MaybeUninit;

/// [`Design::elimination`]'s `P, Q, R, S` in lanes.
type Elimination = EliminationOf<Real>;

/// The six solutions at each of `points`, for one design; the same as [`fk::solve`] at each.
pub fn solve_many(design: &Design, points: &[(f64, f64)]) -> Vec<ForwardKinematics> {
    let mut out = Vec::with_capacity(points.len());
    solve_each(
        points.len(),
        |i| (*design, points[i].0, points[i].1),
        &mut out,
    );
    out
}

/// The six solutions for each of `count` requests `request(i) = (design, l1, l2)`, appended to
/// `out` in order; the same as [`fk::solve`] for each. Lengths should satisfy
/// [`fk::check_lengths`].
pub fn solve_each(
    count: usize,
    request: impl Fn(usize) -> (Design, f64, f64),
    out: &mut Vec<ForwardKinematics>,
) {
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, as just checked.
        unsafe { solve_each_avx2(count, request, out) };
        return;
    }
    solve_each_lanes(count, request, out);
}

/// [`solve_each_lanes`] compiled for AVX2, so that the four lanes are one register.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn solve_each_avx2(
    count: usize,
    request: impl Fn(usize) -> (Design, f64, f64),
    out: &mut Vec<ForwardKinematics>,
) {
    solve_each_lanes(count, request, out);
}

/// The requests sorted by the shape of their cubic's roots (four real solutions; three real
/// roots but no real solution; one real root and a complex pair), so that the lanes of a group
/// mostly take the same paths and a path no lane takes is skipped; each answer goes to its
/// request's place. Requests next to a quadruple point go straight to [`fk::solve`].
#[inline(always)]
fn solve_each_lanes(
    count: usize,
    request: impl Fn(usize) -> (Design, f64, f64),
    out: &mut Vec<ForwardKinematics>,
) {
    out.reserve(count);
    let answers = &mut out.spare_capacity_mut()[..count];
    let mut classes: [Vec<usize>; 3] = std::array::from_fn(|_| Vec::with_capacity(count));
    for start in (0..count).step_by(WIDTH) {
        let group: [(Design, f64, f64); WIDTH] =
            std::array::from_fn(|i| request((start + i).min(count - 1)));
        let (d, l1, l2) = lanes_of(&group);
        let (three_real_roots, four_real) = shape(&elimination(&d, l1, l2).cubic());
        for i in 0..WIDTH.min(count - start) {
            // Next to a quadruple point the scalar solver takes a path of its own: solved at
            // once, with no work in the lanes.
            let (design, l1, l2) = &group[i];
            if quadruple::neighbourhood(design, *l1, *l2).is_some() {
                answers[start + i].write(fk::solve(design, *l1, *l2));
                continue;
            }
            let class = if four_real.lane(i) {
                0
            } else if three_real_roots.lane(i) {
                1
            } else {
                2
            };
            classes[class].push(start + i);
        }
    }
    for indices in &classes {
        for slots in indices.chunks(WIDTH) {
            // A short last group repeats its last request in the spare lanes.
            let group: [(Design, f64, f64); WIDTH] =
                std::array::from_fn(|i| request(slots[i.min(slots.len() - 1)]));
            solve_four(&group, slots, answers);
        }
    }
    // SAFETY: every answer's place was written above: each request next to a quadruple point
    // at once, each other one in the group of its class, in `solve_four`, which writes every
    // slot it is given. (`ForwardKinematics` is `Copy`: nothing is dropped.)
    unsafe { out.set_len(out.len() + count) };
}

/// The designs and lengths of four requests, in lanes.
#[inline(always)]
fn lanes_of(group: &[(Design, f64, f64); WIDTH]) -> (Designs, Real, Real) {
    let lanes = |f: &dyn Fn(&(Design, f64, f64)) -> f64| Real(group.each_ref().map(f));
    let d = Designs {
        a1: lanes(&|g| g.0.a1),
        a2: lanes(&|g| g.0.a2),
        b1: lanes(&|g| g.0.b1),
        b2: lanes(&|g| g.0.b2),
    };
    (d, lanes(&|g| g.1), lanes(&|g| g.2))
}

/// The designs of the four lanes.
#[derive(Clone, Copy)]
struct Designs {
    a1: Real,
    a2: Real,
    b1: Real,
    b2: Real,
}

/// What the scalar solver does with one root of the cubic in one lane.
#[derive(Clone, Copy, PartialEq, Eq)]
enum RootUse {
    /// A real pair (the root clamped into `[-1, 1]`), built and polished in real arithmetic.
    Real,
    /// A complex pair, in complex arithmetic.
    Complex,
    /// A pair of imaginary shape `(j eta, c, j sigma)` (a real root beyond `[-1, 1]`), in real
    /// arithmetic on `(eta, c, sigma)`.
    Imaginary,
    /// The conjugate of the pair before it (the root is that one's conjugate).
    Conjugate,
}

/// The requests of `group`, each as [`fk::solve`] answers it, into `out` at `slots` (one a
/// lane; lanes beyond them are spare).
#[inline(always)]
fn solve_four(
    group: &[(Design, f64, f64); WIDTH],
    slots: &[usize],
    out: &mut [MaybeUninit<ForwardKinematics>],
) {
    let (d, l1, l2) = lanes_of(group);
    let e = elimination(&d, l1, l2);
    let coefficients = e.cubic();
    let four_real = shape(&coefficients).1;
    let roots = cubic_lanes::roots(coefficients);

    // The scalar solver's choices, lane by lane: which roots give real pairs, which lanes take
    // one of its rarer paths.
    let mut fallback = [false; WIDTH];
    let mut uses = [[RootUse::Complex; 3]; WIDTH];
    let mut starts = roots;
    for i in 0..WIDTH {
        // (Requests next to a quadruple point were solved before the lanes: see
        // `solve_each_lanes`.)
        let lane_roots = roots.map(|r| r.lane(i));
        if !four_real.lane(i) && lane_roots[1].im == 0.0 {
            let (x2, x3) = (lane_roots[1].re, lane_roots[2].re);
            // A complex pair merged by rounding: the scalar solver splits it.
            fallback[i] = x2.abs() <= 1.0 && x3.abs() <= 1.0;
        }
        let mut real_root = [false; 3];
        if four_real.lane(i) {
            let distance_to_interval = |z: Complex64| z.im.abs() + (z.re.abs() - 1.0).max(0.0);
            let distances = lane_roots.map(distance_to_interval);
            let farthest = (0..3).fold(0, |f, k| if distances[k] > distances[f] { k } else { f });
            for k in (0..3).filter(|&k| k != farthest) {
                starts[k].re.0[i] = lane_roots[k].re.clamp(-1.0, 1.0);
                starts[k].im.0[i] = 0.0;
                real_root[k] = true;
            }
        }
        for k in 0..3 {
            uses[i][k] = if real_root[k] {
                RootUse::Real
            } else if k == 2
                && !real_root[1]
                && lane_roots[2].im != 0.0
                && lane_roots[2] == lane_roots[1].conj()
            {
                RootUse::Conjugate
            } else if fk::has_imaginary_shape(e.p.0[i], e.q.0[i], lane_roots[k]) {
                RootUse::Imaginary
            } else {
                RootUse::Complex
            };
        }
    }

    // Each root's pair member in the lanes, and whether it is at rounding level already (no
    // Newton step to take), then its angle. A lane's roots of each use are taken in turn, the
    // j-th real (or complex) root of every lane in one pass: four lanes with four real
    // solutions each need two real passes and one complex pass, where going root by root
    // would take up to three of each.
    let mut pass_of = [[0_usize; 3]; WIDTH];
    let mut real_roots = [[0_usize; 3]; WIDTH];
    let mut imaginary_roots = [[0_usize; 3]; WIDTH];
    let mut complex_roots = [[0_usize; 3]; WIDTH];
    let mut real_count = [0_usize; WIDTH];
    let mut imaginary_count = [0_usize; WIDTH];
    let mut complex_count = [0_usize; WIDTH];
    for i in (0..WIDTH).filter(|&i| !fallback[i]) {
        for k in 0..3 {
            let (roots, count) = match uses[i][k] {
                RootUse::Real => (&mut real_roots[i], &mut real_count[i]),
                RootUse::Imaginary => (&mut imaginary_roots[i], &mut imaginary_count[i]),
                RootUse::Complex => (&mut complex_roots[i], &mut complex_count[i]),
                RootUse::Conjugate => continue,
            };
            roots[*count] = k;
            pass_of[i][k] = *count;
            *count += 1;
        }
    }
    let mut real_passes: [Option<([Real; 3], Real)>; 3] = [None; 3];
    let mut imaginary_passes: [Option<([Real; 3], Complex)>; 3] = [None; 3];
    let mut complex_passes: [Option<([Complex; 3], Complex)>; 3] = [None; 3];
    for j in 0..3 {
        let taking =
            |count: &[usize; WIDTH]| Mask::from_lanes(std::array::from_fn(|i| j < count[i]));
        let real = taking(&real_count);
        if real.any() {
            let psi = Real(std::array::from_fn(|i| starts[real_roots[i][j]].re.0[i]));
            let x = real_pair_member(&e, psi);
            let settled = real_at_rounding_level(&d, l1, l2, x);
            for (i, off) in fallback.iter_mut().enumerate() {
                *off |= real.lane(i) && !settled.lane(i);
            }
            real_passes[j] = Some((x, real_angles_of(x[1], x[2])));
        }
        let imaginary = taking(&imaginary_count);
        if imaginary.any() {
            let psi = Real(std::array::from_fn(|i| {
                starts[imaginary_roots[i][j]].re.0[i]
            }));
            let x = imaginary_pair_member(&e, psi);
            let settled = imaginary_at_rounding_level(&d, l1, l2, x);
            for (i, off) in fallback.iter_mut().enumerate() {
                *off |= imaginary.lane(i) && !settled.lane(i);
            }
            imaginary_passes[j] = Some((x, imaginary_angles_of(x[1], x[2])));
        }
        let complex = taking(&complex_count);
        if complex.any() {
            let k = |i: usize| complex_roots[i][j];
            let psi = Complex {
                re: Real(std::array::from_fn(|i| starts[k(i)].re.0[i])),
                im: Real(std::array::from_fn(|i| starts[k(i)].im.0[i])),
            };
            let x = pair_member(&e, psi);
            let settled = complex_at_rounding_level(&d, l1, l2, x);
            for (i, off) in fallback.iter_mut().enumerate() {
                *off |= complex.lane(i) && !settled.lane(i);
            }
            complex_passes[j] = Some((x, complex_angles_of(x[1], x[2])));
        }
    }

    for (i, (&slot, (design, l1, l2))) in slots.iter().zip(group).enumerate() {
        if fallback[i] {
            out[slot].write(fk::solve(design, *l1, *l2));
            continue;
        }
        let mut solutions = [fk::PLACEHOLDER; 6];
        for k in 0..3 {
            let solution = |[y, c, s]: [Complex64; 3], phi: Complex64, real: bool| Solution {
                y,
                phi,
                cos_phi: c,
                sin_phi: s,
                real,
            };
            let j = pass_of[i][k];
            let pair = match (
                uses[i][k],
                real_passes[j],
                imaginary_passes[j],
                complex_passes[j],
            ) {
                (RootUse::Real, Some((x, phi)), _, _) => {
                    let x = x.map(|v| Complex64::new(v.0[i], 0.0));
                    fk::with_partner(solution(x, Complex64::new(phi.0[i], 0.0), true))
                }
                (RootUse::Imaginary, _, Some(([eta, c, sigma], phi)), _) => {
                    let x = algebraic::from_imaginary_parts([eta.0[i], c.0[i], sigma.0[i]]);
                    fk::with_partner(solution(x, phi.lane(i), false))
                }
                (RootUse::Complex, _, _, Some((x, phi))) => {
                    fk::with_partner(solution(x.map(|v| v.lane(i)), phi.lane(i), false))
                }
                _ => [fk::conjugate(&solutions[2]), fk::conjugate(&solutions[3])],
            };
            [solutions[2 * k], solutions[2 * k + 1]] = pair;
        }
        let real_count = if four_real.lane(i) { 4 } else { 0 };
        let real_pairs = uses[i].map(|u| u == RootUse::Real);
        fk::write_in_canonical_order(&mut out[slot], *l1, *l2, &solutions, real_pairs, real_count);
    }
}

/// `fk::angles::real_angle` in lanes.
#[inline(always)]
fn real_angles_of(c: Real, s: Real) -> Real {
    atan2::atan2(s, c).map(fk::wrap_angle)
}

/// [`fk::angle_of`] in lanes.
#[inline(always)]
fn complex_angles_of(c: Complex, s: Complex) -> Complex {
    let j = Complex {
        re: Real::splat(0.0),
        im: Real::splat(1.0),
    };
    let js = j * s;
    let (e, f) = (c + js, c - js);
    let (e_modulus, f_modulus) = (e.norm_sqr(), f.norm_sqr());
    let outside = e_modulus.ge(Real::splat(1.0));
    let z = outside.select_complex(e, f);
    let angle = atan2::atan2(z.im, z.re);
    let re = outside.select(angle, -angle).map(fk::wrap_angle);
    let ln = logarithm::ln(outside.select(e_modulus, f_modulus));
    let im = outside.select(-0.5 * ln, 0.5 * ln);
    Complex { re, im }
}

/// `fk::angles::imaginary_angle` in lanes.
#[inline(always)]
fn imaginary_angles_of(c: Real, sigma: Real) -> Complex {
    let zero = Real::splat(0.0);
    let (e, f) = (c - sigma, c + sigma);
    let (e_modulus, f_modulus) = (e * e, f * f);
    let outside = e_modulus.ge(Real::splat(1.0));
    let positive = outside.select(e, f).gt(zero);
    let zero_angle = outside.select(zero, Real::splat(-0.0));
    let re = positive.select(zero_angle, Real::splat(std::f64::consts::PI));
    let ln = logarithm::ln(outside.select(e_modulus, f_modulus));
    let im = outside.select(-0.5 * ln, 0.5 * ln);
    Complex { re, im }
}

/// [`Design::elimination`] in lanes.
#[inline(always)]
fn elimination(d: &Designs, l1: Real, l2: Real) -> Elimination {
    Elimination::of([d.a1, d.a2, d.b1, d.b2], l1, l2)
}

/// Whether each cubic's discriminant is positive (three real roots), and
/// [`singular::real_count_of_cubic`](super::singular::real_count_of_cubic) `== 4`.
#[inline(always)]
fn shape(c: &[Real; 4]) -> (Mask, Mask) {
    let [a, b, cc, dd] = *c;
    let disc = 18.0 * a * b * cc * dd - 4.0 * b * b * b * dd + b * b * cc * cc
        - 4.0 * a * cc * cc * cc
        - 27.0 * a * a * dd * dd;
    let (c3, c2, c1, c0) = (a, b, cc, dd);
    let g1 = 3.0 * c3 - c2 - c1 + 3.0 * c0;
    let g2 = -3.0 * c3 - c2 + c1 + 3.0 * c0;
    let zero = Real::splat(0.0);
    let three = disc.gt(zero);
    (three, three & (g1.gt(zero) | g2.gt(zero)))
}

/// `fk`'s `sqrt_of_w_first` in lanes.
#[inline(always)]
fn sqrt_of_w_first(e: &Elimination, psi2: Real, w2: Real, t2: Real) -> Mask {
    let size_w = 1.0 + psi2;
    let size_t = e.p.abs() + e.q.abs() * psi2.sqrt();
    (w2 * size_t * size_t).ge(t2 * size_w * size_w)
}

/// `fk`'s `real_pair_member` in lanes: one square root (of `1 - psi^2` or of `P + Q psi`,
/// whichever the lane's `sqrt_of_w_first` picks) and one division for the other unknown, the
/// other square root only in a lane where the first is zero.
#[inline(always)]
fn real_pair_member(e: &Elimination, psi: Real) -> [Real; 3] {
    let zero = Real::splat(0.0);
    let w = (1.0 - psi * psi).max(zero);
    let t = (e.p + psi * e.q).max(zero);
    let u = e.r + psi * e.s;
    let w_first = sqrt_of_w_first(e, psi * psi, w * w, t * t);
    let root = w_first.select(w, t).sqrt();
    let usable = root.gt(zero);
    let mut other = u / root;
    if !usable.all() {
        other = usable.select(other, w_first.select(t, w).sqrt());
    }
    [
        w_first.select(other, root),
        psi,
        w_first.select(root, other),
    ]
}

/// `fk::pairs::imaginary_pair_member` in lanes, in those where `fk::has_imaginary_shape` holds
/// (the others get meaningless values): `(eta, psi, sigma)`, one square root and one division.
#[inline(always)]
fn imaginary_pair_member(e: &Elimination, psi: Real) -> [Real; 3] {
    let t = e.p + psi * e.q;
    let w = 1.0 - psi * psi;
    let u = e.r + psi * e.s;
    let w_first = sqrt_of_w_first(e, psi * psi, w * w, t * t);
    let root = w_first.select(-w, -t).sqrt();
    let other = -u / root;
    [
        w_first.select(other, root),
        psi,
        w_first.select(root, other),
    ]
}

/// `fk`'s `complex_sqrt` in lanes. On the real axis `sqrt(a)` (for `a >= 0`) and `sqrt(-a)`
/// (otherwise) are both `sqrt(|a|)`, and `|b| / 2r = |b / 2r|`: one square root and one
/// division fewer than the scalar code's two sides, with the same bits.
#[inline(always)]
fn complex_sqrt(z: Complex) -> Complex {
    let (a, b) = (z.re, z.im);
    let zero = Real::splat(0.0);
    let on_axis = b.eq(zero);
    let positive = a.ge(zero);
    let root_of_a = a.abs().sqrt();
    let axis = Complex {
        re: positive.select(root_of_a, zero),
        im: positive.select(b, root_of_a.zip(b, f64::copysign)),
    };
    if on_axis.all() {
        return axis;
    }
    let modulus = (a * a + b * b).sqrt();
    let r = (0.5 * (modulus + a.abs())).sqrt();
    let quotient = b / (2.0 * r);
    let general = Complex {
        re: positive.select(r, quotient.abs()),
        im: positive.select(quotient, r.zip(b, f64::copysign)),
    };
    on_axis.select_complex(axis, general)
}

/// `fk`'s `pair_member` in lanes, one complex square root and one division as in
/// [`real_pair_member`].
#[inline(always)]
fn pair_member(e: &Elimination, psi: Complex) -> [Complex; 3] {
    let zero = Real::splat(0.0);
    let w = (psi * psi).subtracted_from(1.0);
    let t = psi.times_real(e.q).plus_real(e.p);
    let u = psi.times_real(e.s).plus_real(e.r);
    let w_first = sqrt_of_w_first(e, psi.norm_sqr(), w.norm_sqr(), t.norm_sqr());
    let root = complex_sqrt(w_first.select_complex(w, t));
    let usable = root.norm_sqr().gt(zero);
    let mut other = u / root;
    if !usable.all() {
        other = usable.select_complex(other, complex_sqrt(w_first.select_complex(t, w)));
    }
    [
        w_first.select_complex(other, root),
        psi,
        w_first.select_complex(root, other),
    ]
}

/// `algebraic`'s `term_weights` from the squared moduli of `y`, `c`, `s`, before their
/// reciprocals are taken.
#[inline(always)]
fn term_sizes(d: &Designs, l1: Real, l2: Real, [ay, ac, as_]: [Real; 3]) -> [Real; 3] {
    let Designs { a1, a2, b1, b2 } = *d;
    let square = |v: Real| v * v;
    let w1 =
        ay * ay + b1 * b1 * ay * as_ + square(a1 * b1) * ac + square(a1 * a1 + b1 * b1 + l1 * l1);
    let w2 =
        ay * ay + b2 * b2 * ay * as_ + square(a2 * b2) * ac + square(a2 * a2 + b2 * b2 + l2 * l2);
    let w3 = square(ac + as_ + 1.0);
    [w1, w2, w3]
}

/// Whether [`algebraic::polish`](super::algebraic::polish) surely stops at once at a point
/// whose residuals have squared moduli `g` and whose terms have sizes `w`: its weighted squared
/// residual `g1 / w1 + g2 / w2 + g3 / w3` below `1e-30`. The sum is compared as
/// `g1 w2 w3 + g2 w1 w3 + g3 w1 w2 < 1e-30 w1 w2 w3`, with no division, and with a margin of
/// `1e-12` (relative) that covers the rounding of both forms, a few units in the last place:
/// a lane inside the margin, or with a size that is not finite, is not surely settled and goes
/// to the scalar solver, which decides as before.
#[inline(always)]
fn surely_below_rounding_level(g: [Real; 3], [w1, w2, w3]: [Real; 3]) -> Mask {
    let w23 = w2 * w3;
    let sum = g[0] * w23 + (g[1] * w3 + g[2] * w2) * w1;
    let size = w1 * w23;
    let settled = sum.lt(size * (1e-30 * (1.0 - 1e-12)));
    // (Sizes too large for a double: not decided here. A branch, because it never happens
    // in practice and a blend of the two masks cost 5 % of the solve.)
    let finite = size.lt(Real::splat(f64::INFINITY));
    if finite.all() {
        settled
    } else {
        settled & finite
    }
}

/// Whether [`algebraic::polish`](super::algebraic::polish) surely stops at once at the real
/// point `x` (its weighted squared residual below `1e-30`), leaving it unchanged.
#[inline(always)]
fn real_at_rounding_level(d: &Designs, l1: Real, l2: Real, [y, c, s]: [Real; 3]) -> Mask {
    let sizes = term_sizes(d, l1, l2, [y * y, c * c, s * s]);
    let Designs { a1, a2, b1, b2 } = *d;
    let yy = y * y;
    let g = [
        (yy + y * s * (2.0 * b1) - c * (2.0 * a1 * b1) + (a1 * a1 + b1 * b1 - l1 * l1)) * 0.5,
        (yy - y * s * (2.0 * b2) + c * (2.0 * a2 * b2) + (a2 * a2 + b2 * b2 - l2 * l2)) * 0.5,
        (c * c + s * s - 1.0) * 0.5,
    ];
    surely_below_rounding_level(g.map(|v| v * v), sizes)
}

/// [`real_at_rounding_level`] at the point `(j eta, c, j sigma)` of coordinates `x`, as
/// [`algebraic::polish_imaginary`] decides there (its residual is real).
#[inline(always)]
fn imaginary_at_rounding_level(d: &Designs, l1: Real, l2: Real, x: [Real; 3]) -> Mask {
    let [eta, c, sigma] = x;
    let sizes = term_sizes(d, l1, l2, x.map(|v| v * v));
    let Designs { a1, a2, b1, b2 } = *d;
    let ee = eta * eta;
    let g = [
        (-ee - eta * sigma * (2.0 * b1) - c * (2.0 * a1 * b1) + (a1 * a1 + b1 * b1 - l1 * l1))
            * 0.5,
        (-ee + eta * sigma * (2.0 * b2) + c * (2.0 * a2 * b2) + (a2 * a2 + b2 * b2 - l2 * l2))
            * 0.5,
        (c * c - sigma * sigma - 1.0) * 0.5,
    ];
    surely_below_rounding_level(g.map(|v| v * v), sizes)
}

/// [`real_at_rounding_level`] at a complex point.
#[inline(always)]
fn complex_at_rounding_level(d: &Designs, l1: Real, l2: Real, [y, c, s]: [Complex; 3]) -> Mask {
    let sizes = term_sizes(d, l1, l2, [y.norm_sqr(), c.norm_sqr(), s.norm_sqr()]);
    let Designs { a1, a2, b1, b2 } = *d;
    let yy = y * y;
    let ys = y * s;
    let g = [
        ((yy + ys.times_real(2.0 * b1)) - c.times_real(2.0 * a1 * b1))
            .plus_real(a1 * a1 + b1 * b1 - l1 * l1)
            * 0.5,
        ((yy - ys.times_real(2.0 * b2)) + c.times_real(2.0 * a2 * b2))
            .plus_real(a2 * a2 + b2 * b2 - l2 * l2)
            * 0.5,
        (c * c + s * s - 1.0) * 0.5,
    ];
    surely_below_rounding_level(g.map(|v| v.norm_sqr()), sizes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::stress::{Places, Rng};

    fn bits(z: Complex64) -> (u64, u64) {
        (z.re.to_bits(), z.im.to_bits())
    }

    fn assert_same(got: &ForwardKinematics, want: &ForwardKinematics, what: &str) {
        assert_eq!(got.real_count, want.real_count, "{what}");
        assert_eq!(
            (got.l1.to_bits(), got.l2.to_bits()),
            (want.l1.to_bits(), want.l2.to_bits())
        );
        for (g, w) in got.solutions.iter().zip(&want.solutions) {
            assert_eq!(g.real, w.real, "{what}");
            for (a, b) in [
                (g.y, w.y),
                (g.phi, w.phi),
                (g.cos_phi, w.cos_phi),
                (g.sin_phi, w.sin_phi),
            ] {
                assert_eq!(bits(a), bits(b), "{what}: {g:?} vs {w:?}");
            }
        }
    }

    /// Random designs, each at random joint points, points within `1e-6` of its singularity
    /// curve and within `1e-4` of its quadruple points (drawn by `model::stress`, as
    /// `examples/fk_stress.rs` draws them), and next to the edge of the imaginary shape, four
    /// designs mixed in every group of lanes: every answer is bit for bit `fk::solve`'s.
    #[test]
    fn lanes_answer_bit_for_bit_as_the_scalar_solver() {
        let mut rng = Rng(0x5eed);
        let mut requests = Vec::new();
        for _ in 0..300 {
            let d = rng.design();
            let places = Places::of(&d, 1000);
            for kind in 0..5 {
                for _ in 0..60 {
                    let (l1, l2) = match kind {
                        // Next to a joint point where a pair of imaginary shape has `y = 0`
                        // (`P + Q psi = 0`, the edge of that shape): with `y = 0` paper eqs.
                        // 2-3 give `l1^2 = a1^2 + b1^2 - 2 a1 b1 psi` and
                        // `l2^2 = a2^2 + b2^2 + 2 a2 b2 psi`.
                        4 => {
                            let psi =
                                (1.0 + rng.uniform(0.0, 2.0)).copysign(rng.uniform(-1.0, 1.0));
                            let square1 = d.a1 * d.a1 + d.b1 * d.b1 - 2.0 * d.a1 * d.b1 * psi;
                            let square2 = d.a2 * d.a2 + d.b2 * d.b2 + 2.0 * d.a2 * d.b2 * psi;
                            if square1 <= 0.0 || square2 <= 0.0 {
                                continue;
                            }
                            let r = 1.0 + rng.uniform(-1e-9, 1e-9);
                            (square1.sqrt() * r, square2.sqrt())
                        }
                        _ => match rng.joint_point(kind, &places, 1e-4) {
                            Some(point) => point,
                            None => continue,
                        },
                    };
                    if fk::check_lengths(&d, l1, l2).is_ok() {
                        requests.push((d, l1, l2));
                    }
                }
            }
        }
        // Shuffle so that lanes mix designs and kinds of points.
        for i in (1..requests.len()).rev() {
            let j = (rng.next_unit() * (i + 1) as f64) as usize;
            requests.swap(i, j);
        }
        assert!(requests.len() > 60_000);
        let mut got = Vec::new();
        solve_each(requests.len(), |i| requests[i], &mut got);
        assert_eq!(got.len(), requests.len());
        for ((d, l1, l2), g) in requests.iter().zip(&got) {
            assert_same(g, &fk::solve(d, *l1, *l2), &format!("{d:?} {l1} {l2}"));
        }
    }

    /// The division-free check agrees with `algebraic::polish`'s own sum `g1 / w1 + g2 / w2 +
    /// g3 / w3 < 1e-30` wherever it decides: never "settled" where the sum is not below
    /// `1e-30`, and always "settled" where it is below it by more than the margin. Sizes
    /// and residuals of every magnitude the valid ranges allow, the sums spread around the
    /// threshold by a few parts in 10^11; and a size too large for a double is never settled.
    #[test]
    fn the_division_free_check_decides_as_the_weighted_sum() {
        let mut rng = Rng(0xc0ffee);
        let (mut settled, mut unsettled) = (0, 0);
        for _ in 0..200_000 {
            let w: [f64; 3] = std::array::from_fn(|_| 10f64.powf(rng.uniform(-12.0, 40.0)));
            // Shares of the sum for each term, then the sum near 1e-30.
            let share: [f64; 3] = std::array::from_fn(|_| rng.uniform(0.0, 1.0));
            let total: f64 = share.iter().sum();
            let target = 1e-30 * (1.0 + rng.uniform(-5e-11, 5e-11));
            let g: [f64; 3] = std::array::from_fn(|k| target * share[k] / total * w[k]);
            let sum = g[0] * (1.0 / w[0]) + g[1] * (1.0 / w[1]) + g[2] * (1.0 / w[2]);
            let lanes = surely_below_rounding_level(g.map(Real::splat), w.map(Real::splat));
            if lanes.lane(0) {
                assert!(sum < 1e-30, "{g:?} {w:?}: settled at {sum:e}");
                settled += 1;
            } else {
                assert!(
                    sum >= 1e-30 * (1.0 - 2e-12),
                    "{g:?} {w:?}: not settled at {sum:e}"
                );
                unsettled += 1;
            }
        }
        assert!(
            settled > 50_000 && unsettled > 50_000,
            "{settled} {unsettled}"
        );
        let huge = [Real::splat(1e200); 3];
        assert!(!surely_below_rounding_level([Real::splat(0.0); 3], huge).any());
    }

    /// One design over a grid of joint points, with counts that leave a short last group: the
    /// same answers as one point at a time, in order.
    #[test]
    fn solve_many_keeps_the_order_and_the_short_last_group() {
        let d = Design::default();
        for n in [0, 1, 2, 3, 5, 4097] {
            let points: Vec<(f64, f64)> = (0..n)
                .map(|i| {
                    (
                        0.05 + 2.0 * ((i * 7919) % n.max(1)) as f64 / n.max(1) as f64,
                        0.05 + 1.5 * ((i * 104_729) % n.max(1)) as f64 / n.max(1) as f64,
                    )
                })
                .collect();
            let got = solve_many(&d, &points);
            assert_eq!(got.len(), n);
            for (&(l1, l2), g) in points.iter().zip(&got) {
                assert_same(g, &fk::solve(&d, l1, l2), &format!("{l1} {l2}"));
            }
        }
    }
}
