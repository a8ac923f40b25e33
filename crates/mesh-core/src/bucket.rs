//! A counting sort by a small integer key, shared by the mesh's face and edge groupings.

/// The items `visit` yields as `(key, item)` (every key below `num_keys`), grouped by key in
/// ascending key order, in the order they were yielded within a key; and the start of each
/// key's run (`num_keys + 1` offsets, the last the item count). `visit` is called twice (to
/// count, then to place) and must yield the same items both times.
pub(crate) fn bucket_by_key<T: Copy + Default>(
    num_keys: usize,
    visit: impl Fn(&mut dyn FnMut(usize, T)),
) -> (Vec<T>, Vec<u32>) {
    let mut start = vec![0u32; num_keys + 1];
    visit(&mut |k, _| start[k + 1] += 1);
    for k in 0..num_keys {
        start[k + 1] += start[k];
    }
    let mut fill = start.clone();
    let mut items = vec![T::default(); start[num_keys] as usize];
    visit(&mut |k, item| {
        items[fill[k] as usize] = item;
        fill[k] += 1;
    });
    (items, start)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn items_come_grouped_by_key_in_their_order() {
        let pairs = [(2, 'a'), (0, 'b'), (2, 'c'), (3, 'd'), (0, 'e')];
        let (items, start) = bucket_by_key(5, |visit| {
            for &(k, c) in &pairs {
                visit(k, c);
            }
        });
        assert_eq!(items, ['b', 'e', 'a', 'c', 'd']);
        assert_eq!(start, [0, 2, 2, 4, 5, 5]);
    }
}
