//! Why a floorplan or a map image was refused: the line and column, or the
//! header field, at fault.

use std::fmt;

/// Why a floorplan or map image was refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MapError {
    /// 1-based line (ASCII) when the problem has one.
    pub line: Option<usize>,
    /// 1-based column (ASCII) when the problem has one.
    pub column: Option<usize>,
    pub message: String,
}

impl MapError {
    pub(super) fn new(message: impl Into<String>) -> Self {
        Self {
            line: None,
            column: None,
            message: message.into(),
        }
    }
    pub(super) fn at(line: usize, column: Option<usize>, message: impl Into<String>) -> Self {
        Self {
            line: Some(line),
            column,
            message: message.into(),
        }
    }
}

impl fmt::Display for MapError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.line, self.column) {
            (Some(l), Some(c)) => write!(f, "line {l}, column {c}: {}", self.message),
            (Some(l), None) => write!(f, "line {l}: {}", self.message),
            _ => write!(f, "{}", self.message),
        }
    }
}

impl std::error::Error for MapError {}

pub(super) fn check_resolution(resolution: f64) -> Result<(), MapError> {
    if resolution.is_finite() && resolution > 0.0 {
        Ok(())
    } else {
        Err(MapError::new(format!(
            "resolution must be a positive number of metres (got {resolution})"
        )))
    }
}
