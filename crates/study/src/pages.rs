//! Replay pages of a study's trials: `replays/trial-<index>.html`, one per trial, written by
//! the experiment as each trial finishes; one copy of the script beside them
//! ([`replay::Script::File`]), each trial's data once in `replays/data/` and each mesh once in
//! `replays/meshes/`, loaded by every page that shows them; and `replays/index.html`, the
//! study's table with a link per row.

use crate::Point;
use std::path::{Path, PathBuf};

/// Where a run writes its trials' pages.
#[derive(Clone, Debug)]
pub struct Pages {
    /// The directory (`<out>/replays`).
    pub dir: PathBuf,
    /// The study's factor paths, to title the pages.
    pub factors: Vec<String>,
    /// The mesh files the pages draw, each read once (`ROS_PACKAGE_PATH`'s directories; set
    /// others with [`Pages::package_path`]).
    pub meshes: std::sync::Arc<replay::mesh::MeshLibrary>,
}

/// Control steps between recorded samples for a page: the coarsest that still records at
/// [`replay::PLOT_RATE`] and divides `every` (the recording the trial already has, 0 for
/// none), so that every `every`-th step is still among them.
pub fn record_every(control_dt: f64, every: usize) -> usize {
    let most = ((1.0 / (control_dt * replay::PLOT_RATE)).floor() as usize).max(1);
    if every == 0 {
        return most;
    }
    (1..=most.min(every))
        .rev()
        .find(|d| every.is_multiple_of(*d))
        .unwrap_or(1)
}

impl Pages {
    /// Pages in `dir` (created, with the script; the pages of an earlier run there removed, so
    /// that no index links one) for a study of `factors`.
    pub fn new(dir: &Path, factors: &[String]) -> Result<Self, String> {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        let entries =
            std::fs::read_dir(dir).map_err(|e| format!("cannot read {}: {e}", dir.display()))?;
        for e in entries.flatten() {
            if e.path().extension().is_some_and(|x| x == "html") {
                std::fs::remove_file(e.path())
                    .map_err(|x| format!("cannot remove {}: {x}", e.path().display()))?;
            }
        }
        for sub in ["data", "meshes"] {
            let d = dir.join(sub);
            if d.is_dir() {
                std::fs::remove_dir_all(&d)
                    .map_err(|x| format!("cannot remove {}: {x}", d.display()))?;
            }
        }
        replay::write_script(dir).map_err(|e| format!("{}/replay.js: {e}", dir.display()))?;
        Ok(Self {
            dir: dir.to_path_buf(),
            factors: factors.to_vec(),
            meshes: std::sync::Arc::new(replay::mesh::MeshLibrary::new(
                replay::mesh::PackagePath::with_environment(&[]),
            )),
        })
    }

    /// Looks for `package://` meshes in `dirs` before `ROS_PACKAGE_PATH`.
    pub fn package_path(mut self, dirs: &[PathBuf]) -> Self {
        self.meshes = std::sync::Arc::new(replay::mesh::MeshLibrary::new(
            replay::mesh::PackagePath::with_environment(dirs),
        ));
        self
    }

    /// The file name of trial `index`'s page.
    pub fn file(index: usize) -> String {
        format!("trial-{index:05}.html")
    }

    /// A trial's title: its number, replicate and levels.
    pub fn title<C>(&self, p: &Point<C>) -> String {
        let levels: Vec<String> = self
            .factors
            .iter()
            .zip(&p.levels)
            .map(|(f, l)| format!("{f} = {l}"))
            .collect();
        format!(
            "Trial {} (replicate {}){}{}",
            p.index,
            p.replicate,
            if levels.is_empty() { "" } else { ": " },
            levels.join(", ")
        )
    }

    /// Writes the page of trial `p` showing `traces`, their data and meshes in the directory's
    /// shared files ([`replay::share`]); returns them encoded (to show again on another page,
    /// which loads the same files).
    pub fn write<C>(
        &self,
        p: &Point<C>,
        traces: &[replay::Trace],
    ) -> Result<Vec<replay::Encoded>, String> {
        let mut encoded: Vec<replay::Encoded> = traces.iter().map(replay::encode).collect();
        for (k, e) in encoded.iter_mut().enumerate() {
            let name = format!("trial-{:05}-{k}", p.index);
            replay::share(&self.dir, &name, e)
                .map_err(|x| format!("cannot write {}/data/{name}.js: {x}", self.dir.display()))?;
        }
        self.write_encoded(&Self::file(p.index), &self.title(p), &encoded)?;
        Ok(encoded)
    }

    /// Writes `file` in the directory: a page of `traces` titled `title`.
    pub fn write_encoded(
        &self,
        file: &str,
        title: &str,
        traces: &[replay::Encoded],
    ) -> Result<(), String> {
        let path = self.dir.join(file);
        std::fs::write(
            &path,
            replay::html(title, traces, replay::Script::File("replay.js")),
        )
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
    }
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// One row of an index: its cells and the page it links (a file name in the directory).
pub type Row = (Vec<String>, Option<String>);

/// Writes `dir/index.html`: `title`, an introduction (text), then sections of (heading, table
/// header, rows), each row linked to its page.
pub fn index(
    dir: &Path,
    title: &str,
    intro: &str,
    sections: &[(String, Vec<String>, Vec<Row>)],
) -> Result<(), String> {
    let mut body = String::new();
    for (heading, header, rows) in sections {
        body.push_str(&format!("<h2>{}</h2>\n<table>\n<tr>", esc(heading)));
        for h in header {
            body.push_str(&format!("<th>{}</th>", esc(h)));
        }
        body.push_str("<th>replay</th></tr>\n");
        for (cells, link) in rows {
            body.push_str("<tr>");
            for c in cells {
                body.push_str(&format!("<td>{}</td>", esc(c)));
            }
            match link {
                Some(f) => body.push_str(&format!("<td><a href=\"{}\">open</a></td>", esc(f))),
                None => body.push_str("<td>—</td>"),
            }
            body.push_str("</tr>\n");
        }
        body.push_str("</table>\n");
    }
    let page = format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{t}</title>
<style>
body {{ font: 14px system-ui, sans-serif; margin: 16px; color: #222; }}
table {{ border-collapse: collapse; margin-bottom: 24px; }}
th, td {{ border: 1px solid #ddd; padding: 3px 8px; text-align: right; }}
th {{ background: #f4f5f7; position: sticky; top: 0; }}
tr:hover td {{ background: #fff8e1; }}
</style></head><body>
<h1>{t}</h1>
<p>{intro}</p>
{body}</body></html>
"#,
        t = esc(title),
        intro = esc(intro),
    );
    let path = dir.join("index.html");
    std::fs::write(&path, page).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::record_every;

    #[test]
    fn a_page_records_at_least_at_the_plot_rate_and_keeps_the_recording_it_had() {
        // 200 Hz control: 50 Hz is every 4th step; with every 10th recorded, every 2nd (100 Hz).
        assert_eq!(record_every(0.005, 0), 4);
        assert_eq!(record_every(0.005, 10), 2);
        assert_eq!(record_every(0.001, 0), 20);
        assert_eq!(record_every(0.001, 7), 7);
        assert_eq!(record_every(0.001, 30), 15);
        // Slower than the plot rate: every step.
        assert_eq!(record_every(0.1, 0), 1);
        for (dt, every) in [(0.005, 10), (0.001, 30), (0.002, 9)] {
            let r = record_every(dt, every);
            assert_eq!(every % r, 0);
            assert!(1.0 / (dt * r as f64) >= replay::PLOT_RATE);
        }
    }
}
