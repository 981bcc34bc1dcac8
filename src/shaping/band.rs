//! Specified-insensitivity (SI) shapers: the shortest sequence of positive impulses whose
//! residual vibration stays at or below `V_tol` at every frequency of one or more bands.
//!
//! **The program.** For a trial duration `T` the impulses may sit on the grid
//! `t_k = k T / GRID`, `k = 0 ..= GRID`; `GRID` is a multiple of 12, so the impulses of the
//! closed-form designs (at halves, thirds and quarters of their duration) lie on it. The
//! amplitudes that make the largest residual over a set of frequencies `w_i` as small as
//! possible solve the second-order-cone program
//!
//! ```text
//! minimise s  subject to  sum_k A_k = 1,  A_k >= 0,
//!                         |sum_k A_k exp(zeta w_i (t_k - T)) exp(j w_d,i t_k)| <= s  for each i
//! ```
//!
//! (the modulus is DESIGN.md's `V(w, zeta)`, the common phase `exp(-j w_d T)` dropped), which
//! clarabel solves. The shortest `T` whose optimum is at most `V_tol` is found by bisection.
//!
//! **The frequencies.** The set starts as an even grid over each band and grows by exchange:
//! after each design, `V` is scanned over the bands and each of its peaks found to full
//! precision (golden section), and where a peak exceeds `V_tol` its frequency joins the set
//! and the duration is searched again. So the result holds `V <= V_tol` (to 1e-8) over the
//! whole band, not only at grid points.
//!
//! **Limits.** The search ends at `duration_max`: a band too wide for any shaper that short
//! is refused with the figures. Damping is limited to 0.8: beyond, the program's
//! normalisation at the grid's end lets the solver meet `V` with a vanishing last impulse.
//!
//! **Impulses.** An optimum's impulse between two grid points shows as neighbouring grid
//! impulses; each such run is merged into one impulse at its centre of amplitude, the
//! amplitudes are solved again and the times scaled by the shortest factor that stays within
//! `V_tol` ([`merged`]). Where no factor within 0.1 % does, the grid impulses are kept.

use super::sensitivity::residual_vibration;
use super::ImpulseSequence;
use crate::math;
use crate::validation::{at_least, check, positive, RangeError};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};
use std::convert::Infallible;
use std::f64::consts::PI;
use std::fmt;

/// Grid intervals over the trial duration (a multiple of 2, 3 and 4).
const GRID: usize = 96;
/// Frequencies per band in the first set (one for a band that is a single frequency).
const FIRST_FREQUENCIES: usize = 24;
/// Frequencies per band of the scan that checks a design.
const SCAN_FREQUENCIES: usize = 2000;
/// Amplitudes below this are the solver's residue on unused grid points, not impulses.
const NEGLIGIBLE: f64 = 1e-6;
/// Grid amplitudes above this fraction of the largest form the runs that merge into one
/// impulse each.
const RUN_FRACTION: f64 = 1e-3;
/// The most the merged impulses' times may be stretched or shrunk (relative).
const MAX_STRETCH: f64 = 1e-3;
/// Golden-section steps of that stretch (to about 1e-13).
const STRETCH_SEARCH: usize = 48;
/// The search for a feasible duration doubles at most this many times (up to duration_max).
const DOUBLINGS: usize = 64;
/// The largest damping ratio of an SI band: beyond it the program's normalisation at the
/// grid's end lets the solver meet V with a vanishing last impulse.
const ZETA_MAX: f64 = 0.8;
/// Golden-section steps that refine a scanned peak (to about 1e-10 of the scan's step).
const PEAK_SEARCH: usize = 48;
/// Peaks added to the frequency set per band and round, the highest first.
const PEAKS_PER_ROUND: usize = 16;
/// From a known shorter bound, the search first tries this much longer (relative).
const KNOWN_STEP: f64 = 0.05;
/// The bisection stops when the bracket is this small, relative to its upper end.
const DURATION_TOLERANCE: f64 = 1e-7;
/// The cone solver's gap and feasibility tolerances (its defaults are 1e-8).
const SOLVER_TOLERANCE: f64 = 1e-10;
/// Rounds of exchange (design, scan, add the worst frequencies) before giving up.
const EXCHANGES: usize = 12;
/// `V` counts as within `V_tol` up to this relative slack: the cone solver's accuracy.
const SLACK: f64 = 1e-8;

/// A band of frequencies `[f_low, f_high]` in Hz with the damping ratio of its mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    /// Lowest frequency \[Hz\].
    pub f_low: f64,
    /// Highest frequency \[Hz\], at least `f_low`; equal to it for a single frequency.
    pub f_high: f64,
    /// Damping ratio of the mode, in [0, 1) (at most 0.8 for an SI design).
    pub zeta: f64,
    /// The name of the damping's variable, for refusals.
    pub zeta_name: &'static str,
}

impl Band {
    /// A band from its edges and damping, each given with its variable name, or the first
    /// value out of range: `f_low > 0`, `f_high >= f_low`, `zeta` in [0, 1).
    pub fn new(
        (low_name, f_low): (&'static str, f64),
        (high_name, f_high): (&'static str, f64),
        (zeta_name, zeta): (&'static str, f64),
    ) -> Result<Self, RangeError> {
        positive(low_name, f_low)?;
        at_least(high_name, f_high, (low_name, f_low))?;
        check(zeta_name, zeta, "[0, 1)", |z| (0.0..1.0).contains(&z))?;
        Ok(Self {
            f_low,
            f_high,
            zeta,
            zeta_name,
        })
    }

    /// Refuse a damping beyond what an SI design handles (`zeta <= 0.8`).
    pub fn check_si_damping(&self) -> Result<(), RangeError> {
        check(self.zeta_name, self.zeta, "[0, 0.8] for SI", |z| {
            z <= ZETA_MAX
        })?;
        Ok(())
    }

    /// `count` angular frequencies \[rad/s\] spread evenly over the band, both edges
    /// included (one, the edge, for a single frequency).
    fn spread(&self, count: usize) -> impl Iterator<Item = f64> + '_ {
        let count = if self.f_high > self.f_low { count } else { 1 };
        let span = self.f_high - self.f_low;
        (0..count).map(move |i| {
            let fraction = if count > 1 {
                i as f64 / (count - 1) as f64
            } else {
                0.0
            };
            2.0 * PI * (self.f_low + fraction * span)
        })
    }
}

/// An SI design: the impulses and the largest residual vibration they leave over the bands.
#[derive(Debug, Clone, PartialEq)]
pub struct BandShaper {
    /// The impulses, times in seconds.
    pub shaper: ImpulseSequence,
    /// The largest `V` over the bands, at most `V_tol`.
    pub v_max: f64,
}

/// Why no SI shaper was designed.
#[derive(Debug, Clone, PartialEq)]
pub enum BandError {
    /// A parameter out of range.
    Range(RangeError),
    /// No shaper of at most `duration_max` keeps `V <= V_tol` over the bands.
    TooWide {
        /// The bands asked for.
        bands: Vec<Band>,
        /// The tolerance asked for.
        v_tol: f64,
        /// The longest duration allowed \[s\].
        duration_max: f64,
        /// The longest duration tried \[s\] (`duration_max`, unless that is more than
        /// 2^64 half periods of the highest frequency).
        longest: f64,
        /// The smallest largest-`V` a shaper of that duration reaches.
        best: f64,
    },
    /// The exchange of frequencies left `V` above `V_tol` somewhere in the bands.
    NotSettled {
        /// The tolerance asked for.
        v_tol: f64,
        /// The largest `V` of the last design.
        v_max: f64,
    },
    /// The cone solver did not finish (its status); not expected for these programs.
    Solver(String),
}

impl fmt::Display for BandError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BandError::Range(e) => e.fmt(f),
            BandError::TooWide {
                bands,
                v_tol,
                duration_max,
                longest,
                best,
            } => {
                let list: Vec<String> = bands
                    .iter()
                    .map(|b| {
                        format!(
                            "[{}, {}] Hz (f_high/f_low = {:.3})",
                            b.f_low,
                            b.f_high,
                            b.f_high / b.f_low
                        )
                    })
                    .collect();
                let tried = if longest < duration_max {
                    format!("{longest} s (duration_max = {duration_max} s)")
                } else {
                    format!("duration_max = {duration_max} s")
                };
                write!(
                    f,
                    "no SI shaper of at most {tried} keeps the residual vibration at or below \
                     V_tol = {v_tol} over {}: the best of that duration leaves {best:.3e}. A \
                     wider band needs a longer shaper; narrow the band, raise V_tol or raise \
                     duration_max",
                    list.join(" and ")
                )
            }
            BandError::NotSettled { v_tol, v_max } => write!(
                f,
                "the SI design did not settle: after {EXCHANGES} rounds of adding the \
                 frequencies where V exceeded V_tol = {v_tol}, the best still leaves \
                 {v_max:.6e} in the band; narrow the band or raise V_tol"
            ),
            BandError::Solver(status) => write!(
                f,
                "the SI design's cone program did not solve (clarabel status {status})"
            ),
        }
    }
}

impl std::error::Error for BandError {}

impl From<RangeError> for BandError {
    fn from(e: RangeError) -> Self {
        BandError::Range(e)
    }
}

/// The SI shaper for `bands` at tolerance `v_tol` (in (0, 1)), no longer than `duration_max`
/// seconds (> 0): the shortest found on the grid, checked by a fine scan of every band.
pub fn design(bands: &[Band], v_tol: f64, duration_max: f64) -> Result<BandShaper, BandError> {
    check("V_tol", v_tol, "(0, 1)", |v| v > 0.0 && v < 1.0)?;
    positive("duration_max", duration_max)?;
    for b in bands {
        b.check_si_damping()?;
    }
    let mut frequencies: Vec<(f64, f64)> = bands
        .iter()
        .flat_map(|b| b.spread(FIRST_FREQUENCIES).map(move |w| (w, b.zeta)))
        .collect();
    let target = v_tol * (1.0 + SLACK);
    let mut best = f64::NAN;
    // Each round adds frequencies, so its shortest duration is at least the last one's.
    let mut known = 0.0;
    for _ in 0..EXCHANGES {
        let (duration, amplitudes) =
            shortest(&frequencies, target, duration_max, known).map_err(|e| match e {
                Search::TooLong { longest, best } => BandError::TooWide {
                    bands: bands.to_vec(),
                    v_tol,
                    duration_max,
                    longest,
                    best,
                },
                Search::Solver(status) => BandError::Solver(status),
            })?;
        let shaper = merged(&frequencies, target, duration, &amplitudes)
            .map_err(|e| match e {
                Search::TooLong { .. } => unreachable!("merging has no duration limit"),
                Search::Solver(status) => BandError::Solver(status),
            })?
            .unwrap_or_else(|| on_grid(duration, &amplitudes));
        let v_max = largest_residual(&shaper, bands);
        if v_max <= target {
            return Ok(BandShaper { shaper, v_max });
        }
        frequencies.extend(worst_frequencies(&shaper, bands, v_tol));
        best = v_max;
        known = duration;
    }
    Err(BandError::NotSettled { v_tol, v_max: best })
}

/// The largest residual vibration of `shaper` over `bands`: the highest of the peaks of
/// [`peaks`], each found to full precision.
pub fn largest_residual(shaper: &ImpulseSequence, bands: &[Band]) -> f64 {
    bands
        .iter()
        .flat_map(|b| peaks(shaper, b))
        .map(|(_, v)| v)
        .fold(0.0, f64::max)
}

/// The local maxima of `V` over `band` as (rad/s, V): found by a scan of
/// `SCAN_FREQUENCIES` points (the band's edges included), each interior one refined by a
/// golden-section search between its neighbours.
fn peaks(shaper: &ImpulseSequence, band: &Band) -> Vec<(f64, f64)> {
    let v = |w: f64| residual_vibration(shaper, w, band.zeta);
    let scan: Vec<(f64, f64)> = band.spread(SCAN_FREQUENCIES).map(|w| (w, v(w))).collect();
    let mut found = Vec::new();
    for (i, &(w, here)) in scan.iter().enumerate() {
        let (before, after) = (i.checked_sub(1).map(|j| scan[j]), scan.get(i + 1).copied());
        let below = |n: Option<(f64, f64)>| n.is_none_or(|n| n.1 <= here);
        if !(below(before) && below(after)) {
            continue;
        }
        found.push(match (before, after) {
            (Some(b), Some(a)) => {
                let peak = golden_minimum(|w| Ok::<_, Infallible>(-v(w)), b.0, a.0, PEAK_SEARCH);
                let w = peak.unwrap_or_else(|never| match never {});
                (w, v(w))
            }
            _ => (w, here),
        });
    }
    found
}

/// The point of `[low, high]` where `f` (one valley inside) is smallest, by `steps` steps
/// of golden-section search, one evaluation each; the first error of `f` stops it.
fn golden_minimum<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    mut low: f64,
    mut high: f64,
    steps: usize,
) -> Result<f64, E> {
    let ratio = (5f64.sqrt() - 1.0) / 2.0;
    let mut inner = [high - ratio * (high - low), low + ratio * (high - low)];
    let mut values = [f(inner[0])?, f(inner[1])?];
    for _ in 0..steps {
        if values[0] <= values[1] {
            high = inner[1];
            inner = [high - ratio * (high - low), inner[0]];
            values = [f(inner[0])?, values[0]];
        } else {
            low = inner[0];
            inner = [inner[1], low + ratio * (high - low)];
            values = [values[1], f(inner[1])?];
        }
    }
    Ok(0.5 * (low + high))
}

/// The highest peaks of `V` above `v_tol` over each band (at most `PEAKS_PER_ROUND` per
/// band), as (rad/s, damping) pairs.
fn worst_frequencies(shaper: &ImpulseSequence, bands: &[Band], v_tol: f64) -> Vec<(f64, f64)> {
    let mut chosen = Vec::new();
    for b in bands {
        let mut over: Vec<(f64, f64)> = peaks(shaper, b)
            .into_iter()
            .filter(|&(_, v)| v > v_tol)
            .collect();
        over.sort_by(|a, c| c.1.total_cmp(&a.1));
        chosen.extend(over.iter().take(PEAKS_PER_ROUND).map(|&(w, _)| (w, b.zeta)));
    }
    chosen
}

/// Why the search for the shortest duration stopped.
enum Search {
    /// Even the longest duration tried leaves this largest `V` above the target.
    TooLong {
        /// The longest duration tried.
        longest: f64,
        /// Its largest `V`.
        best: f64,
    },
    /// The solver's status.
    Solver(String),
}

/// The shortest grid duration whose best amplitudes keep `V <= target` at `frequencies`
/// (pairs of rad/s and damping), with those amplitudes; `known` is a duration the answer
/// is known not to be shorter than (0 for none).
fn shortest(
    frequencies: &[(f64, f64)],
    target: f64,
    duration_max: f64,
    known: f64,
) -> Result<(f64, Vec<f64>), Search> {
    // Start from half a period of the highest frequency (about the shortest shaper that
    // reduces it at all), or just above what is known, and double: the grid's spacing
    // then stays fine for the band.
    let w_high = frequencies.iter().map(|f| f.0).fold(0.0, f64::max);
    let mut low = known;
    let start = if known > 0.0 {
        known * (1.0 + KNOWN_STEP)
    } else {
        PI / w_high
    };
    let mut high = start.min(duration_max);
    let mut doublings = 0;
    let mut found = loop {
        let (v, amplitudes) = best_amplitudes(frequencies, &grid(high))?;
        if v <= target {
            break amplitudes;
        }
        if high >= duration_max || doublings == DOUBLINGS {
            return Err(Search::TooLong {
                longest: high,
                best: v,
            });
        }
        low = high;
        high = (2.0 * high).min(duration_max);
        doublings += 1;
    };
    while high - low > DURATION_TOLERANCE * high {
        let middle = 0.5 * (low + high);
        let (v, amplitudes) = best_amplitudes(frequencies, &grid(middle))?;
        if v <= target {
            high = middle;
            found = amplitudes;
        } else {
            low = middle;
        }
    }
    Ok((high, found))
}

/// The amplitudes of impulses at `times` (ascending, the last one the duration) that
/// minimise the largest `V` at `frequencies`, and that largest `V`: the cone program of the
/// module doc.
fn best_amplitudes(frequencies: &[(f64, f64)], times: &[f64]) -> Result<(f64, Vec<f64>), Search> {
    let taps = times.len();
    let duration = times.last().copied().unwrap_or(0.0);
    // Rows: the sum (zero cone), the taps' signs (non-negative cone), then per frequency
    // the cone (s, Re, Im). Columns: the taps, then s.
    let cone_row = |i: usize| 1 + taps + 3 * i;
    let rows = cone_row(frequencies.len());
    let mut columns = Vec::with_capacity(taps + 1);
    for (k, &t) in times.iter().enumerate() {
        let mut column = vec![(0, 1.0), (1 + k, -1.0)];
        for (i, &(w, zeta)) in frequencies.iter().enumerate() {
            let decay = math::exp(zeta * w * (t - duration));
            let (sin, cos) = math::sin_cos(w * ((1.0 - zeta) * (1.0 + zeta)).sqrt() * t);
            column.push((cone_row(i) + 1, -decay * cos));
            column.push((cone_row(i) + 2, -decay * sin));
        }
        columns.push(column);
    }
    columns.push(
        (0..frequencies.len())
            .map(|i| (cone_row(i), -1.0))
            .collect(),
    );
    let a = csc(rows, &columns);
    let mut b = vec![0.0; rows];
    b[0] = 1.0;
    let mut q = vec![0.0; taps + 1];
    q[taps] = 1.0;
    let p = CscMatrix::zeros((taps + 1, taps + 1));
    let mut cones = vec![
        SupportedConeT::ZeroConeT(1),
        SupportedConeT::NonnegativeConeT(taps),
    ];
    cones.extend(
        frequencies
            .iter()
            .map(|_| SupportedConeT::SecondOrderConeT(3)),
    );
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .tol_gap_abs(SOLVER_TOLERANCE)
        .tol_gap_rel(SOLVER_TOLERANCE)
        .tol_feas(SOLVER_TOLERANCE)
        .build()
        .map_err(|e| Search::Solver(e.to_string()))?;
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings)
        .map_err(|e| Search::Solver(e.to_string()))?;
    solver.solve();
    match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => {
            // V recomputed from the amplitudes, not the solver's s: its feasibility
            // tolerance is relative, and the bisection must judge what is delivered.
            let amplitudes: Vec<f64> = solver.solution.x[..taps]
                .iter()
                .map(|a| a.max(0.0))
                .collect();
            let shaper = normalized(
                &times
                    .iter()
                    .copied()
                    .zip(amplitudes.iter().copied())
                    .collect::<Vec<_>>(),
            );
            let v = frequencies
                .iter()
                .map(|&(w, zeta)| residual_vibration(&shaper, w, zeta))
                .fold(0.0, f64::max);
            Ok((v, amplitudes))
        }
        status => Err(Search::Solver(format!("{status:?}"))),
    }
}

/// A compressed-column matrix of `rows` rows from its columns' (row, value) entries, each
/// column's rows ascending.
fn csc(rows: usize, columns: &[Vec<(usize, f64)>]) -> CscMatrix<f64> {
    let mut colptr = vec![0];
    let (mut rowval, mut nzval) = (Vec::new(), Vec::new());
    for column in columns {
        for &(row, value) in column {
            rowval.push(row);
            nzval.push(value);
        }
        colptr.push(rowval.len());
    }
    CscMatrix::new(rows, columns.len(), colptr, rowval, nzval)
}

/// The grid's times over `duration`.
fn grid(duration: f64) -> Vec<f64> {
    (0..=GRID)
        .map(|k| duration * k as f64 / GRID as f64)
        .collect()
}

/// The grid amplitudes over `duration` as impulses, the solver's residue dropped.
fn on_grid(duration: f64, amplitudes: &[f64]) -> ImpulseSequence {
    let kept: Vec<(f64, f64)> = grid(duration)
        .into_iter()
        .zip(amplitudes.iter().copied())
        .filter(|(_, a)| *a > NEGLIGIBLE)
        .collect();
    normalized(&kept)
}

/// The grid design with each run of neighbouring impulses merged into one at the run's
/// centre of amplitude, the amplitudes solved again for the merged times, and the times
/// scaled by the smallest factor within `1 -/+ MAX_STRETCH` that keeps the largest `V`
/// within `target` (below the factor that makes it smallest, found by golden section);
/// `None` where no factor does.
fn merged(
    frequencies: &[(f64, f64)],
    target: f64,
    duration: f64,
    amplitudes: &[f64],
) -> Result<Option<ImpulseSequence>, Search> {
    let largest = amplitudes.iter().copied().fold(0.0, f64::max);
    let mut centres: Vec<f64> = Vec::new();
    let mut run = (0.0, 0.0, false);
    for (t, a) in grid(duration).into_iter().zip(amplitudes.iter().copied()) {
        if a > RUN_FRACTION * largest {
            run = (run.0 + a, run.1 + a * t, true);
        } else if run.2 {
            centres.push(run.1 / run.0);
            run = (0.0, 0.0, false);
        }
    }
    if run.2 {
        centres.push(run.1 / run.0);
    }
    let Some(&start) = centres.first() else {
        return Ok(None);
    };
    let at = |stretch: f64| -> Result<(f64, Vec<(f64, f64)>), Search> {
        let times: Vec<f64> = centres.iter().map(|t| (t - start) * stretch).collect();
        let (v, merged) = best_amplitudes(frequencies, &times)?;
        Ok((v, times.into_iter().zip(merged).collect()))
    };
    let best = golden_minimum(
        |stretch| Ok(at(stretch)?.0),
        1.0 - MAX_STRETCH,
        1.0 + MAX_STRETCH,
        STRETCH_SEARCH,
    )?;
    // The shortest stretch below the best one that still keeps within target.
    let (mut short, mut long) = (1.0 - MAX_STRETCH, best);
    let (v, mut pairs) = at(long)?;
    if v > target {
        return Ok(None);
    }
    if at(short)?.0 <= target {
        long = short;
        pairs = at(long)?.1;
    }
    while long - short > DURATION_TOLERANCE {
        let middle = 0.5 * (short + long);
        let (v, candidate) = at(middle)?;
        if v <= target {
            (long, pairs) = (middle, candidate);
        } else {
            short = middle;
        }
    }
    let proper = pairs.iter().all(|(_, a)| *a > NEGLIGIBLE);
    Ok(proper.then(|| normalized(&pairs)))
}

/// Impulses from `(time, amplitude)` pairs: the amplitudes scaled to sum to one (the
/// solver's own rounding), the first impulse moved to t = 0.
fn normalized(pairs: &[(f64, f64)]) -> ImpulseSequence {
    let total: f64 = pairs.iter().map(|(_, a)| a).sum();
    let start = pairs.first().map_or(0.0, |(t, _)| *t);
    ImpulseSequence {
        amplitudes: pairs.iter().map(|(_, a)| a / total).collect(),
        times: pairs.iter().map(|(t, _)| t - start).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shaping::{band_edges, design as closed_form, ShaperKind};

    /// The paper's design frequency, Hz.
    const F_N: f64 = 0.3153;
    const V_TOL: f64 = 0.05;

    fn band(f_low: f64, f_high: f64, zeta: f64) -> Band {
        Band::new(("f_low", f_low), ("f_high", f_high), ("zeta", zeta)).unwrap()
    }

    fn assert_close(actual: &[f64], expected: &[f64], tol: f64) {
        assert_eq!(actual.len(), expected.len(), "{actual:?} vs {expected:?}");
        for (a, e) in actual.iter().zip(expected) {
            assert!((a - e).abs() <= tol, "{actual:?} vs {expected:?}");
        }
    }

    #[test]
    fn a_single_frequency_needs_two_impulses_2_acos_v_over_omega_apart() {
        // Two equal impulses T apart leave |cos(omega T / 2)|: V_tol at
        // T = 2 acos(V_tol)/omega, 0.968 of ZV's half period at 5 %.
        let omega = 2.0 * PI * F_N;
        let si = design(&[band(F_N, F_N, 0.0)], V_TOL, 60.0).unwrap();
        assert_close(&si.shaper.amplitudes, &[0.5, 0.5], 1e-9);
        assert_close(
            &si.shaper.times,
            &[0.0, 2.0 * math::acos(V_TOL) / omega],
            1e-7,
        );
        assert!((si.v_max - V_TOL).abs() < 1e-7, "{}", si.v_max);
    }

    #[test]
    fn as_the_tolerance_vanishes_a_single_frequency_gives_zv() {
        // V_tol -> 0: ZV, two halves half a period apart (1.5858 s at f_n).
        let si = design(&[band(F_N, F_N, 0.0)], 1e-6, 60.0).unwrap();
        let zv = closed_form(ShaperKind::Zv, F_N, 0.0, V_TOL).unwrap();
        assert_close(&si.shaper.amplitudes, &zv.amplitudes, 1e-9);
        assert_close(&si.shaper.times, &zv.times, 1e-5);
    }

    #[test]
    fn the_ei_bands_give_the_ei_shapers() {
        // The band where each undamped EI keeps V <= 5 % (0.80-1.20, 0.64-1.36 and
        // 0.52-1.48 of f_n) is met by no shorter shaper than the EI itself.
        let omega_n = 2.0 * PI * F_N;
        for kind in [
            ShaperKind::Ei,
            ShaperKind::TwoHumpEi,
            ShaperKind::ThreeHumpEi,
        ] {
            let ei = closed_form(kind, F_N, 0.0, V_TOL).unwrap();
            let (low, high) = band_edges(&ei, omega_n, 0.0, V_TOL).unwrap();
            let si = design(&[band(low * F_N, high * F_N, 0.0)], V_TOL, 60.0).unwrap();
            assert_close(&si.shaper.amplitudes, &ei.amplitudes, 1e-6);
            assert_close(&si.shaper.times, &ei.times, 1e-6);
            assert!(si.v_max <= V_TOL * (1.0 + SLACK) && si.v_max > 0.9999 * V_TOL);
        }
    }

    #[test]
    fn a_damped_band_is_held_below_the_tolerance() {
        // Rope lengths 1.5-4 m (0.249-0.407 Hz) with 2 % damping: every frequency of the
        // band, by an independent scan of 5000 points, stays within V_tol.
        let b = band(0.249, 0.407, 0.02);
        let si = design(&[b], V_TOL, 60.0).unwrap();
        let worst = (0..5000)
            .map(|i| 2.0 * PI * (b.f_low + (b.f_high - b.f_low) * i as f64 / 4999.0))
            .map(|w| residual_vibration(&si.shaper, w, b.zeta))
            .fold(0.0, f64::max);
        assert!(worst <= V_TOL * (1.0 + SLACK), "{worst}");
        assert!(si.shaper.amplitudes.iter().all(|a| *a > 0.0));
        assert!((si.shaper.amplitudes.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        // Shorter than the two-hump EI at the band's centre, which covers it too
        // (0.64-1.36 of its design frequency, wider than 0.249/0.328-0.407/0.328).
        let centre = 0.5 * (b.f_low + b.f_high);
        let two_hump = closed_form(ShaperKind::TwoHumpEi, centre, 0.0, V_TOL).unwrap();
        assert!(si.shaper.duration() < two_hump.duration());
    }

    #[test]
    fn two_bands_in_one_design_are_no_longer_than_their_convolution() {
        let bands = [band(0.28, 0.35, 0.0), band(0.9, 1.1, 0.01)];
        let joint = design(&bands, V_TOL, 60.0).unwrap();
        let first = design(&bands[..1], V_TOL, 60.0).unwrap();
        let second = design(&bands[1..], V_TOL, 60.0).unwrap();
        let convolved = first.shaper.convolve(&second.shaper);
        assert!(largest_residual(&convolved, &bands) <= V_TOL * (1.0 + SLACK));
        assert!(joint.v_max <= V_TOL * (1.0 + SLACK));
        assert!(
            joint.shaper.duration() <= convolved.duration(),
            "{} > {}",
            joint.shaper.duration(),
            convolved.duration()
        );
    }

    #[test]
    fn a_band_too_wide_for_duration_max_is_refused_with_the_figures() {
        // A decade of frequencies within 5 % needs a shaper of many periods: not in 10 s.
        let err = design(&[band(0.1, 1.0, 0.0)], V_TOL, 10.0).unwrap_err();
        let text = err.to_string();
        assert!(matches!(err, BandError::TooWide { .. }), "{text}");
        for part in [
            "duration_max = 10 s",
            "[0.1, 1] Hz",
            "f_high/f_low = 10.000",
            "V_tol = 0.05",
        ] {
            assert!(text.contains(part), "{text}");
        }
    }

    #[test]
    fn bad_bands_are_refused_by_name() {
        let named =
            |low, high, zeta| Band::new(("f_low2", low), ("f_high2", high), ("zeta2", zeta));
        assert_eq!(named(0.0, 1.0, 0.0).unwrap_err().name, "f_low2");
        assert_eq!(named(0.5, 0.4, 0.0).unwrap_err().name, "f_high2");
        assert!(named(0.5, 0.4, 0.0)
            .unwrap_err()
            .to_string()
            .contains("[f_low2, inf) = [0.5, inf)"));
        assert_eq!(named(0.5, f64::NAN, 0.0).unwrap_err().name, "f_high2");
        assert_eq!(named(0.5, 0.6, 1.0).unwrap_err().name, "zeta2");
        assert_eq!(
            design(&[band(0.3, 0.4, 0.0)], 0.0, 60.0).unwrap_err(),
            BandError::Range(check("V_tol", 0.0, "(0, 1)", |_| false).unwrap_err())
        );
    }
}
