//! The results page (`docs/results.md`) is written by several commands, each owning one
//! section between two marker comments: `cargo xtask ablate` its leave-one-out and per-category
//! tables, `cargo xtask robust --write-results` its robustness tables. A command replaces its
//! own section and leaves the rest of the page as it is.

use anyhow::{Result, bail};

/// Where a section goes when the page does not have it yet.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Place {
    /// After the page's title (its first line, when that is a `# ` heading), else first.
    Top,
    /// At the end of the page.
    End,
}

/// `page` with the text from `begin` to `end` (both marker lines included) replaced by
/// `section`, which should start with `begin` and end with `end` and a newline; where the page
/// has neither marker, `section` goes in at `place`. An error when the page has one marker
/// without the other, or them in the wrong order (the page was edited by hand).
pub fn splice(page: &str, section: &str, begin: &str, end: &str, place: Place) -> Result<String> {
    match (page.find(begin), page.find(end)) {
        (Some(b), Some(e)) if b < e => {
            let after = &page[e + end.len()..];
            let after = after.strip_prefix('\n').unwrap_or(after);
            Ok(format!("{}{section}{after}", &page[..b]))
        }
        (None, None) => Ok(match place {
            Place::End => {
                let sep = if page.is_empty() || page.ends_with("\n\n") {
                    ""
                } else if page.ends_with('\n') {
                    "\n"
                } else {
                    "\n\n"
                };
                format!("{page}{sep}{section}")
            }
            Place::Top => {
                let title_end = if page.starts_with("# ") {
                    page.find('\n').map_or(page.len(), |i| i + 1)
                } else {
                    0
                };
                let (head, rest) = page.split_at(title_end);
                let head = if head.is_empty() || head.ends_with("\n\n") {
                    head.to_owned()
                } else {
                    format!("{head}\n")
                };
                let rest = rest.trim_start_matches('\n');
                let sep = if rest.is_empty() { "" } else { "\n" };
                format!("{head}{section}{sep}{rest}")
            }
        }),
        _ => bail!("the results page has the marker `{begin}` or `{end}` without the other"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const B: &str = "<!-- x: begin -->";
    const E: &str = "<!-- x: end -->";

    #[test]
    fn a_section_is_put_in_once_then_replaced_and_the_rest_stays() {
        let a = format!("{B}\n## X\nA\n{E}\n");
        let b = format!("{B}\n## X\nB\n{E}\n");
        let page = "# Results\n\n## Other\ntext\n";
        let top = splice(page, &a, B, E, Place::Top).unwrap();
        assert_eq!(top, format!("# Results\n\n{a}\n## Other\ntext\n"));
        let again = splice(&top, &b, B, E, Place::Top).unwrap();
        assert_eq!(again, format!("# Results\n\n{b}\n## Other\ntext\n"));
        let end = splice(page, &a, B, E, Place::End).unwrap();
        assert_eq!(end, format!("{page}\n{a}"));
        assert_eq!(
            splice(&end, &b, B, E, Place::End).unwrap(),
            format!("{page}\n{b}")
        );
        assert_eq!(splice("", &a, B, E, Place::Top).unwrap(), a);
        assert!(splice(&format!("{page}{B}\n"), &b, B, E, Place::End).is_err());
        assert!(splice(&format!("{E}\n{B}\n"), &b, B, E, Place::End).is_err());
    }
}
