//! A shaper as a sequence of impulses (A_i, t_i).

/// Impulse amplitudes `A_i` and times `t_i` (seconds), sorted by time, `t_1 = 0`,
/// amplitudes summing to one.
#[derive(Debug, Clone, PartialEq)]
pub struct ImpulseSequence {
    /// Amplitudes `A_i`.
    pub amplitudes: Vec<f64>,
    /// Times `t_i` in seconds, ascending, the first one zero.
    pub times: Vec<f64>,
}

impl ImpulseSequence {
    /// The identity shaper: a single unit impulse at t = 0.
    pub fn identity() -> Self {
        Self {
            amplitudes: vec![1.0],
            times: vec![0.0],
        }
    }

    /// Number of impulses.
    pub fn len(&self) -> usize {
        self.amplitudes.len()
    }

    /// Whether there are no impulses at all (never true for a designed shaper).
    pub fn is_empty(&self) -> bool {
        self.amplitudes.is_empty()
    }

    /// Time of the last impulse: how long the shaper delays the end of a command.
    pub fn duration(&self) -> f64 {
        self.times.last().copied().unwrap_or(0.0)
    }

    /// The sequence that applies `self` and then `other` (the standard multi-mode shaper):
    /// every pair of impulses, amplitudes multiplied and times added, impulses at the same
    /// time (to 1e-12 of the duration) summed. Its residual vibration at any frequency is
    /// the product of the two, so it cancels what either cancels.
    pub fn convolve(&self, other: &Self) -> Self {
        let mut pairs: Vec<(f64, f64)> = self
            .iter()
            .flat_map(|(a, t)| other.iter().map(move |(b, u)| (t + u, a * b)))
            .collect();
        pairs.sort_by(|p, q| p.0.total_cmp(&q.0));
        let close = 1e-12 * (self.duration() + other.duration());
        let mut out = Self {
            amplitudes: Vec::with_capacity(pairs.len()),
            times: Vec::with_capacity(pairs.len()),
        };
        for (t, a) in pairs {
            match (out.times.last(), out.amplitudes.last_mut()) {
                (Some(&last), Some(sum)) if t - last <= close => *sum += a,
                _ => {
                    out.times.push(t);
                    out.amplitudes.push(a);
                }
            }
        }
        out
    }

    /// Iterate over `(A_i, t_i)` pairs.
    pub fn iter(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.amplitudes
            .iter()
            .copied()
            .zip(self.times.iter().copied())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn convolution_multiplies_amplitudes_adds_times_and_merges_equal_times() {
        // ZV (1/2 at 0 and 1) with itself is ZVD: 1/4, 1/2, 1/4 at 0, 1, 2.
        let zv = ImpulseSequence {
            amplitudes: vec![0.5, 0.5],
            times: vec![0.0, 1.0],
        };
        let zvd = zv.convolve(&zv);
        assert_eq!(zvd.amplitudes, [0.25, 0.5, 0.25]);
        assert_eq!(zvd.times, [0.0, 1.0, 2.0]);
        assert_eq!(zv.convolve(&ImpulseSequence::identity()), zv);
        // Two modes: 0.3 s and 1 s apart give four impulses at 0, 0.3, 1, 1.3.
        let short = ImpulseSequence {
            amplitudes: vec![0.5, 0.5],
            times: vec![0.0, 0.3],
        };
        let both = zv.convolve(&short);
        assert_eq!(both.times, [0.0, 0.3, 1.0, 1.3]);
        assert_eq!(both.amplitudes, [0.25; 4]);
    }
}
