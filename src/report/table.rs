//! A small table that renders as aligned text or as CSV.

use std::fmt::Write as _;

use super::{Format, significant};

/// One cell: numbers print to 5 significant figures in a table and in full in CSV.
#[derive(Debug, Clone)]
pub enum Cell {
    Number(f64),
    Text(String),
}

impl From<f64> for Cell {
    fn from(x: f64) -> Self {
        Self::Number(x)
    }
}

impl From<String> for Cell {
    fn from(s: String) -> Self {
        Self::Text(s)
    }
}

impl From<&str> for Cell {
    fn from(s: &str) -> Self {
        Self::Text(s.to_owned())
    }
}

impl From<usize> for Cell {
    fn from(n: usize) -> Self {
        Self::Text(n.to_string())
    }
}

impl From<u32> for Cell {
    fn from(n: u32) -> Self {
        Self::Text(n.to_string())
    }
}

/// Rows under a header.
#[derive(Debug, Clone, Default)]
pub struct Table {
    header: Vec<String>,
    rows: Vec<Vec<Cell>>,
}

impl Table {
    pub fn new(header: impl IntoIterator<Item = impl Into<String>>) -> Self {
        Self {
            header: header.into_iter().map(Into::into).collect(),
            rows: Vec::new(),
        }
    }

    pub fn row(&mut self, cells: impl IntoIterator<Item = Cell>) {
        self.rows.push(cells.into_iter().collect());
    }

    /// Aligned text (`Format::Table`) or CSV (any other format).
    pub fn render(&self, format: Format) -> String {
        let csv = format != Format::Table;
        let text = |cell: &Cell| match cell {
            Cell::Number(x) if csv => x.to_string(),
            Cell::Number(x) => significant(*x, 5),
            Cell::Text(s) => s.clone(),
        };
        let cells: Vec<Vec<String>> = self
            .rows
            .iter()
            .map(|r| r.iter().map(text).collect())
            .collect();
        let mut out = String::new();
        if csv {
            let _ = writeln!(out, "{}", self.header.join(","));
            for row in &cells {
                let _ = writeln!(out, "{}", row.join(","));
            }
            return out;
        }
        let widths: Vec<usize> = (0..self.header.len())
            .map(|c| {
                cells
                    .iter()
                    .filter_map(|r| r.get(c).map(|s| s.chars().count()))
                    .chain([self.header[c].chars().count()])
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        let line = |row: &[String]| {
            row.iter()
                .zip(&widths)
                .map(|(s, w)| format!("{s:>w$}"))
                .collect::<Vec<_>>()
                .join("  ")
        };
        let _ = writeln!(out, "{}", line(&self.header));
        for row in &cells {
            let _ = writeln!(out, "{}", line(row));
        }
        out
    }
}
