//! The priority queue of the marching loops: a binary heap with one entry per vertex and
//! decrease-key (an indexed heap), ordered by `(distance, tie)`.
//!
//! A vertex's tentative distance usually improves a few times before it is frozen. A heap with
//! lazy deletion pushes an entry each time and later pops and discards the stale ones; here the
//! vertex's entry moves up instead (a short climb: new values sit near the front's far end,
//! at the bottom of the heap), so the heap holds only the front and each vertex is popped
//! once. Keys are the bits of the non-negative distances, which order like the numbers.
//!
//! Pops come out in increasing `(distance, tie)` order over the vertices present, which is
//! the order in which a lazy binary heap ordered by `(distance, tie)` yields its valid
//! entries: the marching order, and so every bit of the result, is the same.

/// One entry: the distance's bits, the tie-breaking key, the vertex.
#[derive(Copy, Clone, Debug)]
pub(crate) struct Item {
    pub(crate) key: u64,
    pub(crate) tie: u32,
    pub(crate) v: u32,
}

impl Item {
    #[inline(always)]
    fn less(&self, other: &Item) -> bool {
        (self.key, self.tie) < (other.key, other.tie)
    }
}

/// An indexed min-heap of vertices (see the module docs).
pub(crate) struct IndexedHeap {
    items: Vec<Item>,
    /// Per vertex: its index in `items`, or `u32::MAX` when absent.
    pos: Vec<u32>,
}

const ABSENT: u32 = u32::MAX;

impl IndexedHeap {
    /// An empty heap for vertices `0..n`.
    pub(crate) fn new(n: usize) -> Self {
        Self {
            items: Vec::with_capacity(256),
            pos: vec![ABSENT; n],
        }
    }

    /// Inserts `v` with distance `d` (non-negative), or lowers its distance to `d` if it is
    /// present; `d` must then be smaller than its present distance (as the callers ensure).
    #[inline(always)]
    pub(crate) fn push(&mut self, d: f64, v: u32, tie: u32) {
        let key = d.to_bits();
        debug_assert!(d >= 0.0);
        let item = Item { key, tie, v };
        let mut i = self.pos[v as usize];
        if i == ABSENT {
            i = self.items.len() as u32;
            self.items.push(item);
        } else {
            debug_assert!(item.less(&self.items[i as usize]));
        }
        self.sift_up(i as usize, item);
    }

    #[inline(always)]
    fn sift_up(&mut self, mut i: usize, item: Item) {
        while i > 0 {
            let parent = (i - 1) / 2;
            let p = self.items[parent];
            if !item.less(&p) {
                break;
            }
            self.items[i] = p;
            self.pos[p.v as usize] = i as u32;
            i = parent;
        }
        self.items[i] = item;
        self.pos[item.v as usize] = i as u32;
    }

    /// The vertex with the smallest `(distance, tie)`, removed.
    #[inline]
    pub(crate) fn pop(&mut self) -> Option<Item> {
        let last = self.items.pop()?;
        if self.items.is_empty() {
            self.pos[last.v as usize] = ABSENT;
            return Some(last);
        }
        let top = self.items[0];
        self.pos[top.v as usize] = ABSENT;
        // Sift the last item down from the root.
        let len = self.items.len();
        let mut i = 0;
        loop {
            let l = 2 * i + 1;
            if l >= len {
                break;
            }
            let r = l + 1;
            let c = if r < len && self.items[r].less(&self.items[l]) {
                r
            } else {
                l
            };
            let child = self.items[c];
            if !child.less(&last) {
                break;
            }
            self.items[i] = child;
            self.pos[child.v as usize] = i as u32;
            i = c;
        }
        self.items[i] = last;
        self.pos[last.v as usize] = i as u32;
        Some(top)
    }

    /// The entry [`Self::pop`] would return.
    #[inline(always)]
    pub(crate) fn peek(&self) -> Option<&Item> {
        self.items.first()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The heap pops what a lazy list of `(distance, tie)` entries would yield as valid
    /// entries, for decrease-keys interleaved with pops (a Dijkstra-like pattern with
    /// repeated distances).
    #[test]
    fn pops_in_order_with_ties() {
        let n = 200;
        let mut h = IndexedHeap::new(n);
        let mut current = vec![f64::INFINITY; n];
        let mut done = vec![false; n];
        let mut popped = Vec::new();
        let mut state = 12345u64;
        let mut rnd = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut last = 0.0f64;
        for _ in 0..2000 {
            for _ in 0..(rnd() % 4) {
                let v = (rnd() % n as u64) as usize;
                let d = last + [0.0, 0.25, 1.0, 3.5][(rnd() % 4) as usize];
                if !done[v] && d < current[v] {
                    current[v] = d;
                    h.push(d, v as u32, (n - v) as u32);
                }
            }
            if rnd() % 2 == 0 {
                // The expected next: smallest (current, tie) over present vertices.
                let expected = (0..n)
                    .filter(|&v| !done[v] && current[v].is_finite())
                    .min_by(|&a, &b| {
                        current[a]
                            .total_cmp(&current[b])
                            .then((n - a).cmp(&(n - b)))
                    });
                let got = h.pop();
                assert_eq!(got.map(|x| x.v as usize), expected);
                if let Some(x) = got {
                    let v = x.v as usize;
                    assert_eq!(f64::from_bits(x.key), current[v]);
                    done[v] = true;
                    last = current[v];
                    popped.push(v);
                }
            }
        }
        assert!(popped.len() > 150);
    }
}
