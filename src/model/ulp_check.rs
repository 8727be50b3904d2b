//! What the model's numerical tests share: a deterministic generator, and for the elementary
//! functions of our own ([`super::atan2`], [`super::logarithm`], [`super::cube_root`]) the
//! distance of two doubles in units in the last place, a tally of a function's four lanes
//! against the C library's value and against the one-value function, and the sweep of a
//! function of one argument that [`super::logarithm`]'s and [`super::cube_root`]'s tests share.

/// Xorshift64: the same cases on every run.
pub struct XorShift(pub u64);

impl XorShift {
    /// The next 64 random bits.
    pub fn next_bits(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
}

/// How many doubles lie between `a` and `b` (0 when equal, zeros of either sign included).
pub fn ulps(a: f64, b: f64) -> u64 {
    if a == b {
        return 0;
    }
    let key = |v: f64| {
        let bits = v.to_bits() as i64;
        if bits < 0 { i64::MIN - bits } else { bits }
    };
    key(a).abs_diff(key(b))
}

/// The worst distance from the C library seen so far, and how many values were exactly its.
#[derive(Default)]
pub struct Tally {
    /// The largest distance, in units in the last place.
    pub worst: u64,
    /// Values equal to the C library's.
    pub exact: usize,
    /// Values compared.
    pub total: usize,
}

impl Tally {
    /// Compares four lanes' values `got` with the C library's `want` (within one unit in the
    /// last place) and with the one-value function's `one` (bit for bit); `what` names the
    /// arguments of lane `i` for a failure's message.
    pub fn check(
        &mut self,
        got: [f64; 4],
        want: [f64; 4],
        one: [f64; 4],
        what: impl Fn(usize) -> String,
    ) {
        for i in 0..4 {
            let e = ulps(got[i], want[i]);
            assert!(e <= 1, "{}: {:e} against {:e}", what(i), got[i], want[i]);
            assert_eq!(
                got[i].to_bits(),
                one[i].to_bits(),
                "{}: one at a time",
                what(i)
            );
            self.worst = self.worst.max(e);
            self.exact += usize::from(e == 0);
            self.total += 1;
        }
    }
}

/// Sweeps a function of one argument: `rounds` times, four arguments from `draw` (given the
/// generator's next bits and the round) go through the four lanes `each`, which [`Tally::check`]
/// compares with the C library's `library` and with the one-value function `one`; `name` names
/// the function in a failure's message. Returns the tally.
pub fn sweep(
    name: &str,
    mut rng: XorShift,
    rounds: usize,
    draw: impl Fn(u64, usize) -> [f64; 4],
    each: impl Fn([f64; 4]) -> [f64; 4],
    one: impl Fn(f64) -> f64,
    library: impl Fn(f64) -> f64,
) -> Tally {
    let mut tally = Tally::default();
    for round in 0..rounds {
        let xs = draw(rng.next_bits(), round);
        tally.check(each(xs), xs.map(&library), xs.map(&one), |i| {
            format!("{name}({:e})", xs[i])
        });
    }
    tally
}

/// The four lanes' values `each` at `values`, four at a time (a short last group filled with
/// ones), each with its argument: for the checks of special values.
pub fn in_lanes(values: &[f64], each: impl Fn([f64; 4]) -> [f64; 4]) -> Vec<(f64, f64)> {
    values
        .chunks(4)
        .flat_map(|chunk| {
            let mut lanes = [1.0; 4];
            lanes[..chunk.len()].copy_from_slice(chunk);
            let got = each(lanes);
            chunk.iter().copied().zip(got).collect::<Vec<_>>()
        })
        .collect()
}
