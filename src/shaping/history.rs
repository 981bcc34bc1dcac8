//! The past of one input signal, kept as pieces between communication points.
//!
//! From each communication point on the input is a line (a held value, or a value with
//! a slope), so its value at any earlier time is known exactly: a delayed input is never
//! rounded to a step.

use crate::instant::tolerance as instant_tolerance;
use std::cell::Cell;
use std::collections::VecDeque;

/// One piece of the input: from `start` on, u(s) = value + slope (s - start).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piece {
    /// Time from which the piece holds.
    pub start: f64,
    /// Value at `start`.
    pub value: f64,
    /// Time derivative over the piece.
    pub slope: f64,
    /// The integral of the input from the first piece's start to this piece's start.
    pub area: f64,
}

impl Piece {
    /// The integral of the input from `start` to `s` on this piece.
    fn integral_to(&self, s: f64) -> f64 {
        let d = s - self.start;
        self.value * d + 0.5 * self.slope * d * d
    }

    fn at(&self, s: f64) -> f64 {
        if self.slope == 0.0 {
            self.value
        } else {
            self.value + self.slope * (s - self.start)
        }
    }
}

/// An input's past: a rest value before the first piece, then the pieces, oldest first.
#[derive(Debug, Clone)]
pub struct InputHistory {
    rest: f64,
    pieces: VecDeque<Piece>,
    /// How many pieces have been dropped from the front: a piece's absolute index is its
    /// position plus this, so that search positions survive the dropping.
    dropped: u64,
}

/// Two histories are equal when they hold the same input: the count of dropped pieces is
/// bookkeeping.
impl PartialEq for InputHistory {
    fn eq(&self, other: &Self) -> bool {
        self.rest == other.rest && self.pieces == other.pieces
    }
}

impl InputHistory {
    /// An input that has rested at `rest` until now.
    pub fn new(rest: f64) -> Self {
        Self {
            rest,
            pieces: VecDeque::new(),
            dropped: 0,
        }
    }

    /// The pieces still kept (oldest first), for saving the state.
    pub fn pieces(&self) -> impl Iterator<Item = Piece> + '_ {
        self.pieces.iter().copied()
    }

    /// Number of pieces kept.
    pub fn len(&self) -> usize {
        self.pieces.len()
    }

    /// Whether no piece has been recorded (the input is still at rest).
    pub fn is_empty(&self) -> bool {
        self.pieces.is_empty()
    }

    /// The value the input rested at before the first piece.
    pub fn rest(&self) -> f64 {
        self.rest
    }

    /// Replace the rest value and the pieces (oldest first), for restoring a saved state.
    pub fn restore(&mut self, rest: f64, pieces: impl IntoIterator<Item = Piece>) {
        self.rest = rest;
        self.pieces = pieces.into_iter().collect();
        self.dropped = 0;
    }

    /// From time `t` on (until the next call) the input is `value + slope (s - t)`.
    /// Pieces that no delay up to `horizon` can reach from `t` on are dropped.
    pub fn record(&mut self, t: f64, value: f64, slope: f64, horizon: f64) {
        let piece = |area| Piece {
            start: t,
            value,
            slope,
            area,
        };
        match self.pieces.back_mut() {
            Some(last) if t <= last.start + instant_tolerance(t) => *last = piece(last.area),
            Some(last) => {
                let area = last.area + last.integral_to(t);
                self.pieces.push_back(piece(area));
            }
            None => self.pieces.push_back(piece(0.0)),
        }
        self.dropped += drop_unreachable(&mut self.pieces, |p| p.start, t, horizon) as u64;
    }

    /// The input at an earlier time `s`: on the piece that holds at `s` (a time within
    /// the tolerance of a piece's start belongs to that piece), or the rest value before
    /// the first piece.
    pub fn at(&self, s: f64) -> f64 {
        let after = self
            .pieces
            .partition_point(|p| p.start <= s + instant_tolerance(s));
        self.value_before(after, s)
    }

    /// The input's rate of change at an earlier time `s`: the slope of the piece that holds
    /// there (0 before the first piece, where the input rested).
    pub fn slope_at(&self, s: f64) -> f64 {
        let after = self
            .pieces
            .partition_point(|p| p.start <= s + instant_tolerance(s));
        match after {
            0 => 0.0,
            k => self.pieces[k - 1].slope,
        }
    }

    /// [`at`](Self::at), searching from `cursor` (an absolute piece index where the last
    /// search of this query stream ended) and leaving it where this one ends. The same
    /// piece as the binary search of `at`, found in O(1) while queries move forward.
    pub fn at_from(&self, s: f64, cursor: &mut u64) -> f64 {
        let after = self.locate(s, cursor);
        self.value_before(after, s)
    }

    /// The integral of the input from the first piece's start to `s` (negative before it:
    /// the rest value times the time to the first piece), searched from `cursor` like
    /// [`at_from`](Self::at_from).
    pub fn integral_from(&self, s: f64, cursor: &mut u64) -> f64 {
        let after = self.locate(s, cursor);
        match (after, self.pieces.front()) {
            (_, None) => 0.0,
            (0, Some(first)) => self.rest * (s - first.start),
            (k, _) => {
                let piece = &self.pieces[k - 1];
                piece.area + piece.integral_to(s)
            }
        }
    }

    /// How many pieces start at or before `s` (within the tolerance), walking from
    /// `cursor` and leaving it there as an absolute index.
    fn locate(&self, s: f64, cursor: &mut u64) -> usize {
        let limit = s + instant_tolerance(s);
        let len = self.pieces.len();
        let mut after = (cursor.saturating_sub(self.dropped) as usize).min(len);
        while after < len && self.pieces[after].start <= limit {
            after += 1;
        }
        while after > 0 && self.pieces[after - 1].start > limit {
            after -= 1;
        }
        *cursor = self.dropped + after as u64;
        after
    }

    /// The input at `s` when `after` pieces start at or before it.
    fn value_before(&self, after: usize, s: f64) -> f64 {
        match after {
            0 => self.rest,
            k => self.pieces[k - 1].at(s),
        }
    }

    /// The value of the last piece (the held input), or the rest value.
    pub fn latest(&self) -> f64 {
        self.pieces.back().map_or(self.rest, |p| p.value)
    }
}

/// Search positions in input histories, one per query stream (one impulse of a shaper on
/// one signal), for [`InputHistory::at_from`]. A cache, not part of a filter's value:
/// clones copy it and any two compare equal.
#[derive(Debug, Clone, Default)]
pub struct SearchHints(Vec<Cell<u64>>);

impl SearchHints {
    /// Hints for `streams` query streams.
    pub fn new(streams: usize) -> Self {
        Self((0..streams).map(|_| Cell::new(0)).collect())
    }

    /// `history` at time `s` for query stream `stream` ([`InputHistory::at_from`]).
    pub fn value_at(&self, stream: usize, history: &InputHistory, s: f64) -> f64 {
        self.search(stream, |cursor| history.at_from(s, cursor))
    }

    /// The integral of `history` up to `s` for query stream `stream`
    /// ([`InputHistory::integral_from`]).
    pub fn integral_at(&self, stream: usize, history: &InputHistory, s: f64) -> f64 {
        self.search(stream, |cursor| history.integral_from(s, cursor))
    }

    /// Run `query` from the stream's cursor and keep where it ended; a stream without a
    /// hint searches from the first piece.
    fn search(&self, stream: usize, query: impl FnOnce(&mut u64) -> f64) -> f64 {
        let hint = self.0.get(stream);
        let mut cursor = hint.map_or(0, Cell::get);
        let value = query(&mut cursor);
        if let Some(hint) = hint {
            hint.set(cursor);
        }
        value
    }
}

impl PartialEq for SearchHints {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

/// Drop the oldest of `items` (ordered by their `start` time, each holding until the next
/// one starts) that no time from `now - horizon` on falls into; the last one always stays.
/// Returns how many were dropped.
pub(super) fn drop_unreachable<T>(
    items: &mut VecDeque<T>,
    start: impl Fn(&T) -> f64,
    now: f64,
    horizon: f64,
) -> usize {
    let oldest_needed = now - horizon - 2.0 * instant_tolerance(now);
    let mut dropped = 0;
    while items.len() > 1 && start(&items[1]) < oldest_needed {
        items.pop_front();
        dropped += 1;
    }
    dropped
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_come_from_the_piece_that_holds() {
        // rest 2 before t = 1; then 5 held; from t = 3 on the line 1 + 0.5 (s - 3).
        let mut history = InputHistory::new(2.0);
        history.record(1.0, 5.0, 0.0, 10.0);
        history.record(3.0, 1.0, 0.5, 10.0);
        assert_eq!(history.at(0.5), 2.0);
        assert_eq!(history.at(1.0), 5.0);
        assert_eq!(history.at(2.999), 5.0);
        assert_eq!(history.at(5.0), 2.0);
        assert_eq!(history.latest(), 1.0);
    }

    #[test]
    fn a_search_from_a_cursor_finds_the_piece_of_the_binary_search() {
        // Pieces every 0.01 s with a horizon of 1 s, queried at four delays that move
        // forward with the pieces, at a delay that jumps back, and after a restore (the
        // cursor then points past the pieces): every value equals `at`'s, bit for bit.
        let mut history = InputHistory::new(0.5);
        let delays = [0.0, 0.013, 0.5, 0.999];
        let mut cursors = [0u64; 4];
        for k in 0..2_000 {
            let t = f64::from(k) * 0.01;
            history.record(t, f64::from(k % 13), f64::from(k % 3) - 1.0, 1.0);
            let now = t + 0.004;
            for (cursor, d) in cursors.iter_mut().zip(delays) {
                let s = now - d;
                assert_eq!(
                    history.at_from(s, cursor).to_bits(),
                    history.at(s).to_bits()
                );
            }
            let back = now - 0.9 * f64::from(k % 2);
            assert_eq!(
                history.at_from(back, &mut cursors[0]).to_bits(),
                history.at(back).to_bits()
            );
        }
        let pieces: Vec<Piece> = history.pieces().skip(50).collect();
        history.restore(1.0, pieces);
        let mut cursor = 1_000_000;
        assert_eq!(history.at_from(19.0, &mut cursor), history.at(19.0));
        assert_eq!(history.at_from(-1.0, &mut cursor), 1.0);
    }

    #[test]
    fn the_integral_is_exact_on_the_pieces_and_survives_dropping() {
        // From t = 1: 5 held until 3, then 1 + 0.5 (s - 3): the integral to 3 is 10, to 5
        // is 10 + 2 + 1 = 13; before the first piece the rest value 2 counts backwards.
        // After many more pieces dropped at a short horizon the areas stay absolute.
        let mut history = InputHistory::new(2.0);
        history.record(1.0, 5.0, 0.0, 100.0);
        history.record(3.0, 1.0, 0.5, 100.0);
        let mut cursor = 0;
        assert_eq!(history.integral_from(3.0, &mut cursor), 10.0);
        assert_eq!(history.integral_from(5.0, &mut cursor), 13.0);
        assert_eq!(history.integral_from(0.5, &mut cursor), -1.0);
        let mut history = InputHistory::new(0.0);
        for k in 0..1000 {
            history.record(f64::from(k) * 0.01, 1.0, 0.0, 0.5);
        }
        // A unit input from 0: the integral to 9.995 is 9.995 (to rounding of 1000 sums).
        assert!((history.integral_from(9.995, &mut cursor) - 9.995).abs() < 1e-12);
        assert!(history.len() < 60);
    }

    #[test]
    fn memory_is_bounded_by_the_horizon() {
        // Steps of 0.01 s and a horizon of 1.5 s: ceil(1.5 / 0.01) + 2 pieces at most.
        let mut history = InputHistory::new(0.0);
        for k in 0..10_000 {
            history.record(f64::from(k) * 0.01, f64::from(k % 7), 0.0, 1.5);
        }
        assert!(history.len() <= 152, "{} pieces", history.len());
        // The oldest time still needed, 99.99 - 1.5, is exact.
        let s: f64 = 99.99 - 1.5;
        let k = (s / 0.01).round() as i32;
        assert_eq!(history.at(s + 1e-6), f64::from(k % 7));
    }
}
