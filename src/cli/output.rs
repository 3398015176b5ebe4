//! Where machine-readable output goes: stdout, or a file written atomically.

use std::io::Write;
use std::path::Path;

use solitary::error::{Error, Result};

pub fn emit(text: &str, out: Option<&Path>) -> Result<()> {
    match out {
        Some(path) => {
            solitary::io::write_atomic(path, text.as_bytes())?;
            eprintln!("solitary: wrote {}", path.display());
            Ok(())
        }
        None => {
            let mut stdout = std::io::stdout().lock();
            stdout
                .write_all(text.as_bytes())
                .and_then(|()| stdout.flush())
                .map_err(|source| Error::Io {
                    path: "<stdout>".into(),
                    source,
                })
        }
    }
}
