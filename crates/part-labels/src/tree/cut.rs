//! Cutting a [`PartTree`]: the labelling at a segment count or a salience threshold.

use super::{Cut, PartNode, PartTree};

impl PartTree {
    /// The labelling at `cut`: one label per face, `0..n`, nested across counts (see the module
    /// docs).
    pub fn labels(&self, cut: Cut) -> Vec<u32> {
        let selected = match cut {
            Cut::Auto => self.selected(self.nearest_parts(self.auto_parts())),
            Cut::Parts(n) => self.selected(self.nearest_parts(n)),
            Cut::Salience(t) => self.salient(t),
        };
        self.labels_of(&selected)
    }

    /// The labelling of the nodes `selected` (closed under parents, the roots in).
    fn labels_of(&self, selected: &[bool]) -> Vec<u32> {
        // The nearest selected ancestor-or-self of every node.
        let mut up: Vec<usize> = (0..self.nodes.len()).collect();
        for (id, slot) in up.iter_mut().enumerate() {
            let mut a = id;
            while !selected[a] {
                match self.nodes[a].parent {
                    Some(p) => a = p,
                    None => break,
                }
            }
            *slot = a;
        }
        // Label numbers: the selected segments in label order, then the dropped in level order.
        let mut number: Vec<Option<u32>> = vec![None; self.nodes.len()];
        let mut next = 0u32;
        for (id, node) in self.nodes.iter().enumerate() {
            if selected[id] && node.auto_label.is_some() {
                number[id] = Some(next);
                next += 1;
            }
        }
        let mut holder: Vec<usize> = self.auto_labels.iter().map(|&l| l as usize).collect();
        for &id in self.order.iter().filter(|&&id| selected[id]) {
            if self.nodes[id].auto_label.is_none() {
                number[id] = Some(next);
                next += 1;
                for f in &self.taken[id] {
                    holder[f.to_usize()] = id;
                }
            }
        }
        // `up` ends at a selected node: the roots are always selected (0 only for a tree
        // without them, which has no faces).
        holder.iter().map(|&h| number[up[h]].unwrap_or(0)).collect()
    }

    /// The segment count [`Self::labels`] cuts for a request of `n`: `n` clamped to
    /// [`Self::min_parts`]`..=`[`Self::max_parts`]. Front ends warn where it is not `n`.
    pub fn nearest_parts(&self, n: usize) -> usize {
        n.clamp(self.min_parts(), self.max_parts().max(self.min_parts()))
    }

    /// Which nodes are in the labelling with `n` segments.
    fn selected(&self, n: usize) -> Vec<bool> {
        let mut s = vec![false; self.nodes.len()];
        for &id in self.order.iter().take(n) {
            s[id] = true;
        }
        s
    }

    /// Which nodes are in the labelling cut at salience `t` ([`Cut::Salience`]).
    fn salient(&self, t: f64) -> Vec<bool> {
        self.select_where(|_, node| node.salience >= t)
    }

    /// The roots, then in level order (a parent before its children) every node with a level
    /// that `keep` (given its id) takes and whose parent is in.
    fn select_where(&self, keep: impl Fn(usize, &PartNode) -> bool) -> Vec<bool> {
        let mut s = vec![false; self.nodes.len()];
        for (k, &id) in self.order.iter().enumerate() {
            let node = &self.nodes[id];
            s[id] = k < self.roots || (node.parent.is_some_and(|p| s[p]) && keep(id, node));
        }
        s
    }

    /// The labelling of the roots and of every node (by level order, given its id) that
    /// `keep` takes and whose parent is in: the cut of any rule that respects the tree, e.g.
    /// `|_, n| n.salience >= t` for [`Cut::Salience`]. Numbered as [`Self::labels`].
    pub fn labels_where(&self, keep: impl Fn(usize, &PartNode) -> bool) -> Vec<u32> {
        self.labels_of(&self.select_where(keep))
    }

    /// The segment count of the labelling cut at salience `t` ([`Cut::Salience`]).
    pub fn salience_parts(&self, t: f64) -> usize {
        self.salient(t).iter().filter(|&&x| x).count()
    }
}
