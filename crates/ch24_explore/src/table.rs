//! The data behind every widget as a table a spreadsheet opens: comma-separated
//! values with a header row (RFC 4180), written once here so that the native
//! examples' `--csv` and the page's downloads are the same bytes.
//!
//! Numbers are written as Rust's `Display` writes an `f64`: the shortest
//! decimal that reads back to the same bits, never in exponent form. An absent
//! value (a candidate's graph term without a pose graph, a stop reason before
//! the end) is an empty field.

/// One field of a row.
#[derive(Clone, Debug, PartialEq)]
pub enum Cell {
    Number(f64),
    Count(u64),
    Text(String),
    Flag(bool),
    Empty,
}

impl From<f64> for Cell {
    fn from(v: f64) -> Self {
        Cell::Number(v)
    }
}
impl From<usize> for Cell {
    fn from(v: usize) -> Self {
        Cell::Count(v as u64)
    }
}
impl From<u64> for Cell {
    fn from(v: u64) -> Self {
        Cell::Count(v)
    }
}
impl From<bool> for Cell {
    fn from(v: bool) -> Self {
        Cell::Flag(v)
    }
}
impl From<&str> for Cell {
    fn from(v: &str) -> Self {
        Cell::Text(v.to_string())
    }
}
impl<T: Into<Cell>> From<Option<T>> for Cell {
    fn from(v: Option<T>) -> Self {
        v.map_or(Cell::Empty, Into::into)
    }
}

impl Cell {
    fn write(&self, out: &mut String) {
        match self {
            Cell::Number(v) => out.push_str(&format!("{v}")),
            Cell::Count(v) => out.push_str(&v.to_string()),
            Cell::Flag(v) => out.push_str(if *v { "true" } else { "false" }),
            Cell::Text(t) if t.contains([',', '"', '\n', '\r']) => {
                out.push('"');
                out.push_str(&t.replace('"', "\"\""));
                out.push('"');
            }
            Cell::Text(t) => out.push_str(t),
            Cell::Empty => {}
        }
    }
}

/// A CSV table under construction: the header, then rows of as many cells.
#[derive(Clone, Debug)]
pub struct Csv {
    columns: usize,
    text: String,
}

impl Csv {
    pub fn new(header: &[&str]) -> Self {
        let mut csv = Self {
            columns: header.len(),
            text: String::new(),
        };
        csv.push(header.iter().map(|&h| Cell::from(h)).collect());
        csv
    }

    /// Appends a row.
    ///
    /// # Panics
    /// If the row's length is not the header's: a table of ours that gets
    /// that wrong is a bug to see at once.
    pub fn row(&mut self, cells: Vec<Cell>) -> &mut Self {
        assert_eq!(cells.len(), self.columns, "a CSV row of the wrong width");
        self.push(cells);
        self
    }

    fn push(&mut self, cells: Vec<Cell>) {
        for (k, c) in cells.iter().enumerate() {
            if k > 0 {
                self.text.push(',');
            }
            c.write(&mut self.text);
        }
        self.text.push_str("\r\n");
    }

    /// The table, each row ended by CRLF as RFC 4180 says.
    pub fn finish(self) -> String {
        self.text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_are_written_as_spreadsheets_read_them() {
        let mut t = Csv::new(&["a", "b", "c", "d", "e"]);
        t.row(vec![
            0.1.into(),
            Some(3usize).into(),
            None::<f64>.into(),
            "say \"hi\", twice".into(),
            true.into(),
        ]);
        t.row(vec![
            1e-7.into(),
            2e21.into(),
            (-0.0).into(),
            "plain".into(),
            false.into(),
        ]);
        assert_eq!(
            t.finish(),
            "a,b,c,d,e\r\n0.1,3,,\"say \"\"hi\"\", twice\",true\r\n\
             0.0000001,2000000000000000000000,-0,plain,false\r\n"
        );
    }

    #[test]
    fn a_number_reads_back_to_the_same_bits() {
        for v in [0.1 + 0.2, 1.0 / 3.0, 4568.123456789012, f64::MIN_POSITIVE] {
            let mut t = Csv::new(&["v"]);
            t.row(vec![v.into()]);
            let text = t.finish();
            let back: f64 = text.lines().nth(1).unwrap().parse().unwrap();
            assert_eq!(back.to_bits(), v.to_bits(), "{text}");
        }
    }

    #[test]
    #[should_panic(expected = "wrong width")]
    fn a_row_of_the_wrong_width_is_refused() {
        Csv::new(&["a", "b"]).row(vec![1.0.into()]);
    }
}
