//! The canonical order of the six solutions: real ones first, then by `Re(phi)`, `Im(phi)`,
//! `Re(y)`, by sorting networks of integer keys (a stable sort where keys tie).

use super::{ForwardKinematics, Solution};

/// The canonical order of solutions: real ones first, then by `Re(phi)`, `Im(phi)`, `Re(y)`,
/// and equal keys in their order in `solutions` (as a stable sort leaves them).
pub fn sort_solutions(solutions: &mut [Solution; 6]) {
    let order = canonical_order(solutions);
    *solutions = order.map(|k| solutions[usize::from(k)]);
}

/// The result with `solutions` in [`sort_solutions`]'s order, each copied once, straight into
/// place.
#[inline]
pub(super) fn in_canonical_order(
    l1: f64,
    l2: f64,
    solutions: &[Solution; 6],
    real_pairs: [bool; 3],
    real_count: u8,
) -> ForwardKinematics {
    let order = canonical_order_of_pairs(solutions, real_pairs);
    ForwardKinematics {
        l1,
        l2,
        solutions: std::array::from_fn(|i| solutions[usize::from(order[i])]),
        real_count,
    }
}

/// [`in_canonical_order`] written into `slot`, an answer's place not yet filled.
#[inline(always)]
pub(in crate::model) fn write_in_canonical_order(
    slot: &mut std::mem::MaybeUninit<ForwardKinematics>,
    l1: f64,
    l2: f64,
    solutions: &[Solution; 6],
    real_pairs: [bool; 3],
    real_count: u8,
) {
    let order = canonical_order_of_pairs(solutions, real_pairs);
    let place = slot.as_mut_ptr();
    // SAFETY: `place` points to `slot`, valid for writes; each field is written once, in
    // place, with no whole result built first and copied (a copy of 456 bytes per answer).
    unsafe {
        std::ptr::addr_of_mut!((*place).l1).write(l1);
        std::ptr::addr_of_mut!((*place).l2).write(l2);
        std::ptr::addr_of_mut!((*place).real_count).write(real_count);
        let first = std::ptr::addr_of_mut!((*place).solutions).cast::<Solution>();
        for (i, &k) in order.iter().enumerate() {
            first.add(i).write(solutions[usize::from(k)]);
        }
    }
}

/// The positions of `solutions` in [`sort_solutions`]'s order.
fn canonical_order(solutions: &[Solution; 6]) -> [u8; 6] {
    // A sorting network of integer keys, each comparator a branch-free min and max in
    // registers: the order of six solutions at random joint points is unpredictable, and the
    // mispredicted branches of a comparison sort cost more than the rest of it. A key holds
    // the real flag, `Re(phi)`, the top 60 bits of `Im(phi)` and, in the last three bits, the
    // position. Should two keys agree but for the position (the same angle, at a
    // singularity), the full keys decide.
    let mut keys: [u128; 6] = std::array::from_fn(|i| order_key(solutions, i));
    for (i, j) in SIX_SORTER {
        let (a, b) = (keys[i], keys[j]);
        keys[i] = a.min(b);
        keys[j] = a.max(b);
    }
    let tie = (0..5).any(|k| keys[k] >> 3 == keys[k + 1] >> 3);
    if tie {
        stable_order(solutions)
    } else {
        keys.map(|k| (k & 7) as u8)
    }
}

/// [`canonical_order`] of solutions that come in pairs `(2k, 2k + 1)`, the pairs of
/// `real_pairs` real: with four real solutions, the real ones come first anyway (the top bit
/// of their keys), so the four and the other two are sorted apart, with 6 comparators
/// instead of 12 (the same order, tested).
#[inline]
fn canonical_order_of_pairs(solutions: &[Solution; 6], real_pairs: [bool; 3]) -> [u8; 6] {
    let complex_pair = match real_pairs {
        [false, true, true] => 0,
        [true, false, true] => 1,
        [true, true, false] => 2,
        _ => return canonical_order(solutions),
    };
    debug_assert!((0..6).all(|i| solutions[i].real == real_pairs[i / 2]));
    let (first, second) = ((complex_pair + 1) % 3, (complex_pair + 2) % 3);
    // The real ones' keys in 64 bits: `Re(phi)` but for its last three bits, which hold the
    // position (their `Im(phi)` is zero). Angles within 8 units in the last place of each
    // other count as a tie, which the full keys decide.
    let real_key = |i: usize| (ordered_bits(solutions[i].phi.re) & !7) | i as u64;
    // (An array built in place: `map` here is a call the compiler does not inline.)
    let mut real = [
        real_key(2 * first),
        real_key(2 * first + 1),
        real_key(2 * second),
        real_key(2 * second + 1),
    ];
    for (i, j) in FOUR_SORTER {
        let (a, b) = (real[i], real[j]);
        real[i] = a.min(b);
        real[j] = a.max(b);
    }
    let (a, b) = (
        order_key(solutions, 2 * complex_pair),
        order_key(solutions, 2 * complex_pair + 1),
    );
    let tie = (0..3).any(|k| real[k] >> 3 == real[k + 1] >> 3) || a >> 3 == b >> 3;
    if tie {
        return stable_order(solutions);
    }
    let position = |k: u64| (k & 7) as u8;
    [
        position(real[0]),
        position(real[1]),
        position(real[2]),
        position(real[3]),
        (a.min(b) & 7) as u8,
        (a.max(b) & 7) as u8,
    ]
}

/// The sort key of `solutions[i]`: the real flag (inverted, so real ones first), `Re(phi)`,
/// the top 60 bits of `Im(phi)` and, in the last three bits, the position.
#[inline(always)]
fn order_key(solutions: &[Solution; 6], i: usize) -> u128 {
    let x = &solutions[i];
    (u128::from(!x.real) << 127)
        | (u128::from(ordered_bits(x.phi.re)) << 63)
        | (u128::from(ordered_bits(x.phi.im) >> 1) & !7)
        | i as u128
}

/// An optimal sorting network for four elements: 5 comparators in 3 layers; elements that
/// end up adjacent are compared directly.
const FOUR_SORTER: [(usize, usize); 5] = [(0, 1), (2, 3), (0, 2), (1, 3), (1, 2)];

/// An optimal sorting network for six elements: 12 comparators in 5 layers (Knuth, TAOCP
/// vol. 3, sec. 5.3.4). Elements that end up adjacent are always compared directly, so the
/// network sees any tie.
const SIX_SORTER: [(usize, usize); 12] = [
    (0, 5),
    (1, 3),
    (2, 4),
    (1, 2),
    (3, 4),
    (0, 3),
    (2, 5),
    (0, 1),
    (2, 3),
    (4, 5),
    (1, 2),
    (3, 4),
];

/// The bits of `v` as an unsigned integer in [`f64::total_cmp`]'s order.
#[inline]
fn ordered_bits(v: f64) -> u64 {
    let bits = v.to_bits();
    // Negative values: every bit flipped (larger magnitudes first); others: the sign bit set.
    let negative = ((bits as i64) >> 63) as u64;
    bits ^ (negative >> 1) ^ (1 << 63)
}

/// [`sort_solutions`]'s order by the full keys (`Re(y)` last), equal keys in their order in
/// `solutions`: an insertion sort of indices.
fn stable_order(solutions: &[Solution; 6]) -> [u8; 6] {
    let before = |a: &Solution, b: &Solution| {
        b.real
            .cmp(&a.real)
            .then(a.phi.re.total_cmp(&b.phi.re))
            .then(a.phi.im.total_cmp(&b.phi.im))
            .then(a.y.re.total_cmp(&b.y.re))
            .is_lt()
    };
    let mut order = [0_u8, 1, 2, 3, 4, 5];
    for i in 1..6 {
        let mut j = i;
        while j > 0
            && before(
                &solutions[usize::from(order[j])],
                &solutions[usize::from(order[j - 1])],
            )
        {
            order.swap(j, j - 1);
            j -= 1;
        }
    }
    order
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Design;
    use crate::model::fk::{PLACEHOLDER, solve};
    use num_complex::Complex64;
    use std::f64::consts::PI;

    /// The network sorts every sequence of zeros and ones, so it sorts everything (the 0-1
    /// principle, Knuth 5.3.4).
    #[test]
    fn six_sorter_is_a_sorting_network() {
        for bits in 0_u32..64 {
            let mut v: [u32; 6] = std::array::from_fn(|i| (bits >> i) & 1);
            for (i, j) in SIX_SORTER {
                let (a, b) = (v[i], v[j]);
                (v[i], v[j]) = (a.min(b), a.max(b));
            }
            assert!(v.windows(2).all(|w| w[0] <= w[1]), "{bits:06b} gives {v:?}");
        }
    }

    fn solution(real: bool, phi: (f64, f64), y: f64) -> Solution {
        Solution {
            y: Complex64::new(y, 0.5),
            phi: Complex64::new(phi.0, phi.1),
            cos_phi: Complex64::new(1.0, 0.0),
            sin_phi: Complex64::new(0.0, 0.0),
            real,
        }
    }

    /// The network's order is the stable sort's by the full keys: at random joint points, and
    /// for the ties the short keys cannot tell apart (equal angles, signed zeros, angles one
    /// unit in the last place apart, `Im(phi)` in the dropped bits), where the full keys decide.
    #[test]
    fn canonical_order_is_the_stable_order_of_the_full_keys() {
        let d = Design::default();
        for k in 0..2000 {
            let (l1, l2) = (
                0.05 + 2.0 * ((k * 7919) % 2000) as f64 / 2000.0,
                0.3 + 0.0007 * k as f64,
            );
            let x = solve(&d, l1, l2).solutions;
            let mut reversed = x;
            reversed.reverse();
            for set in [x, reversed] {
                assert_eq!(canonical_order(&set), stable_order(&set), "{set:?}");
            }
        }
        let a = 1.25_f64;
        let next = f64::from_bits(a.to_bits() + 1);
        let tiny = f64::from_bits(1.0e-3_f64.to_bits() + 3);
        let sets = [
            [
                (true, (a, 0.0), 0.1),
                (true, (a, 0.0), -0.1),
                (false, (a, 0.2), 0.3),
                (false, (a, -0.2), 0.0),
                (true, (-a, 0.0), 0.0),
                (false, (PI, 0.1), 0.0),
            ],
            [
                (true, (0.0, 0.0), 0.2),
                (true, (-0.0, 0.0), 0.1),
                (false, (0.0, 1.0), 0.0),
                (false, (-0.0, -1.0), 0.0),
                (false, (PI, 2.0), 0.0),
                (false, (PI, -2.0), 0.0),
            ],
            [
                (true, (next, 0.0), 0.0),
                (true, (a, 0.0), 0.0),
                (false, (a, 1.0e-3), 0.0),
                (false, (a, tiny), 0.0),
                (false, (a, tiny), -1.0),
                (true, (a, 0.0), 1.0),
            ],
        ];
        for set in sets {
            let set = set.map(|(real, phi, y)| solution(real, phi, y));
            for rotation in 0..6 {
                let mut v = set;
                v.rotate_left(rotation);
                let want = stable_order(&v);
                assert_eq!(canonical_order(&v), want, "{v:?}");
                let mut sorted = v;
                sort_solutions(&mut sorted);
                assert_eq!(sorted, want.map(|k| v[usize::from(k)]));
            }
        }
    }

    /// With four real solutions in two of the three pairs, the real four and the complex two
    /// sorted apart give `canonical_order`'s order: four real solutions of random joint points
    /// and sets with ties (equal angles, signed zeros), each in all 24 orders, with the complex
    /// two in either order in each of the three pairs.
    #[test]
    fn four_real_solutions_sorted_apart_give_the_canonical_order() {
        let d = Design::default();
        let mut sets = Vec::new();
        for k in 0..400 {
            let (l1, l2) = (
                0.05 + 2.0 * ((k * 7919) % 400) as f64 / 400.0,
                0.3 + 0.003 * k as f64,
            );
            let x = solve(&d, l1, l2);
            if x.real_count == 4 {
                sets.push(x.solutions);
            }
        }
        assert!(sets.len() > 100);
        let a = 1.25_f64;
        for tied in [
            [
                (true, (a, 0.0), 0.1),
                (true, (a, 0.0), -0.1),
                (true, (-a, 0.0), 0.0),
                (true, (a, 0.0), 0.3),
                (false, (PI, 0.1), 0.0),
                (false, (PI, 0.1), 1.0),
            ],
            [
                (true, (0.0, 0.0), 0.2),
                (true, (-0.0, 0.0), 0.1),
                (true, (PI, 0.0), 0.0),
                (true, (-PI, 0.0), 0.0),
                (false, (0.0, 1.0), 0.0),
                (false, (-0.0, -1.0), 0.0),
            ],
        ] {
            sets.push(tied.map(|(real, phi, y)| solution(real, phi, y)));
        }
        let mut checked = 0;
        for set in &sets {
            let (real, complex): (Vec<Solution>, Vec<Solution>) = set.iter().partition(|x| x.real);
            assert_eq!((real.len(), complex.len()), (4, 2));
            for permutation in 0..24 {
                // The permutation's Lehmer code picks the real ones in turn.
                let mut left = real.clone();
                let mut code = permutation;
                let ordered: Vec<Solution> = (0..4)
                    .map(|i| {
                        let pick = code % (4 - i);
                        code /= 4 - i;
                        left.remove(pick)
                    })
                    .collect();
                for complex_pair in 0..3 {
                    for swap in [false, true] {
                        let mut v = [PLACEHOLDER; 6];
                        let mut reals = ordered.iter();
                        for (i, place) in v.iter_mut().enumerate() {
                            *place = if i / 2 == complex_pair {
                                complex[(i % 2) ^ usize::from(swap)]
                            } else {
                                *reals.next().unwrap()
                            };
                        }
                        let real_pairs = [0, 1, 2].map(|k| k != complex_pair);
                        assert_eq!(
                            canonical_order_of_pairs(&v, real_pairs),
                            canonical_order(&v),
                            "{v:?}"
                        );
                        checked += 1;
                    }
                }
            }
        }
        assert!(checked > 10_000);
    }
}
