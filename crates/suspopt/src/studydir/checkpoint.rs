//! `checkpoints/<study>.json`: a study's optimizer state for `--resume`, sealed by a digest.
//!
//! The file is one line `suspopt-checkpoint sha256:<hex>` followed by the JSON body. The
//! digest covers the whole body — the settings the study was made with, the population, the
//! counters and the random stream's position — so a checkpoint that was damaged or edited
//! (a rewound generation, a population cut short, swapped bounds, a moved random stream) is
//! refused instead of resuming silently into a different run.

use std::path::Path;

use moea::{Nsga2State, Nsga3State, State};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use crate::error::{Error, Result};
use crate::output::{read_limited, write_atomic};
use crate::studydir::HistoryRow;

/// The first line's prefix.
const SEAL: &str = "suspopt-checkpoint sha256:";

/// Largest checkpoint read, bytes (10 000 designs with their history are a few MB).
pub const MAX_CHECKPOINT_BYTES: u64 = 256 << 20;

/// The saved state of either, tagged by the algorithm's name (`{"nsga2": …}`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SavedOptimizer {
    /// NSGA-III's.
    Nsga3(Nsga3State),
    /// NSGA-II's.
    Nsga2(Nsga2State),
}

impl SavedOptimizer {
    /// The shared state.
    pub fn state(&self) -> &State {
        match self {
            SavedOptimizer::Nsga3(s) => &s.state,
            SavedOptimizer::Nsga2(s) => &s.state,
        }
    }
}

/// A study in progress.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Checkpoint {
    /// What the study is (problem, seed, population, scheme): a checkpoint only resumes the
    /// study that wrote it.
    pub settings: serde_json::Value,
    /// The optimizer's state.
    pub state: SavedOptimizer,
    /// One row per generation so far.
    pub history: Vec<HistoryRow>,
    /// The hypervolume reference point.
    pub reference: Vec<f64>,
}

fn digest(body: &[u8]) -> String {
    Sha256::digest(body).iter().map(|b| format!("{b:02x}")).collect()
}

impl Checkpoint {
    /// Writes the sealed file atomically.
    pub fn write(&self, path: &Path) -> Result<()> {
        let body =
            serde_json::to_vec(self).map_err(|e| Error::Failed(format!("checkpoint: {e}")))?;
        let mut bytes = format!("{SEAL}{}\n", digest(&body)).into_bytes();
        bytes.extend_from_slice(&body);
        write_atomic(path, &bytes)
    }

    /// Reads a sealed file; a wrong digest, a missing seal or an unreadable body is a
    /// damaged file.
    pub fn read(path: &Path) -> Result<Self> {
        let bytes = read_limited(path, MAX_CHECKPOINT_BYTES)?;
        let damaged = |m: &str| {
            Error::damaged(path, format!("{m}; run without --resume to start the study over"))
        };
        let split = bytes.iter().position(|&b| b == b'\n').unwrap_or(bytes.len());
        let (first, body) = (&bytes[..split], bytes.get(split + 1..).unwrap_or_default());
        let Some(sealed) = std::str::from_utf8(first).ok().and_then(|l| l.strip_prefix(SEAL))
        else {
            return Err(damaged(
                "not a sealed suspopt checkpoint (its first line is not the digest)",
            ));
        };
        if sealed.trim() != digest(body) {
            return Err(damaged(
                "its content does not match its digest: the file was damaged or edited",
            ));
        }
        serde_json::from_slice(body).map_err(|e| {
            Error::damaged(path, format!("not a checkpoint of this version of suspopt ({e})"))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Checkpoint {
        use moea::problems::Zdt;
        use rand::SeedableRng;
        let rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let v = moea::Variation::SbxPm(moea::SbxPm::default());
        let alg = moea::Nsga2::new(Zdt::Zdt1, 8, v, rng).unwrap();
        Checkpoint {
            settings: serde_json::json!({"seed": 3}),
            state: SavedOptimizer::Nsga2(alg.save()),
            history: Vec::new(),
            reference: vec![1.0, 2.0],
        }
    }

    #[test]
    fn a_written_checkpoint_reads_back_and_any_edit_is_refused() {
        let t = tempfile::tempdir().unwrap();
        let path = t.path().join("c.json");
        sample().write(&path).unwrap();
        let back = Checkpoint::read(&path).unwrap();
        assert_eq!(back.state, sample().state);
        let text = std::fs::read_to_string(&path).unwrap();
        // One digit of the body changed: the digest no longer matches.
        let edited = text.replacen("\"seed\":3", "\"seed\":4", 1);
        assert_ne!(edited, text);
        std::fs::write(&path, edited).unwrap();
        let e = Checkpoint::read(&path).unwrap_err().to_string();
        assert!(e.contains("does not match its digest"), "{e}");
        // The body alone, without its seal.
        std::fs::write(&path, text.split_once('\n').unwrap().1).unwrap();
        let e = Checkpoint::read(&path).unwrap_err().to_string();
        assert!(e.contains("not a sealed suspopt checkpoint"), "{e}");
    }
}
