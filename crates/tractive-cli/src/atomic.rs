//! Results appear whole or not at all.
//!
//! A command writes its result into a fresh temporary directory ([`ResultDir`]) and moves it
//! into the `--out` directory only when every file is complete. A new `--out` directory is the
//! temporary directory renamed (one atomic step: it is made beside the target, in the same
//! parent). An existing one keeps any files that are not part of the result: the temporary
//! directory is made inside it, and each entry of the new result replaces its namesake by
//! rename; if one rename fails, the entries already moved go back, so the previous result stays
//! complete. SIGINT and SIGTERM are held off while a temporary directory exists (see
//! [`crate::interrupt`]), and it is removed before the program ends.

use std::ffi::OsStr;
use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

use tempfile::TempDir;

use crate::error::CliError;
use crate::interrupt::{self, Deferral};

/// Inside the temporary directory: where replaced entries of the previous result wait until
/// the new result is in place.
const PREVIOUS: &str = ".previous";

/// A result being written, to be moved into `target` by [`ResultDir::commit`]; dropping it
/// uncommitted removes everything written.
pub struct ResultDir {
    target: PathBuf,
    /// The option that named `target`, for messages.
    option: &'static str,
    // Dropped in this order: the temporary directory is removed before signals act again.
    staging: TempDir,
    _deferral: Deferral,
}

impl ResultDir {
    /// A fresh temporary directory for the result meant for `target` (the `--out` directory);
    /// the parent directories of `target` are created if needed.
    pub fn create(target: &Path) -> Result<ResultDir, CliError> {
        Self::create_for("--out", target)
    }

    /// Like [`ResultDir::create`], for the directory given by `option`, which messages name.
    pub fn create_for(option: &'static str, target: &Path) -> Result<ResultDir, CliError> {
        let fail = |e: io::Error| {
            CliError::Failure(format!(
                "{option} {}: cannot write the results there: {e}",
                target.display()
            ))
        };
        let home = match std::fs::metadata(target) {
            Ok(meta) if meta.is_dir() => target.to_path_buf(),
            Ok(_) => return Err(fail(io::Error::other("it is not a directory"))),
            Err(e) if e.kind() == io::ErrorKind::NotFound => {
                let parent = match target.parent() {
                    Some(parent) if !parent.as_os_str().is_empty() => parent,
                    _ => Path::new("."),
                };
                std::fs::create_dir_all(parent).map_err(fail)?;
                parent.to_path_buf()
            }
            Err(e) => return Err(fail(e)),
        };
        let mut builder = tempfile::Builder::new();
        builder.prefix(".tractive-").suffix(".part");
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            // An ordinary directory once in place: as open as the user's umask allows.
            builder.permissions(std::fs::Permissions::from_mode(0o777));
        }
        let deferral = Deferral::begin();
        let staging = builder.tempdir_in(&home).map_err(fail)?;
        deferral.remove_on_signal(staging.path());
        Ok(ResultDir {
            target: target.to_path_buf(),
            option,
            staging,
            _deferral: deferral,
        })
    }

    /// The directory to write the result's files into.
    pub fn path(&self) -> &Path {
        self.staging.path()
    }

    /// Move the finished result into place as a whole; on failure the previous result in the
    /// target stays as it was. What is left of the temporary directory goes when `self` is
    /// dropped, before signals act again.
    pub fn commit(mut self) -> Result<(), CliError> {
        interrupt::checkpoint();
        let fail = |what: &str, e: io::Error| {
            CliError::Failure(format!(
                "{} {}: {what}: {e}",
                self.option,
                self.target.display()
            ))
        };
        if !self.target.is_dir() {
            std::fs::rename(self.staging.path(), &self.target)
                .map_err(|e| fail("cannot move the results into place", e))?;
            // Renamed: nothing is left to remove.
            self.staging.disable_cleanup(true);
            return Ok(());
        }
        let rename = |from: &Path, to: &Path| std::fs::rename(from, to);
        match replace_entries(self.staging.path(), &self.target, &rename) {
            Ok(()) => Ok(()),
            Err(Replacement::RolledBack(e)) => Err(fail("cannot move the results into place", e)),
            Err(Replacement::Stuck(e)) => {
                let kept = self.staging.path().join(PREVIOUS);
                let message = fail(
                    &format!(
                        "cannot move the results into place, nor all of the previous result \
                         back; what is missing is in {}",
                        kept.display()
                    ),
                    e,
                );
                self.staging.disable_cleanup(true);
                Err(message)
            }
        }
    }
}

/// How a failed [`replace_entries`] left the target.
enum Replacement {
    /// As it was before.
    RolledBack(io::Error),
    /// Part of the previous result is still in the temporary directory.
    Stuck(io::Error),
}

/// The file system's rename, or a stand-in in tests.
type Rename<'a> = dyn Fn(&Path, &Path) -> io::Result<()> + 'a;

/// Move every entry of `staging` over its namesake in `target` by `rename`, parking the
/// replaced ones in `staging/.previous`; on failure, undo the moves done.
fn replace_entries(staging: &Path, target: &Path, rename: &Rename<'_>) -> Result<(), Replacement> {
    let parked = staging.join(PREVIOUS);
    let names = std::fs::read_dir(staging)
        .and_then(|entries| {
            entries
                .map(|entry| entry.map(|e| e.file_name()))
                .collect::<io::Result<Vec<_>>>()
        })
        .map_err(Replacement::RolledBack)?;
    std::fs::create_dir(&parked).map_err(Replacement::RolledBack)?;
    let shift = |name: &OsStr, from: &Path, to: &Path| rename(&from.join(name), &to.join(name));
    // Each name moved, with whether it replaced an entry of the previous result.
    let mut moved: Vec<(&OsStr, bool)> = Vec::new();
    let mut failure = None;
    for name in &names {
        let replaces = target.join(name).symlink_metadata().is_ok();
        if replaces {
            if let Err(e) = shift(name, target, &parked) {
                failure = Some(e);
                break;
            }
        }
        if let Err(e) = shift(name, staging, target) {
            if replaces && shift(name, &parked, target).is_err() {
                return Err(Replacement::Stuck(e));
            }
            failure = Some(e);
            break;
        }
        moved.push((name, replaces));
    }
    let Some(error) = failure else {
        return Ok(());
    };
    for (name, replaced) in moved.into_iter().rev() {
        let back = shift(name, target, staging).and_then(|()| {
            if replaced {
                shift(name, &parked, target)
            } else {
                Ok(())
            }
        });
        if back.is_err() {
            return Err(Replacement::Stuck(error));
        }
    }
    Err(Replacement::RolledBack(error))
}

/// Write the single file `path` whole or not at all: through `fill` into a fresh temporary
/// directory beside it (removed on SIGINT or SIGTERM), then renamed over `path`; the parent
/// directories of `path` are created if needed.
pub fn replace_file<F>(path: &Path, fill: F) -> Result<(), CliError>
where
    F: FnOnce(&mut BufWriter<Checkpointed>) -> io::Result<()>,
{
    let fail = |e: io::Error| CliError::Failure(format!("{}: cannot write: {e}", path.display()));
    let (Some(parent), Some(name)) = (path.parent(), path.file_name()) else {
        return Err(fail(io::Error::other("not a file name")));
    };
    let parent = if parent.as_os_str().is_empty() {
        Path::new(".")
    } else {
        parent
    };
    std::fs::create_dir_all(parent).map_err(fail)?;
    let deferral = Deferral::begin();
    let staging = tempfile::Builder::new()
        .prefix(".tractive-")
        .suffix(".part")
        .tempdir_in(parent)
        .map_err(fail)?;
    deferral.remove_on_signal(staging.path());
    let written = staging.path().join(name);
    write_file(&written, fill).map_err(fail)?;
    interrupt::checkpoint();
    std::fs::rename(&written, path).map_err(fail)?;
    // The temporary directory goes before signals act again.
    drop(staging);
    drop(deferral);
    Ok(())
}

/// Write one file of a result through `fill`, buffered; a signal received meanwhile ends the
/// program at the next buffer flush (removing the temporary result).
pub fn write_file<F>(path: &Path, fill: F) -> io::Result<()>
where
    F: FnOnce(&mut BufWriter<Checkpointed>) -> io::Result<()>,
{
    let mut writer = create_file(path)?;
    fill(&mut writer)?;
    finish_file(writer)
}

/// Write `text` as one file of a result; a failure names the file.
pub fn write_text(path: &Path, text: &str) -> Result<(), CliError> {
    write_file(path, |w| w.write_all(text.as_bytes())).map_err(|e| {
        let name = path.file_name().unwrap_or_default().to_string_lossy();
        CliError::Failure(format!("cannot write {name}: {e}"))
    })
}

/// The CSV text of a table with the titles `titles` and the rows `rows`; a failure names the
/// file `name` it was meant for.
pub fn csv_text<R, C>(name: &str, titles: &[String], rows: R) -> Result<String, CliError>
where
    R: IntoIterator<Item = C>,
    C: IntoIterator<Item = String>,
{
    let fail = |e: &dyn std::fmt::Display| CliError::Failure(format!("{name}: {e}"));
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record(titles).map_err(|e| fail(&e))?;
    for row in rows {
        writer.write_record(row).map_err(|e| fail(&e))?;
    }
    let bytes = writer.into_inner().map_err(|e| fail(&e))?;
    String::from_utf8(bytes).map_err(|e| fail(&e))
}

/// A new file of a result, buffered, for a caller that writes it piece by piece; end it with
/// [`finish_file`].
pub fn create_file(path: &Path) -> io::Result<BufWriter<Checkpointed>> {
    Ok(BufWriter::new(Checkpointed(File::create(path)?)))
}

/// Write out what is buffered and wait until the file is on disk.
pub fn finish_file(mut writer: BufWriter<Checkpointed>) -> io::Result<()> {
    writer.flush()?;
    writer.get_ref().0.sync_all()
}

/// A file whose every write is first an [`interrupt::checkpoint`].
pub struct Checkpointed(File);

impl Write for Checkpointed {
    fn write(&mut self, bytes: &[u8]) -> io::Result<usize> {
        interrupt::checkpoint();
        self.0.write(bytes)
    }

    fn flush(&mut self) -> io::Result<()> {
        self.0.flush()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(dir: &Path, name: &str, text: &str) {
        write_file(&dir.join(name), |w| w.write_all(text.as_bytes())).unwrap();
    }

    fn read(path: PathBuf) -> String {
        std::fs::read_to_string(path).unwrap()
    }

    fn names(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }

    #[test]
    fn a_replaced_file_is_whole_and_no_temporary_directory_stays() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("new/report.html");
        replace_file(&path, |w| w.write_all(b"first")).unwrap();
        replace_file(&path, |w| w.write_all(b"second")).unwrap();
        assert_eq!(read(path), "second");
        assert_eq!(names(&dir.path().join("new")), ["report.html"]);
        let failed = replace_file(&dir.path().join("new/other.html"), |_| {
            Err(io::Error::other("no space"))
        });
        assert_eq!(failed.err().unwrap().exit_code(), 1);
        assert_eq!(names(&dir.path().join("new")), ["report.html"]);
    }

    /// A previous result `a` (with a plot), and a file that is not part of it.
    fn previous_result(target: &Path) {
        std::fs::create_dir_all(target.join("plots")).unwrap();
        write(target, "a.csv", "old a");
        write(&target.join("plots"), "p.svg", "old plot");
        write(target, "notes.txt", "mine");
    }

    /// A new result: `a`, `b` and a plot.
    fn new_result(target: &Path) -> ResultDir {
        let result = ResultDir::create(target).unwrap();
        std::fs::create_dir(result.path().join("plots")).unwrap();
        write(result.path(), "a.csv", "new a");
        write(result.path(), "b.csv", "new b");
        write(&result.path().join("plots"), "p.svg", "new plot");
        result
    }

    #[test]
    fn a_new_directory_is_the_temporary_one_renamed() {
        let parent = tempfile::tempdir().unwrap();
        let target = parent.path().join("deeper").join("out");
        let result = new_result(&target);
        assert!(!target.exists(), "nothing in place before the commit");
        result.commit().unwrap();
        assert_eq!(names(&target), ["a.csv", "b.csv", "plots"]);
        assert_eq!(names(&parent.path().join("deeper")), ["out"]);
    }

    #[test]
    fn an_existing_directory_gets_every_new_entry_and_keeps_foreign_files() {
        let target = tempfile::tempdir().unwrap();
        previous_result(target.path());
        new_result(target.path()).commit().unwrap();
        assert_eq!(
            names(target.path()),
            ["a.csv", "b.csv", "notes.txt", "plots"]
        );
        assert_eq!(read(target.path().join("a.csv")), "new a");
        assert_eq!(read(target.path().join("plots").join("p.svg")), "new plot");
        assert_eq!(read(target.path().join("notes.txt")), "mine");
    }

    #[test]
    fn an_uncommitted_result_leaves_nothing_behind() {
        let target = tempfile::tempdir().unwrap();
        previous_result(target.path());
        drop(new_result(target.path()));
        assert_eq!(names(target.path()), ["a.csv", "notes.txt", "plots"]);
        assert_eq!(read(target.path().join("a.csv")), "old a");
    }

    #[test]
    fn a_failed_move_puts_the_previous_result_back() {
        let target = tempfile::tempdir().unwrap();
        previous_result(target.path());
        let result = new_result(target.path());
        // The third rename fails: by then one new entry is in place and one old one parked.
        let calls = std::cell::Cell::new(0);
        let failing_third = |from: &Path, to: &Path| {
            calls.set(calls.get() + 1);
            if calls.get() == 3 {
                Err(io::Error::other("injected failure"))
            } else {
                std::fs::rename(from, to)
            }
        };
        let outcome = replace_entries(result.path(), target.path(), &failing_third);
        assert!(matches!(outcome, Err(Replacement::RolledBack(_))));
        drop(result);
        assert_eq!(names(target.path()), ["a.csv", "notes.txt", "plots"]);
        assert_eq!(read(target.path().join("a.csv")), "old a");
        assert_eq!(read(target.path().join("plots").join("p.svg")), "old plot");
    }

    #[test]
    fn a_file_in_place_of_the_directory_is_refused() {
        let parent = tempfile::tempdir().unwrap();
        let target = parent.path().join("out");
        std::fs::write(&target, "a file").unwrap();
        let error = ResultDir::create(&target).err().unwrap();
        assert!(error.to_string().contains("is not a directory"), "{error}");
        assert_eq!(error.exit_code(), 1);
    }
}
